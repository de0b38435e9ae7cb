#include "NodeSettingsXml.h"

#include <algorithm>
#include <map>
#include <sstream>

#include "gratin/engine/core/GroupNode.h"
#include "gratin/engine/generic/GenericCameraNode.h"
#include "gratin/engine/generic/GenericNode.h"

namespace gratin {
namespace {

/** What <settings> may hold for one node, and the failures of that node. */
class SettingsReader {
public:
    SettingsReader(const XmlReader& reader, const Node& node) : m_reader(reader), m_node(node) {}

    [[noreturn]] void fail(const pugi::xml_node& at, const std::string& message) const {
        m_reader.fail(at, message, m_node.name());
    }

    /** Fails at the first attribute or child element not listed. */
    void expectOnly(const pugi::xml_node& at, const std::vector<std::string>& attributes,
                    const std::vector<std::string>& children) const {
        auto listed = [](const std::vector<std::string>& names, const char* name) {
            return std::find(names.begin(), names.end(), name) != names.end();
        };
        for (pugi::xml_attribute a : at.attributes())
            if (!listed(attributes, a.name()))
                fail(at, std::string("unknown attribute '") + a.name() + "'");
        for (pugi::xml_node child : at.children())
            if (child.type() == pugi::node_element && !listed(children, child.name()))
                fail(child, std::string("unknown element <") + child.name() + ">");
    }

    /** Runs @p read; an Error without a file becomes one at @p at. */
    template <class Read>
    void at(const pugi::xml_node& at, Read&& read) const {
        try {
            read();
        } catch (const Error& error) {
            if (!error.context().file.empty()) throw;
            fail(at, error.message());
        }
    }

private:
    const XmlReader& m_reader;
    const Node& m_node;
};

std::vector<std::string> declaredNames(const Node& node) {
    std::vector<std::string> names;
    for (const Setting& s : node.settings()) names.push_back(s.name());
    return names;
}

void readDeclared(const SettingsReader& r, const pugi::xml_node& settings, Node& node) {
    for (const Setting& s : node.settings()) {
        const pugi::xml_attribute a = settings.attribute(s.name().c_str());
        if (!a) {
            if (s.required())
                r.fail(settings, "missing attribute '" + s.name() + "' (" + s.help() + ")");
            // Omitted because it was at its default: so it is, whatever the node held before
            // (a node type's file may have set another).
            if (s.omittedAtDefault()) node.setSetting(s.name(), s.defaultText());
            continue;
        }
        std::string value;
        try {
            value = s.normalize(a.value());
        } catch (const Error&) {
            r.fail(settings, "attribute '" + s.name() + "' must be " + s.expects() + ", got '" +
                                 a.value() + "'");
        }
        r.at(settings, [&] {
            try {
                node.setSetting(s.name(), value);
            } catch (const Error& refused) {
                throw Error("attribute '" + s.name() + "': " + refused.message());
            }
        });
    }
}

void writeDeclared(const Node& node, pugi::xml_node& settings) {
    for (const Setting& s : node.settings())
        if (!s.omittedAtDefault() || s.text() != s.defaultText())
            settings.append_attribute(s.name().c_str()) = s.text().c_str();
}

// --- The generic kinds -------------------------------------------------------------------------

constexpr const char* kRenderAttributes[] = {"clear", "blend", "depth", "filter", "wrap"};

std::string formatClear(const glm::vec4& c) {
    return formatFloat(c.r) + " " + formatFloat(c.g) + " " + formatFloat(c.b) + " " +
           formatFloat(c.a);
}

void readRenderSettings(const SettingsReader& r, const pugi::xml_node& settings,
                        GenericNode& node) {
    RenderSettings render = node.defaultRenderSettings();
    auto choice = [&](const char* name, const auto& names, auto& field) {
        pugi::xml_attribute a = settings.attribute(name);
        if (!a) return;
        const auto value = names.parse(a.value());
        if (!value)
            r.fail(settings, std::string("attribute '") + name + "' must be one of " +
                                 names.list() + ", got '" + a.value() + "'");
        field = *value;
    };
    choice("blend", kBlendNames, render.blend);
    choice("depth", kDepthTestNames, render.depth);
    choice("filter", kFilterNames, render.filter);
    choice("wrap", kWrapNames, render.wrap);
    if (pugi::xml_attribute a = settings.attribute("clear")) {
        std::istringstream in(a.value());
        std::string token, extra;
        bool valid = true;
        for (int i = 0; i < 4 && valid; ++i)
            valid = (in >> token) && parseFloat(token.c_str(), render.clear[i]);
        if (!valid || (in >> extra))
            r.fail(settings, std::string("attribute 'clear' must be 4 numbers (r g b a), got '") +
                                 a.value() + "'");
    }
    node.setRenderSettings(render);
}

void writeRenderSettings(const GenericNode& node, pugi::xml_node& settings) {
    // Only what differs from the kind's defaults, so simple nodes stay short.
    const RenderSettings defaults = node.defaultRenderSettings();
    const RenderSettings& render = node.renderSettings();
    if (render.clear != defaults.clear)
        settings.append_attribute("clear") = formatClear(render.clear).c_str();
    if (render.blend != defaults.blend) settings.append_attribute("blend") = toString(render.blend);
    if (render.depth != defaults.depth) settings.append_attribute("depth") = toString(render.depth);
    if (render.filter != defaults.filter)
        settings.append_attribute("filter") = toString(render.filter);
    if (render.wrap != defaults.wrap) settings.append_attribute("wrap") = toString(render.wrap);
}

void readCamera(const SettingsReader& r, const pugi::xml_node& settings, GenericCameraNode& mesh) {
    const pugi::xml_attribute a = settings.attribute("camera");
    if (!a) return;
    const auto camera = Camera::parse(a.value());
    if (!camera)
        r.fail(settings, std::string("attribute 'camera' must be 'tx ty tz distance yaw pitch fov' "
                                     "(distance > 0, 0 < fov < 180), got '") +
                             a.value() + "'");
    mesh.setCamera(*camera);
}

void readPortsAndShaders(const SettingsReader& r, const pugi::xml_node& settings,
                         GenericNode& node) {
    std::vector<std::string> inputs, outputs;
    std::map<gl::ShaderStage, std::string> sources;
    const auto stages = node.editableStages();
    for (pugi::xml_node child : settings.children()) {
        if (child.type() != pugi::node_element) continue;
        const std::string tag = child.name();
        if (tag == "input" || tag == "output") {
            r.expectOnly(child, {"name"}, {});
            const std::string port = child.attribute("name").value();
            if (port.empty()) r.fail(child, "missing attribute 'name'");
            (tag == "input" ? inputs : outputs).push_back(port);
            continue;
        }
        r.expectOnly(child, {"stage"}, {});
        const std::string stageName = child.attribute("stage").value();
        const auto stage = gl::kShaderStageNames.parse(stageName);
        if (!stage) r.fail(child, "unknown shader stage '" + stageName + "'");
        if (std::find(stages.begin(), stages.end(), *stage) == stages.end())
            r.fail(child, "node '" + node.name() + "' has no editable " + stageName + " stage");
        if (sources.count(*stage)) r.fail(child, "a second " + stageName + " shader");
        // Code holding "]]>" is saved as several CDATA sections: join them all.
        std::string code;
        for (pugi::xml_node part : child.children()) code += part.value();
        sources[*stage] = std::move(code);
    }
    r.at(settings, [&] { node.setPortNames(std::move(inputs), std::move(outputs)); });
    for (auto& [stage, code] : sources) node.setSource(stage, std::move(code));
}

void readGeneric(const SettingsReader& r, const pugi::xml_node& settings, GenericNode& node) {
    auto* mesh = dynamic_cast<GenericCameraNode*>(&node);
    std::vector<std::string> attributes = declaredNames(node);
    attributes.insert(attributes.end(), {"glsl"});
    attributes.insert(attributes.end(), std::begin(kRenderAttributes), std::end(kRenderAttributes));
    if (mesh) attributes.push_back("camera");
    r.expectOnly(settings, attributes, {"input", "output", "shader"});
    readRenderSettings(r, settings, node);
    readDeclared(r, settings, node);
    if (mesh) readCamera(r, settings, *mesh);
    if (pugi::xml_attribute glsl = settings.attribute("glsl")) node.setGlslVersion(glsl.value());
    readPortsAndShaders(r, settings, node);
}

void writeGeneric(const GenericNode& node, pugi::xml_node& settings) {
    settings.append_attribute("glsl") = node.glslVersion().c_str();
    writeRenderSettings(node, settings);
    writeDeclared(node, settings);
    if (auto* mesh = dynamic_cast<const GenericCameraNode*>(&node))
        settings.append_attribute("camera") = mesh->camera().format().c_str();
    for (const std::string& name : node.inputNames())
        settings.append_child("input").append_attribute("name") = name.c_str();
    for (const std::string& name : node.outputNames())
        settings.append_child("output").append_attribute("name") = name.c_str();
    for (gl::ShaderStage stage : node.editableStages()) {
        if (node.isOptionalStage(stage) && !node.hasCode(stage)) continue;  // absent stays absent
        pugi::xml_node shader = settings.append_child("shader");
        shader.append_attribute("stage") = gl::toString(stage);
        shader.append_child(pugi::node_cdata).set_value(node.source(stage).c_str());
    }
}

}  // namespace

void readNodeSettings(const XmlReader& reader, const pugi::xml_node& settings, Node& node,
                      const std::string& baseDirectory,
                      const std::function<void(const pugi::xml_node&, Graph&)>& readGraph) {
    const SettingsReader r(reader, node);
    if (auto* group = dynamic_cast<GroupNode*>(&node)) {
        r.expectOnly(settings, {}, {"graph"});
        const pugi::xml_node graph = settings.child("graph");
        if (!graph) r.fail(settings, "a group needs its <graph>");
        auto inner = std::make_unique<Graph>();
        inner->setBaseDirectory(baseDirectory);
        readGraph(graph, *inner);
        r.at(settings, [&] { group->setInner(std::move(inner)); });
    } else if (auto* generic = dynamic_cast<GenericNode*>(&node)) {
        r.at(settings, [&] { readGeneric(r, settings, *generic); });
    } else {
        r.expectOnly(settings, declaredNames(node), {});
        readDeclared(r, settings, node);
    }
}

void writeNodeSettings(const Node& node, pugi::xml_node& settings) {
    if (auto* group = dynamic_cast<const GroupNode*>(&node)) {
        pugi::xml_node graph = settings.append_child("graph");
        writeGraphElements(group->inner(), graph);
    } else if (auto* generic = dynamic_cast<const GenericNode*>(&node)) {
        writeGeneric(*generic, settings);
    } else {
        writeDeclared(node, settings);
    }
}

}  // namespace gratin
