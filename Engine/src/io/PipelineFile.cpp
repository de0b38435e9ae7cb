#include "gratin/engine/io/PipelineFile.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "LineIndex.h"
#include "PipelineXml.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Text.h"
#include "gratin/engine/io/AtomicFile.h"

namespace gratin {

std::unique_ptr<Graph> parsePipeline(const std::string& text, const NodeRegistry& registry,
                                     const std::string& fileName) {
    pugi::xml_document doc;
    pugi::xml_node root =
        openDocument(doc, text, fileName, "gratin", "pipeline", kPipelineFormatVersion);
    XmlReader r(text, fileName);

    auto graph = std::make_unique<Graph>();
    if (!fileName.empty()) {
        const std::filesystem::path file = std::filesystem::absolute(fileName).lexically_normal();
        graph->setBaseDirectory(file.parent_path().string());
        graph->setPipelineFile(file.string());
    }
    if (root.attribute("width") || root.attribute("height")) {
        try {
            graph->setDefaultOutputSize(
                {r.requiredInt(root, "width"), r.requiredInt(root, "height")});
        } catch (const Error& error) {
            if (!error.context().file.empty()) throw;
            r.fail(root, error.message());
        }
    }
    int frame = graph->timeline().firstFrame;
    for (pugi::xml_node e : root.children()) {
        const std::string tag = e.name();
        if (tag == "timeline") {
            const Timeline timeline{r.requiredInt(e, "first"), r.requiredInt(e, "last"),
                                    r.requiredDouble(e, "fps")};
            try {
                graph->setTimeline(timeline);
            } catch (const Error& error) {
                r.fail(e, error.message());
            }
            frame = e.attribute("frame") ? r.requiredInt(e, "frame") : timeline.firstFrame;
        }
    }
    readGraphElements(r, root, registry, *graph, /*skipTimeline=*/true);
    graph->setFrame(frame);  // animated parameters take their values at the saved frame
    return graph;
}

std::unique_ptr<Graph> loadPipeline(const std::string& path, const NodeRegistry& registry) {
    return parsePipeline(readFileText(path, "pipeline file"), registry, path);
}

std::string serializePipeline(const Graph& graph) {
    pugi::xml_document doc;
    pugi::xml_node root = startDocument(doc, "gratin");
    root.append_attribute("format") = kPipelineFormatVersion;
    root.append_attribute("width") = graph.defaultOutputSize().width;
    root.append_attribute("height") = graph.defaultOutputSize().height;
    pugi::xml_node timeline = root.append_child("timeline");
    timeline.append_attribute("first") = graph.timeline().firstFrame;
    timeline.append_attribute("last") = graph.timeline().lastFrame;
    timeline.append_attribute("fps") = formatDouble(graph.timeline().fps).c_str();
    timeline.append_attribute("frame") = graph.frame();
    writeGraphElements(graph, root);
    return documentText(doc);
}

std::string serializeNode(const Node& node) {
    pugi::xml_document doc;
    writeNodeElement(node, doc);
    return documentText(doc);
}

std::unique_ptr<Node> parseNode(const std::string& text, const NodeRegistry& registry,
                                const std::string& baseDirectory) {
    pugi::xml_document doc;
    const pugi::xml_parse_result parsed = doc.load_buffer(text.data(), text.size());
    if (!parsed) throw Error(std::string("malformed node XML: ") + parsed.description());
    // Read in a scratch graph, which names the node and gives its errors a name.
    Graph scratch;
    scratch.setBaseDirectory(baseDirectory);
    readGraphElements(XmlReader(text, "<node>"), doc, registry, scratch);
    if (scratch.nodeCount() != 1) throw Error("the text holds no single <node>");
    return scratch.removeNode(scratch.nodeIds().front());
}

void savePipeline(const Graph& graph, const std::string& path) {
    writeFileAtomically(path, serializePipeline(graph));
}

}  // namespace gratin
