#include "gratin/engine/core/Node.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <utility>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Graph.h"

namespace gratin {

std::unique_ptr<Node> NodeHandle::createInstance() const {
    return createInstanceAs(*this);
}

std::unique_ptr<Node> BasicNodeHandle::createInstanceAs(const NodeHandle& reported) const {
    return m_factory(reported);
}

Node::Node(const NodeHandle& handle)
    : m_handle(&handle),
      m_handleOwner(handle.weak_from_this().lock()),
      m_inputs(handle.info().inputs),
      m_outputs(handle.info().outputs) {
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

void Node::setSetting(const std::string& name, const std::string& text) {
    const Setting& setting = m_settings.at(name);
    const std::string value = setting.normalize(text);
    if (value == setting.text()) return;
    setting.setText(value);
    markDirty();
}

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

const RasterMetadata* Node::inputMetadata(int port) const {
    if (!m_graph) return nullptr;
    const auto source = m_graph->source(m_id, port);
    return source ? m_graph->node(source->node).outputMetadata(source->port) : nullptr;
}

const RasterMetadata* Node::outputMetadata(int) const {
    const int port = firstConnectedInput();
    return port >= 0 ? inputMetadata(port) : nullptr;
}

int Node::firstConnectedInput() const {
    if (!m_graph) return -1;
    for (int port = 0; port < inputCount(); ++port)
        if (m_graph->source(m_id, port)) return port;
    return -1;
}

Size Node::resolveOutputSize() const {
    if (m_sizeOverride) return *m_sizeOverride;
    if (m_graph) {
        // The first connected input decides, even before it has rendered.
        if (const int port = firstConnectedInput(); port >= 0) {
            const auto source = m_graph->source(m_id, port);
            const Size size = m_graph->node(source->node).outputSize();
            if (!size.empty()) return size;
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
