#include <filesystem>
#include <iostream>

#include "CommandLine.h"
#include "gratin/engine/Error.h"
#include "gratin/engine/ImageFile.h"
#include "gratin/engine/PipelineFile.h"
#include "gratin/engine/gl/GpuTransfer.h"
#include "gratin/engine/gl/HeadlessContext.h"
#include "gratin/nodes/BuiltinNodes.h"

namespace gratin::cli {
namespace {

const char* kHelp =
    "usage: gratin render PIPELINE [options]\n"
    "\n"
    "Evaluates PIPELINE headless (EGL, no display needed) and writes one node's outputs.\n"
    "\n"
    "options:\n"
    "  --node NAME          node to write (default: the pipeline's only node without outgoing\n"
    "                       connection)\n"
    "  --output FILE        .exr (32-bit float, every output of the node as a layer) or .png\n"
    "                       (8-bit sRGB, one output); default: PIPELINE's name with .png\n"
    "  --port NAME          output written to a PNG (default: the node's first output)\n"
    "  --size WxH           default output size of nodes without input (e.g. 1920x1080)\n"
    "  --set NODE.PARAM=VALUE\n"
    "                       set a parameter before rendering (repeatable); VALUE as in the\n"
    "                       pipeline file, components separated by spaces: --set 'tint.c=1 0 0 1'\n"
    "  --help               this text\n";

void applySetting(Graph& graph, const std::string& assignment) {
    const auto eq = assignment.find('=');
    const std::string target = assignment.substr(0, eq);
    const auto dot = target.rfind('.');
    if (eq == std::string::npos || dot == std::string::npos || dot == 0 || dot + 1 == target.size())
        throw Error("--set expects NODE.PARAM=VALUE, got '" + assignment + "'");
    const std::string nodeName = target.substr(0, dot);
    Node* node = graph.findNode(nodeName);
    if (!node) throw Error("--set " + assignment + ": no node named '" + nodeName + "'");
    try {
        node->parameters().setValueFromText(target.substr(dot + 1), assignment.substr(eq + 1));
    } catch (const Error& e) {
        throw Error(e.message(), ErrorContext{.node = nodeName});
    }
}

Node& chooseNode(Graph& graph, const std::optional<std::string>& requested) {
    if (requested) {
        if (Node* node = graph.findNode(*requested)) return *node;
        throw Error("--node: no node named '" + *requested + "'");
    }
    const std::vector<NodeId> sinks = graph.sinks();
    if (sinks.size() == 1) return graph.node(sinks.front());
    if (sinks.empty()) throw Error("the pipeline has no nodes");
    std::string names;
    for (NodeId id : sinks) names += (names.empty() ? "'" : ", '") + graph.node(id).name() + "'";
    throw Error("the pipeline has several final nodes (" + names + "); choose one with --node");
}

std::string lowerExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

}  // namespace

int runRender(const std::vector<std::string>& rawArgs) {
    try {
        const Arguments args(rawArgs, {"--node", "--output", "--port", "--size", "--set"}, {"--help"});
        if (args.has("--help")) {
            std::cout << kHelp;
            return kSuccess;
        }
        if (args.positionals().size() != 1) {
            std::cerr << "gratin render: expected one PIPELINE file\n\n" << kHelp;
            return kError;
        }
        const std::string pipelinePath = args.positionals().front();
        std::string output = args.value("--output").value_or(
            std::filesystem::path(pipelinePath).stem().string() + ".png");
        const std::string ext = lowerExtension(output);
        if (ext != ".png" && ext != ".exr")
            throw Error("--output must end in .png or .exr, got '" + output + "'");

        // The context first: it must outlive every GL object of the graph.
        auto context = gl::HeadlessContext::create();
        NodeRegistry registry;
        nodes::registerBuiltinNodes(registry);
        std::unique_ptr<Graph> graph = loadPipeline(pipelinePath, registry);
        if (auto sizeText = args.value("--size")) {
            const auto size = parseSize(*sizeText);
            if (!size) throw Error("--size expects WxH with positive integers, got '" + *sizeText + "'");
            graph->setDefaultOutputSize({size->first, size->second});
        }
        for (const std::string& assignment : args.values("--set")) applySetting(*graph, assignment);
        Node& target = chooseNode(*graph, args.value("--node"));

        const EvaluationStats stats = graph->evaluate();
        int failures = 0;
        for (NodeId id : graph->nodeIds()) {
            const Node& n = graph->node(id);
            if (n.error().empty()) continue;
            std::cerr << "gratin render: " << pipelinePath << ": node '" << n.name() << "': "
                      << n.error() << '\n';
            ++failures;
        }
        if (!target.outputTexture(0))
            throw Error("node '" + target.name() + "' produced no image");

        if (ext == ".exr") {
            std::vector<ImageLayer> layers;
            for (int port = 0; port < target.outputCount(); ++port)
                layers.push_back({target.outputCount() == 1 ? "" : target.outputNames()[std::size_t(port)],
                                  gl::readbackImage(*target.outputTexture(port))});
            writeExr(output, layers);
        } else {
            int port = 0;
            if (auto portName = args.value("--port")) {
                port = target.outputIndex(*portName);
                if (port < 0) throw Error("--port: node '" + target.name() + "' has no output '" + *portName + "'");
            }
            writePng(output, gl::readbackImage(*target.outputTexture(port)));
        }
        const Size size = target.outputSize();
        std::cout << std::filesystem::absolute(output).lexically_normal().string() << '\n';
        std::cerr << "rendered node '" << target.name() << "' (" << size.toString() << ", "
                  << stats.executed << " nodes run) with " << context->description() << '\n';
        return failures == 0 ? kSuccess : kError;
    } catch (const std::exception& e) {
        std::cerr << "gratin render: " << e.what() << '\n';
        return kError;
    }
}

}  // namespace gratin::cli
