#include <iostream>

#include "CommandLine.h"
#include "gratin/engine/NodeLibrary.h"
#include "gratin/engine/Text.h"
#include "gratin/nodes/BuiltinNodes.h"

namespace gratin::cli {
namespace {

const char* kHelp =
    "usage: gratin nodes [--verbose]\n"
    "\n"
    "Lists every installed node type: string id, version, library path and name, and the file\n"
    "it comes from. Node files (.gratin-node) and plugins (.so) are looked for in:\n"
    "  the built-in directory (lib/gratin/nodes beside the gratin executable),\n"
    "  the node-path=DIR:DIR line of ~/.config/gratin/settings.ini,\n"
    "  the GRATIN_NODE_PATH environment variable (DIR:DIR).\n"
    "--verbose also prints ports, description, and each directory searched.\n";

}  // namespace

int runNodes(const std::vector<std::string>& rawArgs) {
    return runCommand({"nodes", kHelp, {}, {"--verbose"}, 0, "no argument"}, rawArgs, [](const Arguments& args) {
        const bool verbose = args.has("--verbose");
        if (verbose)
            for (const std::string& dir : NodeLibrary::searchPath()) std::cout << "searching " << dir << "\n";
        const auto registry = loadNodeTypes();
        for (const NodeHandle* handle : registry->handles()) {
            const NodeTypeInfo& info = handle->info();
            std::cout << info.id << " v" << info.version << "  " << info.path << info.name;
            if (!info.library.empty()) std::cout << "  (" << info.library << ")";
            std::cout << "\n";
            if (verbose) {
                std::cout << "    inputs: " << (info.inputs.empty() ? "none" : join(info.inputs))
                          << "; outputs: " << (info.outputs.empty() ? "none" : join(info.outputs)) << "\n";
                if (!info.description.empty()) std::cout << "    " << info.description << "\n";
            }
        }
        return kSuccess;
    });
}

}  // namespace gratin::cli
