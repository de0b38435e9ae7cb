#include <iostream>
#include <sstream>

#include "CommandLine.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/io/PipelineFile.h"

namespace gratin::cli {
namespace {

const char* kHelp =
    "usage: gratin info PIPELINE\n"
    "\n"
    "Lists the default output size, then each node: name, type id and version, inputs (with\n"
    "their sources), outputs, parameters (type, value, range) and settings (type, value; change\n"
    "one with gratin render --set NODE:SETTING=VALUE), then what the node holds ('| ' lines:\n"
    "a terrain file's size, CRS, cell size and elevation range). Needs no GPU.\n";

}  // namespace

int runInfo(const std::vector<std::string>& rawArgs) {
    return runCommand(
        {"info", kHelp, {}, {}, 1, "one PIPELINE file"}, rawArgs, [](const Arguments& args) {
            const auto registry = loadNodeTypes();
            auto graph = loadPipeline(args.positionals().front(), *registry);
            std::cout << args.positionals().front() << ": " << graph->nodeCount()
                      << " nodes, default size " << graph->defaultOutputSize().toString() << "\n";
            for (NodeId id : graph->topologicalOrder()) {
                const Node& n = graph->node(id);
                std::cout << "\nnode '" << n.name() << "'  " << n.typeInfo().id << " v"
                          << n.typeInfo().version << "\n";
                for (int port = 0; port < n.inputCount(); ++port) {
                    std::cout << "  input  " << n.inputNames()[std::size_t(port)];
                    if (auto src = graph->source(id, port)) {
                        const Node& from = graph->node(src->node);
                        std::cout << "  <- " << from.name() << "."
                                  << from.outputNames()[std::size_t(src->port)];
                    } else {
                        std::cout << "  (unconnected)";
                    }
                    std::cout << "\n";
                }
                for (const std::string& out : n.outputNames())
                    std::cout << "  output " << out << "\n";
                for (const Parameter& p : n.parameters()) {
                    std::cout << "  param  " << p.name() << " : " << toString(p.type()) << " = "
                              << p.formatValue();
                    if (!isIntegral(p.type()) || p.type() == ParameterType::Int)
                        std::cout << "  [" << p.minimum() << ", " << p.maximum() << "]";
                    std::cout << "\n";
                }
                for (const Setting& s : n.settings())
                    std::cout << "  setting " << s.name() << " : " << describeType(s) << " = "
                              << s.text() << "\n";
                // What the node holds (a terrain's georeferencing), one indented line each.
                std::istringstream summary(n.summary());
                for (std::string line; std::getline(summary, line);)
                    std::cout << "  | " << line << "\n";
            }
            return kSuccess;
        });
}

}  // namespace gratin::cli
