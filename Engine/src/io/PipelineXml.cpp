#include "PipelineXml.h"

#include <set>
#include <sstream>

#include "NodeSettingsXml.h"
#include "gratin/engine/core/Text.h"

namespace gratin {
namespace {

std::string joinNames(const std::vector<std::string>& names) {
    return names.empty() ? "none" : join(names);
}

std::vector<std::string> splitItems(const std::string& text) {
    std::vector<std::string> items;
    std::stringstream in(text);
    for (std::string item; std::getline(in, item, '|');) items.push_back(item);
    return items;
}

Curve readCurve(const XmlReader& r, const pugi::xml_node& e, const std::string& nodeName) {
    Curve curve;
    auto extrapolation = [&](const char* attribute) {
        const char* text = e.attribute(attribute).as_string("constant");
        const auto mode = kExtrapolationNames.parse(text);
        if (!mode)
            r.fail(e,
                   std::string("unknown extrapolation '") + text + "' (" +
                       kExtrapolationNames.list() + ")",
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
        const auto interpolation = kInterpolationNames.parse(mode);
        if (!interpolation)
            r.fail(k,
                   std::string("unknown interpolation '") + mode + "' (" +
                       kInterpolationNames.list() + ")",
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

void readCurves(const XmlReader& r, const pugi::xml_node& e, Node& node, const std::string& name) {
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

void readParameter(const XmlReader& r, const pugi::xml_node& e, Node& node) {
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

void readConnection(const XmlReader& r, const pugi::xml_node& e, Graph& graph) {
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

void readNodeContents(const XmlReader& r, const pugi::xml_node& e, Node& n,
                      const NodeRegistry& registry, const std::string& baseDirectory) {
    const std::string& name = n.name();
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
    if (pugi::xml_node settings = e.child("settings"))
        readNodeSettings(r, settings, n, baseDirectory,
                         [&](const pugi::xml_node& at, Graph& inner) {
                             readGraphElements(r, at, registry, inner, false);
                         });
    std::set<std::string> parameters;
    for (pugi::xml_node child : e.children("parameter")) {
        if (!parameters.insert(child.attribute("name").value()).second)
            r.fail(child,
                   std::string("a second parameter '") + child.attribute("name").value() + "'",
                   name);
        readParameter(r, child, n);
    }
}

namespace {

/** Creates the node, adds it to @p graph, then reads into it (a failure discards the graph). */
void readNode(const XmlReader& r, const pugi::xml_node& e, const NodeRegistry& registry,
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
    readNodeContents(r, e, n, registry, graph.baseDirectory());
}

}  // namespace

void readGraphElements(const XmlReader& r, const pugi::xml_node& parent,
                       const NodeRegistry& registry, Graph& graph, bool skipTimeline) {
    for (pugi::xml_node e : parent.children()) {
        if (e.type() != pugi::node_element) continue;
        const std::string tag = e.name();
        if (skipTimeline && tag == "timeline") continue;
        if (tag == "node")
            readNode(r, e, registry, graph);
        else if (tag == "connection")
            readConnection(r, e, graph);
        else
            r.fail(e, "unknown element <" + tag + "> (expected <node> or <connection>)");
    }
}

pugi::xml_node startDocument(pugi::xml_document& doc, const char* root) {
    pugi::xml_node declaration = doc.append_child(pugi::node_declaration);
    declaration.append_attribute("version") = "1.0";
    declaration.append_attribute("encoding") = "UTF-8";
    return doc.append_child(root);
}

std::string documentText(const pugi::xml_document& doc) {
    std::ostringstream out;
    doc.save(out, "  ", pugi::format_indent, pugi::encoding_utf8);
    return out.str();
}

pugi::xml_node openDocument(pugi::xml_document& doc, const std::string& text,
                            const std::string& fileName, const char* root, const char* what,
                            int newestFormat) {
    const std::string where = fileName.empty() ? "<pipeline>" : fileName;
    // A file that is not XML at all (an image, a mesh, an empty file) says so, rather than
    // what the XML parser makes of its first bytes.
    const std::size_t first = text.find_first_not_of(" \t\r\n");
    // UTF-16 and UTF-32 (with or without a byte order mark) hold NULs and are XML: pugixml
    // reads them.
    const bool wide = text.rfind("\xff\xfe", 0) == 0 || text.rfind("\xfe\xff", 0) == 0 ||
                      text.rfind(std::string("<\0", 2), 0) == 0 ||
                      text.rfind(std::string("\0<", 2), 0) == 0 ||
                      text.rfind(std::string("\0\0", 2), 0) == 0;
    const bool binary = !wide && text.find('\0') < 4096;
    if (first == std::string::npos)
        throw Error(std::string("not a Gratin ") + what + ": the file is empty",
                    ErrorContext{.file = where});
    if (!wide && ((text[first] != '<' && text.compare(first, 3, "\xef\xbb\xbf") != 0) || binary))
        throw Error(std::string("not a Gratin ") + what + ": the file is not XML" +
                        (binary ? " (it holds binary data)" : ""),
                    ErrorContext{.file = where});
    const pugi::xml_parse_result parsed = doc.load_buffer(text.data(), text.size());
    if (!parsed)
        throw Error(std::string("malformed XML: ") + parsed.description(),
                    ErrorContext{.file = where, .line = LineIndex(text).lineAt(parsed.offset)});
    const XmlReader r(text, fileName);
    pugi::xml_node element = doc.document_element();
    if (std::string(element.name()) != root)
        r.fail(element, std::string("not a Gratin ") + what + ": the root element is <" +
                            element.name() + ">, expected <" + root + ">");
    const int format = r.requiredInt(element, "format");
    if (format < 1 || format > newestFormat)
        r.fail(element, "format version " + std::to_string(format) +
                            " is not supported (this Gratin reads versions 1 to " +
                            std::to_string(newestFormat) + ")");
    return element;
}

void writeNodeElement(const Node& n, pugi::xml_node& parent) {
    pugi::xml_node e = parent.append_child("node");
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
    writeNodeSettings(n, settings);
    if (!settings.first_child() && !settings.first_attribute()) e.remove_child(settings);
}

void writeGraphElements(const Graph& graph, pugi::xml_node& parent) {
    for (NodeId id : graph.nodeIds()) writeNodeElement(graph.node(id), parent);
    for (const Connection& c : graph.connections()) {
        const Node& from = graph.node(c.from.node);
        const Node& to = graph.node(c.to.node);
        pugi::xml_node e = parent.append_child("connection");
        e.append_attribute("from") = from.name().c_str();
        e.append_attribute("output") = from.outputNames()[std::size_t(c.from.port)].c_str();
        e.append_attribute("to") = to.name().c_str();
        e.append_attribute("input") = to.inputNames()[std::size_t(c.to.port)].c_str();
    }
}

}  // namespace gratin
