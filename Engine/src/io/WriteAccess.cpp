#include "gratin/engine/io/WriteAccess.h"

#include <filesystem>
#include <mutex>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Graph.h"
#include "gratin/engine/core/Text.h"

namespace gratin {
namespace {

namespace fs = std::filesystem;

std::mutex& foldersMutex() {
    static std::mutex mutex;
    return mutex;
}

std::vector<std::string>& folders() {
    static std::vector<std::string> list;
    return list;
}

/** The path with '..' and the links of its existing part resolved (the rest need not exist). */
fs::path resolved(const std::string& path) {
    std::error_code ec;
    fs::path p = fs::weakly_canonical(fs::absolute(path), ec);
    return ec ? fs::absolute(path).lexically_normal() : p;
}

bool inside(const fs::path& path, const fs::path& folder) {
    const fs::path relative = path.lexically_relative(folder);
    return !relative.empty() && *relative.begin() != "..";
}

}  // namespace

void allowWritesInside(const std::string& folder) {
    const std::string canonical = resolved(folder).string();
    std::lock_guard lock(foldersMutex());
    for (const std::string& known : folders())
        if (known == canonical) return;
    folders().push_back(canonical);
}

std::vector<std::string> allowedWriteFolders() {
    std::lock_guard lock(foldersMutex());
    return folders();
}

void checkWriteAllowed(const Node& node, const std::string& path) {
    const Graph* graph = node.graph();
    if (!graph || graph->baseDirectory().empty()) return;  // built in code: the program's own
    const fs::path target = resolved(path);
    std::vector<std::string> allowed{resolved(graph->baseDirectory()).string()};
    for (const std::string& folder : allowedWriteFolders()) allowed.push_back(folder);
    for (const std::string& folder : allowed)
        if (inside(target, folder)) return;
    const bool escapes = target != fs::absolute(path).lexically_normal();
    throw Error("refusing to write " + path +
                    (escapes ? " (which is " + target.string() + " once links are followed)" : "") +
                    ": a pipeline writes only inside " + join(allowed, ", ") +
                    " (allow another folder with gratin render --allow-write DIR)",
                ErrorContext{.node = node.name()});
}

}  // namespace gratin
