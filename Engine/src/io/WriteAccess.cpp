#include "gratin/engine/io/WriteAccess.h"

#include <atomic>
#include <filesystem>
#include <mutex>
#include <optional>
#include <utility>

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

std::vector<RefusedWrite>& refusals() {
    static std::vector<RefusedWrite> list;
    return list;
}

std::atomic<bool> pipelineFoldersTrusted{true};

/** The path with '..' and the links of its existing part resolved (the rest need not exist);
 *  a link at the end, even one to nothing yet, is followed too. nullopt when that fails. */
std::optional<fs::path> resolved(const std::string& path) {
    std::error_code ec;
    fs::path p = fs::weakly_canonical(fs::absolute(path), ec);
    if (ec) return std::nullopt;
    for (int hops = 0; fs::is_symlink(fs::symlink_status(p, ec)); ++hops) {
        if (hops == 40) return std::nullopt;  // a loop of links
        const fs::path target = fs::read_symlink(p, ec);
        if (ec) return std::nullopt;
        p = fs::weakly_canonical(p.parent_path() / target, ec);
        if (ec) return std::nullopt;
    }
    return p;
}

bool inside(const fs::path& path, const fs::path& folder) {
    const fs::path relative = path.lexically_relative(folder);
    return !relative.empty() && *relative.begin() != "..";
}

}  // namespace

void allowWritesInside(const std::string& folder) {
    const auto path = resolved(folder);
    if (!path) throw Error("cannot resolve the folder", ErrorContext{.file = folder});
    const std::string canonical = path->string();
    std::lock_guard lock(foldersMutex());
    for (const std::string& known : folders())
        if (known == canonical) return;
    folders().push_back(canonical);
}

void trustPipelineFolders(bool trusted) {
    pipelineFoldersTrusted = trusted;
}

std::vector<std::string> allowedWriteFolders() {
    std::lock_guard lock(foldersMutex());
    return folders();
}

void checkWriteAllowed(const Node& node, const std::string& path) {
    const Graph* graph = node.graph();
    if (!graph || graph->baseDirectory().empty()) return;  // built in code: the program's own
    std::vector<std::string> allowed;
    if (pipelineFoldersTrusted)
        if (const auto own = resolved(graph->baseDirectory())) allowed.push_back(own->string());
    for (const std::string& folder : allowedWriteFolders()) allowed.push_back(folder);
    const std::optional<fs::path> resolvedTarget = resolved(path);
    const fs::path target = resolvedTarget.value_or(fs::absolute(path).lexically_normal());
    if (resolvedTarget)
        for (const std::string& folder : allowed)
            if (inside(target, folder)) return;
    {
        std::lock_guard lock(foldersMutex());
        if (refusals().size() < 64)  // a batch refused frame after frame says it once per frame
            refusals().push_back({node.name(), target.string(), target.parent_path().string()});
    }
    const bool escapes = target != fs::absolute(path).lexically_normal();
    throw Error("refusing to write " + path +
                    (!resolvedTarget ? " (its folders cannot be resolved)"
                     : escapes       ? " (which is " + target.string() + " once links are followed)"
                                     : "") +
                    ": a pipeline writes only inside " +
                    (allowed.empty() ? std::string("the folders allowed") : join(allowed, ", ")) +
                    " (allow another with --allow-write DIR; the workbench asks)",
                ErrorContext{.node = node.name()});
}

std::vector<RefusedWrite> takeRefusedWrites() {
    std::lock_guard lock(foldersMutex());
    return std::exchange(refusals(), {});
}

}  // namespace gratin
