#include <filesystem>
#include <iostream>

#include "CommandLine.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/io/FileSettings.h"
#include "gratin/engine/io/PipelineFile.h"
#include "gratin/nodes/Provenance.h"

namespace gratin::cli {
namespace {

const char* kHelp =
    "usage: gratin extract IMAGE [-o PIPELINE]\n"
    "\n"
    "Gives back the pipeline a PNG or EXR written by gratin render was made from (with its\n"
    "--set values applied, and the camera as it was), and says on standard error how it was\n"
    "rendered: node, port, frame, size, the --set values, Gratin's version, the renderer, and\n"
    "each input file with its SHA-256, marking those that moved or changed since.\n"
    "\n"
    "options:\n"
    "  -o, --output FILE    write the pipeline to FILE (relative file paths are rewritten for\n"
    "                       FILE's folder); default: standard output, paths as recorded\n"
    "  --help               this text\n";

}  // namespace

int runExtract(const std::vector<std::string>& rawArgs) {
    std::vector<std::string> translated = rawArgs;
    for (std::string& arg : translated)
        if (arg == "-o") arg = "--output";
    const CommandSpec spec{"extract", kHelp, {"--output"}, {}, 1, "one IMAGE"};
    return runCommand(spec, translated, [](const Arguments& args) {
        const std::string image = args.positionals().front();
        const auto provenance = nodes::Provenance::fromText(readImageText(image));
        if (!provenance)
            throw Error(image +
                        " carries no pipeline (only images written by gratin render or a saver "
                        "node do)");
        const nodes::Provenance& p = *provenance;
        std::cerr << "rendered by Gratin " << p.version << " with " << p.renderer << "\n"
                  << "pipeline file: " << p.pipelineFile << "\n"
                  << "node '" << p.node << "'" << (p.port.empty() ? "" : ", port '" + p.port + "'")
                  << ", frame " << p.frame << ", size " << p.size << "\n";
        if (!p.writtenBy.empty())
            std::cerr << "written by the saver node '" << p.writtenBy
                      << "' (gratin render IMAGE renders without it)\n";
        for (const std::string& assignment : p.assignments)
            std::cerr << "--set " << assignment << "\n";
        const auto registry = loadNodeTypes();
        // Parsed with the recorded file as the base of its relative paths (no GL needed).
        std::unique_ptr<Graph> graph = parsePipeline(p.pipeline, *registry, p.pipelineFile);
        const std::vector<std::string> changes = nodes::changedInputs(p.inputs, *graph);
        for (const nodes::Provenance::Input& input : p.inputs)
            std::cerr << "input " << input.where << " '" << input.given << "' sha256 "
                      << input.sha256 << "\n";
        for (const std::string& change : changes) std::cerr << "input " << change << "\n";
        const auto output = args.value("--output");
        if (!output) {
            std::cout << p.pipeline;
            return kSuccess;
        }
        namespace fs = std::filesystem;
        rebaseFileSettings(*graph, fs::path(p.pipelineFile).parent_path().string(),
                           fs::absolute(*output).parent_path().string());
        savePipeline(*graph, *output);
        std::cerr << "wrote " << *output << "\n";
        return kSuccess;
    });
}

}  // namespace gratin::cli
