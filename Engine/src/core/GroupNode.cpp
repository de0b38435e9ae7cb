#include "gratin/engine/core/GroupNode.h"

#include <set>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Text.h"

namespace gratin {
namespace {

NodeTypeInfo proxyInfo(const char* id, const char* name, std::vector<std::string> inputs,
                       std::vector<std::string> outputs) {
    NodeTypeInfo info;
    info.id = id;
    info.name = name;
    info.path = "Group/";
    info.description = std::string(name) + " of the group this node is in.";
    info.inputs = std::move(inputs);
    info.outputs = std::move(outputs);
    return info;
}

/** The "port" setting of a proxy: the name of the group's port it stands for. */
Setting portSetting(std::string& port) {
    return Setting::text("port")
        .setLabel("Port")
        .setHelp("the group's port this node stands for")
        .setRequired()
        .bindText([&port] { return port; },
                  [&port](const std::string& name) {
                      if (name.empty() || name.find_first_of(" \t\n/") != std::string::npos)
                          throw Error("must name the group's port (no spaces or '/'), got '" +
                                      name + "'");
                      port = name;
                  });
}

}  // namespace

// ------------------------------------------------------------------------------------------------

const NodeHandle& GroupNode::handle() {
    static const BasicNodeHandle h(
        [] {
            NodeTypeInfo info;
            info.id = kTypeId;
            info.version = kVersion;
            info.name = "Group";
            info.path = "Group/";
            info.description = "Nodes folded into one; same results as the unfolded nodes.";
            info.help =
                "A group holds a graph of its own. Its inputs and outputs are the 'Group input'\n"
                "and 'Group output' nodes inside it. Parameters of the inner nodes stay editable\n"
                "(in the CLI: --set group/inner.param=value).";
            return info;
        }(),
        [](const NodeHandle& h) { return std::make_unique<GroupNode>(h); });
    return h;
}

GroupNode::GroupNode(const NodeHandle& handle) : Node(handle), m_inner(std::make_unique<Graph>()) {
    // An edit inside makes the group dirty outside, except the marks of its own evaluation.
    adoptInner();
}

GroupNode::~GroupNode() = default;

void GroupNode::adoptInner() {
    m_inner->m_group = this;
    // An edit inside makes the group dirty outside; a mark made while the group itself runs
    // its inner graph is remembered and passed on when it is done.
    m_inner->setDirtyCallback([this] {
        if (m_applying)
            m_markedWhileApplying = true;
        else
            markDirty();
    });
    m_inner->setLogErrors(false);  // the group reports them, with the inner node's name
}

void GroupNode::refreshPorts() {
    m_inputProxies.clear();
    m_outputProxies.clear();
    std::vector<std::string> inputs, outputs;
    for (NodeId id : m_inner->nodeIds()) {
        Node& n = m_inner->node(id);
        if (auto* in = dynamic_cast<GroupInputNode*>(&n)) {
            in->setGroup(this, int(m_inputProxies.size()));
            m_inputProxies.push_back(id);
            inputs.push_back(in->port());
        } else if (auto* out = dynamic_cast<GroupOutputNode*>(&n)) {
            m_outputProxies.push_back(id);
            outputs.push_back(out->port());
        }
    }
    for (const auto* names : {&inputs, &outputs}) {
        std::set<std::string> unique(names->begin(), names->end());
        if (unique.size() != names->size())
            throw Error("two ports of group '" + name() + "' have the same name");
    }
    setPorts(std::move(inputs), std::move(outputs));
}

void GroupNode::apply() {
    m_applying = true;
    m_markedWhileApplying = false;
    struct Reset {
        bool& flag;
        ~Reset() { flag = false; }
    } reset{m_applying};
    if (graph()) {
        // A group made from a node file keeps the node file's folder for its relative paths.
        if (m_inner->baseDirectory().empty()) m_inner->setBaseDirectory(graph()->baseDirectory());
        m_inner->setDefaultOutputSize(graph()->defaultOutputSize());
        if (m_inner->timeline() != graph()->timeline()) m_inner->setTimeline(graph()->timeline());
        if (m_inner->frame() != graph()->frame()) m_inner->setFrame(graph()->frame());
    }
    // What feeds the group changed: everything the inputs reach inside must re-run.
    if (inputsChanged())
        for (NodeId proxy : m_inputProxies) m_inner->markDirty(proxy);
    m_markedWhileApplying = false;  // marks made so far are run by this evaluation
    m_inner->evaluate();
    // Errors of every inner node, not only of those that ran now: a node that failed earlier
    // and did not re-run still fails.
    std::vector<std::string> errors;
    for (NodeId id : m_inner->nodeIds())
        if (const Node& n = m_inner->node(id); !n.error().empty())
            errors.push_back("node '" + n.name() + "': " + n.error());
    if (!errors.empty()) setError(join(errors, "; "));
    // Marks made while the inner graph ran (a node dirtying another) wait for the next
    // evaluation, as in any graph: the group is dirty again outside.
    if (m_markedWhileApplying) {
        m_applying = false;
        markDirty();
    }
}

void GroupNode::clean() {
    m_inner->releaseGpuResources();
}

void GroupNode::onFrameChanged(const Timeline& timeline, int frame) {
    m_inner->setTimeline(timeline);
    m_inner->setFrame(frame);  // marks what moves inside, and through the callback the group
}

const gl::Texture2D* GroupNode::outputTexture(int port) const {
    if (port < 0 || port >= int(m_outputProxies.size())) return nullptr;
    return dynamic_cast<const GroupOutputNode&>(m_inner->node(m_outputProxies[std::size_t(port)]))
        .source();
}

const RasterMetadata* GroupNode::outputMetadata(int port) const {
    if (port < 0 || port >= int(m_outputProxies.size())) return nullptr;
    return m_inner->node(m_outputProxies[std::size_t(port)]).outputMetadata(0);
}

Size GroupNode::groupInputSize(int port) const {
    if (!graph()) return {};
    const auto source = graph()->source(id(), port);
    return source ? graph()->node(source->node).outputSize() : Size{};
}

Size GroupNode::outputSize() const {
    // The size of what feeds the first output proxy inside.
    if (m_outputProxies.empty()) return {};
    const auto source = m_inner->source(m_outputProxies.front(), 0);
    return source ? m_inner->node(source->node).outputSize() : Size{};
}

void GroupNode::setInner(std::unique_ptr<Graph> inner) {
    m_inner = std::move(inner);
    adoptInner();
    refreshPorts();
}

// ------------------------------------------------------------------------------------------------

const NodeHandle& GroupInputNode::handle() {
    static const BasicNodeHandle h(
        proxyInfo(kTypeId, "Group input", {}, {"image"}),
        [](const NodeHandle& h) { return std::make_unique<GroupInputNode>(h); });
    return h;
}

GroupInputNode::GroupInputNode(const NodeHandle& handle) : Node(handle) {
    declareSetting(portSetting(m_port));
}

void GroupInputNode::setGroup(const GroupNode* group, int index) {
    m_group = group;
    m_index = index;
}

const gl::Texture2D* GroupInputNode::outputTexture(int port) const {
    return port == 0 && m_group ? m_group->groupInputTexture(m_index) : nullptr;
}

Size GroupInputNode::outputSize() const {
    return m_group ? m_group->groupInputSize(m_index) : Size{};
}

const RasterMetadata* GroupInputNode::outputMetadata(int port) const {
    return port == 0 && m_group ? m_group->groupInputMetadata(m_index) : nullptr;
}

const NodeHandle& GroupOutputNode::handle() {
    static const BasicNodeHandle h(
        proxyInfo(kTypeId, "Group output", {"image"}, {}),
        [](const NodeHandle& h) { return std::make_unique<GroupOutputNode>(h); });
    return h;
}

GroupOutputNode::GroupOutputNode(const NodeHandle& handle) : Node(handle) {
    declareSetting(portSetting(m_port));
}

}  // namespace gratin
