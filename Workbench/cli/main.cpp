// gratin: the headless command-line tool (render, info, compare, nodes, extract).
#include <iostream>
#include <string>
#include <vector>

#include "CommandLine.h"

namespace {

const char* kUsage =
    "usage: gratin <command> [options]\n"
    "\n"
    "commands:\n"
    "  render PIPELINE   evaluate a .gratin pipeline headless and write an EXR or PNG image\n"
    "  render IMAGE      render again the pipeline an image written by gratin render carries\n"
    "  extract IMAGE     give back the pipeline (and how it was rendered) an image carries\n"
    "  info PIPELINE     list the nodes, ports and parameters of a pipeline\n"
    "  compare A B       compare two images (RMSE, max difference, PSNR) for regression tests\n"
    "  nodes             list the installed node types (built-in, node files, plugins)\n"
    "\n"
    "'gratin <command> --help' describes each command.\n"
    "Exit status: 0 success, 1 comparison failed, 2 error.\n";

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty()) {
        std::cerr << kUsage;
        return gratin::cli::kError;
    }
    const std::string command = args.front();
    args.erase(args.begin());
    if (command == "--help" || command == "-h" || command == "help") {
        std::cout << kUsage;
        return gratin::cli::kSuccess;
    }
    if (command == "render") return gratin::cli::runRender(args);
    if (command == "info") return gratin::cli::runInfo(args);
    if (command == "compare") return gratin::cli::runCompare(args);
    if (command == "nodes") return gratin::cli::runNodes(args);
    if (command == "extract") return gratin::cli::runExtract(args);
    std::cerr << "gratin: unknown command '" << command << "'\n\n" << kUsage;
    return gratin::cli::kError;
}
