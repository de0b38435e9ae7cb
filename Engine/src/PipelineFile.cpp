#include "gratin/engine/PipelineFile.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "AtomicFile.h"
#include "XmlValues.h"
#include "gratin/engine/Error.h"
#include "gratin/engine/Text.h"

namespace gratin {
namespace {

/** Everything a reader needs to say where a problem is. */
class Reader {
public:
    Reader(const std::string& text, std::string fileName)
        : m_lines(text), m_file(std::move(fileName)) {}

    [[noreturn]] void fail(const pugi::xml_node& at, const std::string& message,
                           const std::string& nodeName = "") const {
        throw Error(message, ErrorContext{.file = m_file.empty() ? "<pipeline>" : m_file,
                                          .line = m_lines.lineOf(at),
                                          .element = at.name(),
                                          .node = nodeName});
    }

    const char* required(const pugi::xml_node& at, const char* attribute,
                         const std::string& nodeName = "") const {
        pugi::xml_attribute a = at.attribute(attribute);
        if (!a) fail(at, std::string("missing attribute '") + attribute + "'", nodeName);
        return a.value();
    }

    int requiredInt(const pugi::xml_node& at, const char* attribute,
                    const std::string& nodeName = "") const {
        int value = 0;
        const char* text = required(at, attribute, nodeName);
        if (!parseInt(text, value))
            fail(
                at,
                std::string("attribute '") + attribute + "' must be an integer, got '" + text + "'",
                nodeName);
        return value;
    }

    float optionalFloat(const pugi::xml_node& at, const char* attribute, float fallback,
                        const std::string& nodeName = "") const {
        pugi::xml_attribute a = at.attribute(attribute);
        if (!a) return fallback;
        float value = 0.f;
        if (!parseFloat(a.value(), value))
            fail(at,
                 std::string("attribute '") + attribute + "' must be a number, got '" + a.value() +
                     "'",
                 nodeName);
        return value;
    }

    double requiredDouble(const pugi::xml_node& at, const char* attribute,
                          const std::string& nodeName = "") const {
        double value = 0.0;
        const char* text = required(at, attribute, nodeName);
        if (!parseDouble(text, value))
            fail(at,
                 std::string("attribute '") + attribute + "' must be a number, got '" + text + "'",
                 nodeName);
        return value;
    }

    double optionalDouble(const pugi::xml_node& at, const char* attribute, double fallback,
                          const std::string& nodeName = "") const {
        return at.attribute(attribute) ? requiredDouble(at, attribute, nodeName) : fallback;
    }

    /** Parses "dt dv" into a Bézier handle. */
    Handle optionalHandle(const pugi::xml_node& at, const char* attribute,
                          const std::string& nodeName) const {
        pugi::xml_attribute a = at.attribute(attribute);
        if (!a) return {};
        std::istringstream in(a.value());
        std::string dt, dv, extra;
        Handle h;
        if (!(in >> dt >> dv) || (in >> extra) || !parseDouble(dt.c_str(), h.dt) ||
            !parseDouble(dv.c_str(), h.dv))
            fail(at,
                 std::string("attribute '") + attribute + "' must be two numbers 'dt dv', got '" +
                     a.value() + "'",
                 nodeName);
        return h;
    }

private:
    LineIndex m_lines;
    std::string m_file;
};

std::string joinNames(const std::vector<std::string>& names) {
    return names.empty() ? "none" : join(names);
}

std::vector<std::string> splitItems(const std::string& text) {
    std::vector<std::string> items;
    std::stringstream in(text);
    for (std::string item; std::getline(in, item, '|');) items.push_back(item);
    return items;
}

Curve readCurve(const Reader& r, const pugi::xml_node& e, const std::string& nodeName) {
    Curve curve;
    auto extrapolation = [&](const char* attribute) {
        const char* text = e.attribute(attribute).as_string("constant");
        const auto mode = extrapolationFromString(text);
        if (!mode)
            r.fail(e,
                   std::string("unknown extrapolation '") + text +
                       "' (constant, linear, repeat, "
                       "repeat-offset, mirror)",
                   nodeName);
        return *mode;
    };
    curve.setExtrapolation(extrapolation("before"), extrapolation("after"));
    for (pugi::xml_node k : e.children()) {
        if (k.type() != pugi::node_element) continue;
        if (std::string(k.name()) != "key")
            r.fail(k, "unknown element <" + std::string(k.name()) + "> in a curve", nodeName);
        Keyframe key;
        key.time = r.requiredDouble(k, "time", nodeName);
        key.value = r.requiredDouble(k, "value", nodeName);
        const char* mode = k.attribute("interpolation").as_string("linear");
        const auto interpolation = interpolationFromString(mode);
        if (!interpolation)
            r.fail(
                k,
                std::string("unknown interpolation '") + mode + "' (step, linear, hermite, bezier)",
                nodeName);
        key.interpolation = *interpolation;
        key.leftTangent = r.optionalDouble(k, "left-tangent", 0.0, nodeName);
        key.rightTangent = r.optionalDouble(k, "right-tangent", 0.0, nodeName);
        key.leftHandle = r.optionalHandle(k, "left-handle", nodeName);
        key.rightHandle = r.optionalHandle(k, "right-handle", nodeName);
        for (const Keyframe& other : curve.keys())
            if (other.time == key.time)
                r.fail(k, "two keys at time " + formatDouble(key.time), nodeName);
        curve.setKey(key);
    }
    if (curve.empty()) r.fail(e, "a curve needs at least one <key>", nodeName);
    return curve;
}

void readCurves(const Reader& r, const pugi::xml_node& e, Node& node, const std::string& name) {
    for (pugi::xml_node c : e.children()) {
        if (c.type() != pugi::node_element) continue;
        if (std::string(c.name()) != "curve")
            r.fail(c, "unknown element <" + std::string(c.name()) + "> in a parameter",
                   node.name());
        const int component = r.requiredInt(c, "component", node.name());
        try {
            node.parameters().setCurve(name, component, readCurve(r, c, node.name()));
        } catch (const Error& error) {
            if (!error.context().file.empty()) throw;
            r.fail(c, error.message(), node.name());
        }
    }
}

void readParameter(const Reader& r, const pugi::xml_node& e, Node& node) {
    const std::string& nodeName = node.name();
    const std::string name = r.required(e, "name", nodeName);
    const std::string typeName = r.required(e, "type", nodeName);
    const auto type = parameterTypeFromString(typeName);
    if (!type) r.fail(e, "parameter '" + name + "': unknown type '" + typeName + "'", nodeName);
    const std::string value = r.required(e, "value", nodeName);
    try {
        if (const Parameter* existing = node.parameters().find(name)) {
            if (existing->type() != *type)
                r.fail(e,
                       "parameter '" + name + "' is of type " + toString(existing->type()) +
                           " in node type '" + node.typeInfo().id + "', the file says " + typeName,
                       nodeName);
            node.parameters().setValueFromText(name, value);
            readCurves(r, e, node, name);
            return;
        }
        if (!node.acceptsUserParameters())
            r.fail(e, "node type '" + node.typeInfo().id + "' has no parameter '" + name + "'",
                   nodeName);
        Parameter p(name, *type);
        p.setLabel(e.attribute("label").value());
        p.setEnumItems(splitItems(e.attribute("items").value()));
        if (p.type() == ParameterType::Enum && p.enumItems().empty())
            r.fail(e, "enum parameter '" + name + "' needs at least one item (items=\"a|b\")",
                   nodeName);
        p.setRange(r.optionalFloat(e, "min", 0.f, nodeName),
                   r.optionalFloat(e, "max", 1.f, nodeName));
        if (pugi::xml_attribute d = e.attribute("default")) p.setDefault(p.parse(d.value()));
        p.setValue(p.parse(value));
        node.addUserParameter(std::move(p));
        readCurves(r, e, node, name);
    } catch (const Error& error) {
        if (!error.context().file.empty()) throw;
        r.fail(e, error.message(), nodeName);
    }
}

/** Adds the node to @p graph, then reads into it (a failure discards the whole graph anyway). */
void readNode(const Reader& r, const pugi::xml_node& e, const NodeRegistry& registry,
              Graph& graph) {
    const std::string name = r.required(e, "name");
    if (name.empty()) r.fail(e, "the node name is empty");
    const std::string type = r.required(e, "type", name);
    const int version = r.requiredInt(e, "version", name);
    if (graph.findNode(name)) r.fail(e, "two nodes are named '" + name + "'", name);
    std::unique_ptr<Node> node;
    try {
        node = registry.create(type, version);
    } catch (const Error& error) {
        r.fail(e, error.message(), name);
    }
    Node& n = graph.node(graph.addNode(std::move(node), name));
    n.setPosition({r.optionalFloat(e, "x", 0.f, name), r.optionalFloat(e, "y", 0.f, name)});
    std::set<std::string> seen;
    for (pugi::xml_node child : e.children()) {
        if (child.type() != pugi::node_element) continue;
        const std::string tag = child.name();
        if (tag != "parameter" && tag != "size" && tag != "settings")
            r.fail(child, "unknown element <" + tag + "> in a node", name);
        if (tag != "parameter" && !seen.insert(tag).second)
            r.fail(child, "a second <" + tag + ">", name);
    }
    if (pugi::xml_node size = e.child("size")) {
        try {
            n.setSizeOverride(
                Size{r.requiredInt(size, "width", name), r.requiredInt(size, "height", name)});
        } catch (const Error& error) {
            if (!error.context().file.empty()) throw;
            r.fail(size, error.message(), name);
        }
    }
    // Settings before parameters: they set the ports a parameter name must not clash with.
    if (pugi::xml_node settings = e.child("settings")) {
        SettingsContext context{graph.baseDirectory(),
                                [&](const pugi::xml_node& at, const std::string& message) {
                                    r.fail(at, message, name);
                                }};
        try {
            n.readSettings(settings, context);
        } catch (const Error& error) {
            if (!error.context().file.empty()) throw;
            r.fail(settings, error.message(), name);
        }
    }
    std::set<std::string> parameters;
    for (pugi::xml_node child : e.children("parameter")) {
        if (!parameters.insert(child.attribute("name").value()).second)
            r.fail(child,
                   std::string("a second parameter '") + child.attribute("name").value() + "'",
                   name);
        readParameter(r, child, n);
    }
}

void readConnection(const Reader& r, const pugi::xml_node& e, Graph& graph) {
    const std::string fromName = r.required(e, "from");
    const std::string outputName = r.required(e, "output");
    const std::string toName = r.required(e, "to");
    const std::string inputName = r.required(e, "input");
    Node* from = graph.findNode(fromName);
    if (!from) r.fail(e, "no node named '" + fromName + "'");
    Node* to = graph.findNode(toName);
    if (!to) r.fail(e, "no node named '" + toName + "'");
    const int output = from->outputIndex(outputName);
    if (output < 0)
        r.fail(e, "node '" + fromName + "' has no output '" + outputName +
                      "' (outputs: " + joinNames(from->outputNames()) + ")");
    const int input = to->inputIndex(inputName);
    if (input < 0)
        r.fail(e, "node '" + toName + "' has no input '" + inputName +
                      "' (inputs: " + joinNames(to->inputNames()) + ")");
    try {
        graph.connect(from->id(), output, to->id(), input);
    } catch (const Error& error) {
        r.fail(e, error.message());
    }
}

void writeCurve(pugi::xml_node& parameter, int component, const Curve& curve) {
    pugi::xml_node c = parameter.append_child("curve");
    c.append_attribute("component") = component;
    c.append_attribute("before") = toString(curve.before());
    c.append_attribute("after") = toString(curve.after());
    for (const Keyframe& key : curve.keys()) {
        pugi::xml_node k = c.append_child("key");
        k.append_attribute("time") = formatDouble(key.time).c_str();
        k.append_attribute("value") = formatDouble(key.value).c_str();
        k.append_attribute("interpolation") = toString(key.interpolation);
        // Only what differs from the defaults, so simple curves stay short.
        if (key.leftTangent != 0.0)
            k.append_attribute("left-tangent") = formatDouble(key.leftTangent).c_str();
        if (key.rightTangent != 0.0)
            k.append_attribute("right-tangent") = formatDouble(key.rightTangent).c_str();
        for (auto [name, h] :
             {std::pair{"left-handle", key.leftHandle}, std::pair{"right-handle", key.rightHandle}})
            if (h != Handle{})
                k.append_attribute(name) = (formatDouble(h.dt) + " " + formatDouble(h.dv)).c_str();
    }
}

void writeParameter(pugi::xml_node& parent, const Parameter& p, bool declaration) {
    pugi::xml_node e = parent.append_child("parameter");
    e.append_attribute("name") = p.name().c_str();
    e.append_attribute("type") = toString(p.type());
    e.append_attribute("value") = p.formatValue().c_str();
    for (int component : p.animatedComponents()) writeCurve(e, component, *p.curve(component));
    if (!declaration) return;
    e.append_attribute("default") = p.formatDefault().c_str();
    e.append_attribute("min") = formatFloat(float(p.minimum())).c_str();
    e.append_attribute("max") = formatFloat(float(p.maximum())).c_str();
    if (p.label() != p.name()) e.append_attribute("label") = p.label().c_str();
    if (!p.enumItems().empty()) e.append_attribute("items") = join(p.enumItems(), "|").c_str();
}

}  // namespace

std::unique_ptr<Graph> parsePipeline(const std::string& text, const NodeRegistry& registry,
                                     const std::string& fileName) {
    const std::string shownName = fileName.empty() ? "<pipeline>" : fileName;
    pugi::xml_document doc;
    const pugi::xml_parse_result parsed = doc.load_buffer(text.data(), text.size());
    if (!parsed)
        throw Error(std::string("malformed XML: ") + parsed.description(),
                    ErrorContext{.file = shownName, .line = LineIndex(text).lineAt(parsed.offset)});
    Reader r(text, fileName);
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
        } else if (tag == "node") {
            readNode(r, e, registry, *graph);
        } else if (tag == "connection") {
            readConnection(r, e, *graph);
        } else if (e.type() == pugi::node_element) {
            r.fail(e,
                   "unknown element <" + tag + "> (expected <timeline>, <node> or <connection>)");
        }
    }
    graph->setFrame(frame);  // animated parameters take their values at the saved frame
    return graph;
}

std::unique_ptr<Graph> loadPipeline(const std::string& path, const NodeRegistry& registry) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error("cannot open the pipeline file", ErrorContext{.file = path});
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw Error("cannot read the pipeline file", ErrorContext{.file = path});
    return parsePipeline(text.str(), registry, path);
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
    for (NodeId id : graph.nodeIds()) {
        const Node& n = graph.node(id);
        pugi::xml_node e = root.append_child("node");
        e.append_attribute("type") = n.typeInfo().id.c_str();
        e.append_attribute("version") = n.typeInfo().version;
        e.append_attribute("name") = n.name().c_str();
        e.append_attribute("x") = formatFloat(n.position().x).c_str();
        e.append_attribute("y") = formatFloat(n.position().y).c_str();
        if (const auto& size = n.sizeOverride()) {
            pugi::xml_node s = e.append_child("size");
            s.append_attribute("width") = size->width;
            s.append_attribute("height") = size->height;
        }
        for (const Parameter& p : n.parameters()) writeParameter(e, p, n.acceptsUserParameters());
        pugi::xml_node settings = e.append_child("settings");
        n.writeSettings(settings);
        if (!settings.first_child() && !settings.first_attribute()) e.remove_child(settings);
    }
    for (const Connection& c : graph.connections()) {
        const Node& from = graph.node(c.from.node);
        const Node& to = graph.node(c.to.node);
        pugi::xml_node e = root.append_child("connection");
        e.append_attribute("from") = from.name().c_str();
        e.append_attribute("output") = from.outputNames()[std::size_t(c.from.port)].c_str();
        e.append_attribute("to") = to.name().c_str();
        e.append_attribute("input") = to.inputNames()[std::size_t(c.to.port)].c_str();
    }
    std::ostringstream out;
    doc.save(out, "  ", pugi::format_indent, pugi::encoding_utf8);
    return out.str();
}

void savePipeline(const Graph& graph, const std::string& path) {
    writeFileAtomically(path, serializePipeline(graph));
}

}  // namespace gratin
