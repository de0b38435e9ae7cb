#include "gratin/engine/library/NodeLibrary.h"

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <climits>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Text.h"
#include "gratin/engine/io/AtomicFile.h"
#include "gratin/engine/io/NodeFile.h"
#include "gratin/engine/library/Plugin.h"

namespace gratin {
namespace fs = std::filesystem;
namespace {

std::vector<std::string> splitPath(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream in(text);
    for (std::string dir; std::getline(in, dir, ':');)
        if (!dir.empty()) out.push_back(dir);
    return out;
}

/** The folder of the engine library itself (lib/ of the build or install tree): a program
 *  of the user's, built anywhere, finds the same built-in nodes as gratin in bin/. */
std::string engineLibraryDirectory() {
    Dl_info info{};
    if (::dladdr(reinterpret_cast<const void*>(&engineLibraryDirectory), &info) == 0 ||
        !info.dli_fname)
        return {};
    std::error_code error;
    const fs::path library = fs::canonical(info.dli_fname, error);
    return error ? std::string() : library.parent_path().string();
}

std::string describe(const std::vector<const NodeHandle*>& handles) {
    std::vector<std::string> names;
    for (const NodeHandle* h : handles)
        names.push_back(h->info().id + " v" + std::to_string(h->info().version));
    return join(names);
}

/** A plugin's handle, telling which library file its type comes from. */
class LibraryHandle final : public NodeHandle {
public:
    LibraryHandle(std::shared_ptr<NodeHandle> handle, const std::string& library)
        : m_handle(std::move(handle)), m_info(m_handle->info()) {
        m_info.library = library;
    }
    const NodeTypeInfo& info() const override { return m_info; }
    std::unique_ptr<Node> createInstanceAs(const NodeHandle& reported) const override {
        return m_handle->createInstanceAs(reported);
    }

private:
    std::shared_ptr<NodeHandle> m_handle;
    NodeTypeInfo m_info;
};

/** Moves the types of @p staging into @p registry, skipping (and reporting) duplicates. */
std::vector<std::string> adopt(NodeRegistry& registry, NodeRegistry& staging,
                               const std::string& library, std::vector<std::string>& skipped) {
    std::vector<std::string> added;
    for (auto& plain : staging.takeAll()) {
        auto handle = std::make_shared<LibraryHandle>(std::move(plain), library);
        const std::string name = handle->info().id + " v" + std::to_string(handle->info().version);
        if (registry.find(handle->info().id, handle->info().version)) {
            skipped.push_back(name);
            continue;
        }
        registry.add(std::move(handle));
        added.push_back(name);
    }
    return added;
}

}  // namespace

std::string NodeLibrary::settingsFile() {
    if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg)
        return (fs::path(xdg) / "gratin" / "settings.ini").string();
    if (const char* home = std::getenv("HOME"); home && *home)
        return (fs::path(home) / ".config" / "gratin" / "settings.ini").string();
    return {};
}

std::vector<std::string> NodeLibrary::settingsNodePath() {
    std::vector<std::string> dirs;
    if (const std::string file = settingsFile(); !file.empty()) {
        std::ifstream in(file);
        for (std::string line; std::getline(in, line);)
            if (line.rfind("node-path=", 0) == 0)
                for (const std::string& dir : splitPath(line.substr(10))) dirs.push_back(dir);
    }
    return dirs;
}

void NodeLibrary::setSettingsNodePath(const std::vector<std::string>& directories) {
    const std::string file = settingsFile();
    if (file.empty()) throw Error("no settings file: neither XDG_CONFIG_HOME nor HOME is set");
    // The file's other lines stay as they are.
    std::string text;
    {
        std::ifstream in(file);
        for (std::string line; std::getline(in, line);)
            if (line.rfind("node-path=", 0) != 0) text += line + "\n";
    }
    if (!directories.empty()) text += "node-path=" + join(directories, ":") + "\n";
    fs::create_directories(fs::path(file).parent_path());
    writeFileAtomically(file, text);
}

std::vector<std::string> NodeLibrary::searchPath() {
    std::vector<std::string> dirs;
    if (const std::string lib = engineLibraryDirectory(); !lib.empty())
        dirs.push_back((fs::path(lib) / "gratin" / "nodes").lexically_normal().string());
    for (const std::string& dir : settingsNodePath()) dirs.push_back(dir);
    if (const char* env = std::getenv("GRATIN_NODE_PATH"))
        for (const std::string& dir : splitPath(env)) dirs.push_back(dir);
    return dirs;
}

std::vector<std::string> NodeLibrary::loadPlugin(NodeRegistry& registry, const std::string& path) {
    // RTLD_LOCAL: two plugins may define classes of the same name without clashing.
    void* library = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!library)
        throw Error(std::string("cannot load the plugin: ") + ::dlerror(),
                    ErrorContext{.file = path});
    // Closed again if it is refused; a plugin that registers its types stays loaded for good.
    std::unique_ptr<void, int (*)(void*)> closer(library, ::dlclose);
    auto entry = reinterpret_cast<const PluginInfo* (*)()>(::dlsym(library, GRATIN_PLUGIN_ENTRY));
    if (!entry)
        throw Error("not a Gratin plugin: no " GRATIN_PLUGIN_ENTRY
                    "() entry point (use GRATIN_PLUGIN)",
                    ErrorContext{.file = path});
    const PluginInfo* info = entry();
    if (!info || info->abiVersion != GRATIN_PLUGIN_ABI_VERSION)
        throw Error("plugin built for plugin ABI " + std::to_string(info ? info->abiVersion : 0) +
                        ", this Gratin has ABI " + std::to_string(GRATIN_PLUGIN_ABI_VERSION) +
                        ": rebuild it against this version's headers",
                    ErrorContext{.file = path});
    NodeRegistry staging;
    char error[1024] = "";
    if (info->registerNodes(&staging, error, sizeof error) != 0)
        throw Error(
            std::string("plugin '") + info->name + "' failed to register its nodes: " + error,
            ErrorContext{.file = path});
    std::vector<std::string> skipped;
    const std::vector<std::string> added =
        adopt(registry, staging, fs::absolute(path).lexically_normal().string(), skipped);
    // Never unloaded: nodes share their types' handles and may outlive the registry, and the
    // handles' and nodes' code lives in the library.
    closer.release();
    if (!skipped.empty())
        throw Error("already installed, skipped: " + join(skipped) +
                        (added.empty() ? "" : "; added: " + join(added)),
                    ErrorContext{.file = path});
    return added;
}

LibraryReport NodeLibrary::load(NodeRegistry& registry,
                                const std::vector<std::string>& directories) {
    LibraryReport report;
    std::vector<std::string> nodeFiles;
    for (const std::string& dir : directories) {
        std::error_code ec;
        if (!fs::is_directory(dir, ec)) continue;
        std::vector<fs::path> entries;
        for (const auto& entry : fs::directory_iterator(dir, ec)) entries.push_back(entry.path());
        std::sort(entries.begin(), entries.end());  // the same order on every machine
        for (const fs::path& path : entries) {
            if (path.extension() == ".gratin-node") {
                nodeFiles.push_back(path.string());
            } else if (path.extension() == ".so") {
                try {
                    report.loaded.push_back(path.string() + ": " +
                                            join(loadPlugin(registry, path.string())));
                } catch (const Error& e) {
                    report.errors.push_back(e.what());
                }
            }
        }
    }
    // Node files may use types from other node files: retry until nothing more loads.
    for (bool progress = true; progress && !nodeFiles.empty();) {
        progress = false;
        std::vector<std::string> failed;
        std::vector<std::string> messages;
        for (const std::string& file : nodeFiles) {
            try {
                std::shared_ptr<NodeHandle> handle = loadNodeFile(file, registry);
                const NodeTypeInfo& info = handle->info();
                if (registry.find(info.id, info.version))
                    throw Error("type " + info.id + " v" + std::to_string(info.version) +
                                    " is already installed, skipped",
                                ErrorContext{.file = file});
                report.loaded.push_back(file + ": " + describe({handle.get()}));
                registry.add(std::move(handle));
                progress = true;
            } catch (const Error& e) {
                failed.push_back(file);
                messages.push_back(e.what());
            }
        }
        if (!progress) report.errors.insert(report.errors.end(), messages.begin(), messages.end());
        nodeFiles = std::move(failed);
    }
    return report;
}

}  // namespace gratin
