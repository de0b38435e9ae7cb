#include "FuzzSupport.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "gratin/engine/core/Log.h"
#include "gratin/engine/library/NodeLibrary.h"
#include "gratin/nodes/BuiltinNodes.h"

namespace gratin::fuzzing {
namespace {

namespace fs = std::filesystem;

/** The scratch folder, in memory where /dev/shm exists (libFuzzer writes thousands a second),
 *  removed when the process ends. */
struct ScratchFolder {
    fs::path path;
    ScratchFolder()
        : path((fs::is_directory("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path()) /
               ("gratin-fuzz-" + std::to_string(::getpid()))) {
        fs::create_directories(path);
    }
    ~ScratchFolder() {
        std::error_code ignored;
        fs::remove_all(path, ignored);
    }
};

const fs::path& scratchFolder() {
    static const ScratchFolder folder;
    return folder.path;
}

}  // namespace

std::string writeInput(std::string_view bytes, const std::string& name) {
    const fs::path path = scratchFolder() / name;
    std::ofstream(path, std::ios::binary | std::ios::trunc)
        .write(bytes.data(), std::streamsize(bytes.size()));
    return path.string();
}

const NodeRegistry& registry() {
    static const NodeRegistry types = [] {
        // Warnings of nodes refusing fuzzed values would flood the run's output.
        setLogSink([](LogLevel, const std::string&) {});
        NodeRegistry r;
        nodes::registerBuiltinNodes(r);
        NodeLibrary::load(r, {NodeLibrary::searchPath().front()});
        return r;
    }();
    return types;
}

void finding(const std::string& what) {
    std::fprintf(stderr, "gratin fuzz finding: %s\n", what.c_str());
    std::abort();
}

}  // namespace gratin::fuzzing
