#include "gratin/Pipeline.h"

#include <optional>

#include "gratin/engine/core/Assignment.h"
#include "gratin/engine/core/Grouping.h"
#include "gratin/engine/core/Log.h"
#include "gratin/engine/core/Text.h"
#include "gratin/engine/gl/ContextSetAside.h"
#include "gratin/engine/gl/GpuTransfer.h"
#include "gratin/engine/io/PipelineFile.h"
#include "gratin/engine/library/NodeLibrary.h"
#include "gratin/nodes/BuiltinNodes.h"
#include "gratin/nodes/GenericObjectNode.h"
#include "gratin/nodes/ImageInputNode.h"
#include "gratin/nodes/OutputFile.h"
#include "gratin/nodes/Provenance.h"
#include "gratin/nodes/VolumeNode.h"

namespace gratin {
namespace {

std::string describe(const std::vector<EvaluationError::Failure>& failures) {
    std::vector<std::string> lines;
    for (const auto& f : failures) lines.push_back("node '" + f.node + "': " + f.message);
    return (failures.size() == 1 ? "a node failed: " : "nodes failed: ") + join(lines, "; ");
}

struct PortName {
    std::string node;
    std::string port;  ///< empty: the node's only port
};

/** "node.port", or "node" alone. Node names may hold dots ("v1.2"): the port is after the
 *  last one when that names a port, else the whole text is a node. */
PortName splitPort(const Graph& graph, const std::string& text) {
    if (graph.findNode(text)) return {text, ""};
    const auto dot = text.rfind('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == text.size())
        throw Error("no node named '" + text + "' (ports are named \"node.port\")");
    return {text.substr(0, dot), text.substr(dot + 1)};
}

/** The index of @p port among @p names, or the only one when @p port is empty. */
int portIndex(const Node& node, const std::string& port, const std::vector<std::string>& names,
              const char* kind) {
    if (port.empty()) {
        if (names.size() == 1) return 0;
        throw Error("node '" + node.name() + "' has " + std::to_string(names.size()) + " " + kind +
                    "s (" + join(names) + "): name one, \"" + node.name() + ".PORT\"");
    }
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == port) return int(i);
    throw Error("node '" + node.name() + "' has no " + kind + " '" + port + "' (its " + kind +
                "s: " + (names.empty() ? "none" : join(names)) + ")");
}

}  // namespace

class Pipeline::CallScope {
public:
    explicit CallScope(Pipeline& pipeline) : m_pipeline(pipeline) {
        if (m_pipeline.m_callDepth == 0) {
            if (m_pipeline.m_restoreCallersContext) m_callers.emplace();
            // None while it is made. If this throws, the depth stays as it was.
            if (m_pipeline.m_context) m_pipeline.m_context->makeCurrent();
        }
        ++m_pipeline.m_callDepth;
    }
    ~CallScope() { --m_pipeline.m_callDepth; }  // m_callers, if any, restores the caller's
    CallScope(const CallScope&) = delete;
    CallScope& operator=(const CallScope&) = delete;

private:
    Pipeline& m_pipeline;
    std::optional<gl::ContextSetAside> m_callers;
};

EvaluationError::EvaluationError(std::vector<Failure> failures)
    : Error(describe(failures)), m_failures(std::move(failures)) {}

Pipeline::Pipeline() : Pipeline(Options{}) {}

Pipeline::Pipeline(Options options) : m_restoreCallersContext(options.restoreCallersContext) {
    // The context is made current when it is made: inside the scope, so that a caller's
    // context is given back. Plugins may make GL objects while they register.
    const CallScope scope(*this);
    m_context = gl::HeadlessContext::create(options.context);
    loadTypes(options);
    m_graph = std::make_unique<Graph>();
}

Pipeline::Pipeline(const std::string& file, Options options)
    : m_restoreCallersContext(options.restoreCallersContext) {
    const CallScope scope(*this);
    m_context = gl::HeadlessContext::create(options.context);
    loadTypes(options);
    m_graph = loadPipeline(file, *m_registry);
}

Pipeline::~Pipeline() {
    // The graph's textures, buffers and programs are deleted while their context is current.
    if (!m_context) return;
    try {
        const CallScope scope(*this);
        if (m_graph) m_graph->releaseGpuResources();
        m_graph.reset();
    } catch (const std::exception& e) {
        logWarning(std::string("a pipeline's GPU resources were not released: ") + e.what());
        m_graph.reset();  // its GL objects, without a context, are left to the driver
    }
}

void Pipeline::loadTypes(const Options& options) {
    m_registry = std::make_unique<NodeRegistry>();
    nodes::registerBuiltinNodes(*m_registry);
    if (options.nodeLibrary)
        m_libraryErrors = NodeLibrary::load(*m_registry, NodeLibrary::searchPath()).errors;
}

Node& Pipeline::add(const std::string& typeId, const std::string& name) {
    const NodeHandle* handle = m_registry->findLatest(typeId);
    if (!handle) throw Error("unknown node type '" + typeId + "'");
    // A script names nodes to find them again: a taken name is a mistake, not a new name.
    if (m_graph->findNode(name)) throw Error("a node named '" + name + "' exists already");
    const NodeId id = m_graph->addNode(handle->createInstance(), name);
    return m_graph->node(id);
}

nodes::ImageInputNode& Pipeline::addImage(const std::string& name, Image image) {
    auto& input = add<nodes::ImageInputNode>(name);
    try {
        input.setImage(std::move(image));
    } catch (...) {
        m_graph->removeNode(input.id());
        throw;
    }
    return input;
}

nodes::GenericObjectNode& Pipeline::addMesh(const std::string& name, MeshData mesh) {
    auto& object = add<nodes::GenericObjectNode>(name);
    try {
        object.setMeshData(std::move(mesh));
    } catch (const Error& e) {
        m_graph->removeNode(object.id());
        throw Error(e.message(), ErrorContext{.node = name});
    }
    return object;
}

nodes::VolumeNode& Pipeline::addVolume(const std::string& name, VolumeData volume) {
    auto& node = add<nodes::VolumeNode>(name);
    try {
        node.setVolumeData(std::move(volume));
    } catch (const Error& e) {
        m_graph->removeNode(node.id());
        throw Error(e.message(), ErrorContext{.node = name});
    }
    return node;
}

void Pipeline::remove(const std::string& name) {
    const CallScope scope(*this);
    Node& n = node(name);  // maybe inside a group: its own graph removes it
    std::unique_ptr<Node> removed = n.graph()->removeNode(n.id());
    removed->clean();  // the GL objects go now, with the context current
}

Node& Pipeline::node(const std::string& path) {
    if (Node* found = findNodeByPath(*m_graph, path)) return *found;
    throw Error("no node named '" + path + "'");
}

void Pipeline::connect(const std::string& from, const std::string& to) {
    const PortName source = splitPort(*m_graph, from);
    const PortName target = splitPort(*m_graph, to);
    Node& producer = node(source.node);
    Node& consumer = node(target.node);
    if (producer.graph() != consumer.graph())
        throw Error("'" + source.node + "' and '" + target.node +
                    "' are not in the same graph: connect a group's inner nodes inside it, "
                    "and the group by its ports outside");
    producer.graph()->connect(
        {producer.id(), portIndex(producer, source.port, producer.outputNames(), "output")},
        {consumer.id(), portIndex(consumer, target.port, consumer.inputNames(), "input")});
}

void Pipeline::disconnect(const std::string& to) {
    const PortName target = splitPort(*m_graph, to);
    Node& consumer = node(target.node);
    consumer.graph()->disconnect(
        {consumer.id(), portIndex(consumer, target.port, consumer.inputNames(), "input")});
}

void Pipeline::set(const std::string& target, const std::string& value) {
    assign(*m_graph, target, value);
}

EvaluationStats Pipeline::evaluate() {
    const CallScope scope(*this);
    const EvaluationStats stats = m_graph->evaluate();
    std::vector<EvaluationError::Failure> failures;
    for (NodeId id : m_graph->nodeIds()) {
        const Node& n = m_graph->node(id);
        if (!n.error().empty()) failures.push_back({n.name(), n.error()});
    }
    if (!failures.empty()) throw EvaluationError(std::move(failures));
    return stats;
}

void Pipeline::setKeepIntermediates(bool on) {
    m_graph->setTransientOutputs(!on);
}

Image Pipeline::render(const std::string& name, const std::string& port) {
    Node& target = node(name);
    const int index = portIndex(target, port, target.outputNames(), "output");
    // The node read stays; a released one runs again.
    if (m_graph->transientOutputs())
        m_graph->setTransientOutputs(true, {outermostNode(target).id()});
    const CallScope scope(*this);  // evaluation and readback in one
    evaluate();
    const gl::Texture2D* texture = target.outputTexture(index);
    if (!texture)
        throw Error("output '" + target.outputNames()[std::size_t(index)] +
                        "' holds no image (a node that draws nothing)",
                    ErrorContext{.node = name});
    return gl::readbackImage(*texture);
}

void Pipeline::writeImage(const std::string& file, const std::string& name,
                          const std::string& port) {
    const Image image = render(name, port);
    const Node& target = node(name);
    const int index = portIndex(target, port, target.outputNames(), "output");
    const CallScope scope(*this);
    const ImageText provenance =
        nodes::holdsProvenance(file)
            ? nodes::provenanceOfOutput(target, index, &m_inputHashes).toText()
            : ImageText{};
    nodes::writeOutputFile(file, {ImageLayer{"", image}}, target.outputMetadata(index),
                           readers::TiffSamples::Float32, provenance);
}

void Pipeline::save(const std::string& file) const {
    savePipeline(*m_graph, file);
}

}  // namespace gratin
