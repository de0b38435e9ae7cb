#include "gratin/engine/PipelineFile.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "AtomicFile.h"
#include "PipelineXml.h"
#include "XmlValues.h"
#include "gratin/engine/Error.h"
#include "gratin/engine/Text.h"

namespace gratin {

std::unique_ptr<Graph> parsePipeline(const std::string& text, const NodeRegistry& registry,
                                     const std::string& fileName) {
    const std::string shownName = fileName.empty() ? "<pipeline>" : fileName;
    pugi::xml_document doc;
    const pugi::xml_parse_result parsed = doc.load_buffer(text.data(), text.size());
    if (!parsed)
        throw Error(std::string("malformed XML: ") + parsed.description(),
                    ErrorContext{.file = shownName, .line = LineIndex(text).lineAt(parsed.offset)});
    XmlReader r(text, fileName);
    pugi::xml_node root = doc.document_element();
    if (std::string(root.name()) != "gratin")
        r.fail(root, std::string("not a Gratin pipeline: the root element is <") + root.name() +
                         ">, expected <gratin>");
    const int format = r.requiredInt(root, "format");
    if (format < 1 || format > kPipelineFormatVersion)
        r.fail(root, "format version " + std::to_string(format) +
                         " is not supported (this Gratin "
                         "reads versions 1 to " +
                         std::to_string(kPipelineFormatVersion) + ")");

    auto graph = std::make_unique<Graph>();
    if (!fileName.empty())
        graph->setBaseDirectory(std::filesystem::absolute(fileName).parent_path().string());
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
    pugi::xml_node declaration = doc.append_child(pugi::node_declaration);
    declaration.append_attribute("version") = "1.0";
    declaration.append_attribute("encoding") = "UTF-8";
    pugi::xml_node root = doc.append_child("gratin");
    root.append_attribute("format") = kPipelineFormatVersion;
    root.append_attribute("width") = graph.defaultOutputSize().width;
    root.append_attribute("height") = graph.defaultOutputSize().height;
    pugi::xml_node timeline = root.append_child("timeline");
    timeline.append_attribute("first") = graph.timeline().firstFrame;
    timeline.append_attribute("last") = graph.timeline().lastFrame;
    timeline.append_attribute("fps") = formatDouble(graph.timeline().fps).c_str();
    timeline.append_attribute("frame") = graph.frame();
    writeGraphElements(graph, root);
    std::ostringstream out;
    doc.save(out, "  ", pugi::format_indent, pugi::encoding_utf8);
    return out.str();
}

void savePipeline(const Graph& graph, const std::string& path) {
    writeFileAtomically(path, serializePipeline(graph));
}

}  // namespace gratin
