#include "gratin/engine/Node.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <utility>

#include "XmlValues.h"
#include "gratin/engine/Error.h"
#include "gratin/engine/Graph.h"

namespace gratin {

std::unique_ptr<Node> NodeHandle::createInstance() const {
    return createInstanceAs(*this);
}

std::unique_ptr<Node> BasicNodeHandle::createInstanceAs(const NodeHandle& reported) const {
    return m_factory(reported);
}

void SettingsContext::expectOnly(const pugi::xml_node& at,
                                 const std::vector<std::string>& attributes,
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

std::string SettingsContext::requiredAttribute(const pugi::xml_node& at, const char* name,
                                               const char* meaning) const {
    const pugi::xml_attribute a = at.attribute(name);
    if (!a) fail(at, std::string("missing attribute '") + name + "' (" + meaning + ")");
    return a.value();
}

void SettingsContext::readInteger(const pugi::xml_node& at, const char* name,
                                  const std::function<void(int)>& set) const {
    pugi::xml_attribute a = at.attribute(name);
    if (!a) return;
    int value = 0;
    if (!parseInt(a.value(), value))
        fail(at,
             std::string("attribute '") + name + "' must be an integer, got '" + a.value() + "'");
    try {
        set(value);
    } catch (const Error& e) {
        fail(at, e.message());
    }
}

Node::Node(const NodeHandle& handle)
    : m_handle(&handle), m_inputs(handle.info().inputs), m_outputs(handle.info().outputs) {
    m_parameters.setChangeCallback([this](const Parameter&) { markDirty(); });
}

Node::~Node() = default;

int Node::inputIndex(const std::string& name) const {
    auto it = std::find(m_inputs.begin(), m_inputs.end(), name);
    return it == m_inputs.end() ? -1 : int(it - m_inputs.begin());
}

int Node::outputIndex(const std::string& name) const {
    auto it = std::find(m_outputs.begin(), m_outputs.end(), name);
    return it == m_outputs.end() ? -1 : int(it - m_outputs.begin());
}

void Node::addUserParameter(Parameter parameter) {
    throw Error("node type '" + typeInfo().id + "' has no parameter '" + parameter.name() + "'");
}

void Node::removeUserParameter(const std::string& name) {
    throw Error("node type '" + typeInfo().id + "' has fixed parameters; cannot remove '" + name +
                "'");
}

void Node::setSizeOverride(std::optional<Size> size) {
    if (size && !size->valid())
        throw Error("output size " + size->toString() + " is not between 1x1 and " +
                    std::to_string(kMaxTextureSize) + "x" + std::to_string(kMaxTextureSize));
    if (size == m_sizeOverride) return;
    m_sizeOverride = size;
    markDirty();
}

void Node::onFrameChanged(const Timeline&, int) {}

const gl::Texture2D* Node::outputTexture(int) const {
    return nullptr;
}

void Node::writeSettings(pugi::xml_node&) const {}

void Node::readSettings(const pugi::xml_node&, const SettingsContext&) {}

std::string Node::resolvePath(const std::string& path) const {
    std::filesystem::path p(path);
    if (p.is_relative() && m_graph && !m_graph->baseDirectory().empty())
        p = std::filesystem::path(m_graph->baseDirectory()) / p;
    return p.lexically_normal().string();
}

void Node::markDirty() {
    if (m_graph) m_graph->markDirty(m_id);
}

const gl::Texture2D* Node::inputTexture(int port) const {
    if (!m_graph) return nullptr;
    const auto source = m_graph->source(m_id, port);
    if (!source) return nullptr;
    return m_graph->node(source->node).outputTexture(source->port);
}

Size Node::resolveOutputSize() const {
    if (m_sizeOverride) return *m_sizeOverride;
    if (m_graph) {
        for (int port = 0; port < inputCount(); ++port) {
            const auto source = m_graph->source(m_id, port);
            if (!source) continue;
            const Size size = m_graph->node(source->node).outputSize();
            if (!size.empty()) return size;
            break;  // the first connected input decides, even before it has rendered
        }
        return m_graph->defaultOutputSize();
    }
    return {512, 512};
}

void Node::setPorts(std::vector<std::string> inputs, std::vector<std::string> outputs) {
    if (inputs == m_inputs && outputs == m_outputs) return;
    std::vector<std::string> oldInputs = std::exchange(m_inputs, std::move(inputs));
    std::vector<std::string> oldOutputs = std::exchange(m_outputs, std::move(outputs));
    if (m_graph) m_graph->onPortsChanged(m_id, oldInputs, oldOutputs);
}

}  // namespace gratin
