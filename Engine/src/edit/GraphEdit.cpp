#include "gratin/engine/edit/GraphEdit.h"

#include <algorithm>
#include <map>
#include <set>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Grouping.h"
#include "gratin/engine/io/PipelineFile.h"

namespace gratin {
namespace {

/** Every edge with an end on one of @p ids. */
std::vector<Connection> edgesTouching(const Graph& graph, const std::set<NodeId>& ids) {
    std::vector<Connection> edges;
    for (const Connection& c : graph.connections())
        if (ids.count(c.from.node) || ids.count(c.to.node)) edges.push_back(c);
    return edges;
}

void connectAll(Graph& graph, const std::vector<Connection>& edges) {
    for (const Connection& c : edges) graph.connect(c.from, c.to);
}

/** Takes node @p id out of @p graph and puts @p replacement under the same id and name. */
void replaceNode(Graph& graph, NodeId id, std::unique_ptr<Node> replacement) {
    graph.removeNode(id);
    const std::string name = replacement->name();
    graph.restoreNode(id, std::move(replacement), name);
}

}  // namespace

// --- AddNodesEdit ----------------------------------------------------------------------------

AddNodesEdit::AddNodesEdit(Graph& incoming) {
    std::map<NodeId, int> index;
    for (const Connection& c : incoming.connections()) m_edges.push_back({c.from, c.to});
    for (NodeId id : incoming.nodeIds()) {
        index[id] = int(m_nodes.size());
        m_names.push_back(incoming.node(id).name());
        m_nodes.push_back(incoming.removeNode(id));
    }
    for (auto& [from, to] : m_edges) {
        from.node = NodeId(std::uint32_t(index.at(from.node)));
        to.node = NodeId(std::uint32_t(index.at(to.node)));
    }
}

AddNodesEdit::AddNodesEdit(std::unique_ptr<Node> node) {
    m_names.push_back("");
    m_nodes.push_back(std::move(node));
}

void AddNodesEdit::apply(Graph& graph) {
    const bool first = m_ids.empty();
    try {
        for (std::size_t i = 0; i < m_nodes.size(); ++i) {
            if (first)
                m_ids.push_back(graph.addNode(std::move(m_nodes[i]), m_names[i]));
            else
                graph.restoreNode(m_ids[i], std::move(m_nodes[i]), m_names[i]);
            m_names[i] = graph.node(m_ids[i]).name();
        }
        for (const auto& [from, to] : m_edges)
            graph.connect({m_ids[std::size_t(from.node)], from.port},
                          {m_ids[std::size_t(to.node)], to.port});
    } catch (...) {
        for (std::size_t i = 0; i < m_ids.size(); ++i)
            if (!m_nodes[i]) m_nodes[i] = graph.removeNode(m_ids[i]);
        if (first) m_ids.clear();
        throw;
    }
}

void AddNodesEdit::revert(Graph& graph) {
    for (std::size_t i = m_ids.size(); i-- > 0;) m_nodes[i] = graph.removeNode(m_ids[i]);
}

// --- RemoveNodesEdit -------------------------------------------------------------------------

RemoveNodesEdit::RemoveNodesEdit(std::vector<NodeId> ids) : m_ids(std::move(ids)) {
    std::sort(m_ids.begin(), m_ids.end());
    m_ids.erase(std::unique(m_ids.begin(), m_ids.end()), m_ids.end());
}

void RemoveNodesEdit::apply(Graph& graph) {
    for (NodeId id : m_ids) graph.node(id);  // every id is known before anything changes
    m_edges = edgesTouching(graph, {m_ids.begin(), m_ids.end()});
    m_names.clear();
    for (NodeId id : m_ids) {
        m_names.push_back(graph.node(id).name());
        m_removed.push_back(graph.removeNode(id));
    }
}

void RemoveNodesEdit::revert(Graph& graph) {
    for (std::size_t i = 0; i < m_ids.size(); ++i)
        graph.restoreNode(m_ids[i], std::move(m_removed[i]), m_names[i]);
    m_removed.clear();
    connectAll(graph, m_edges);
}

// --- ConnectEdit, DisconnectEdit -------------------------------------------------------------

void ConnectEdit::apply(Graph& graph) {
    // Dropping on a connected input replaces its edge, as in every node editor; a refused
    // connection puts the old edge back.
    m_replaced = graph.source(m_to.node, m_to.port);
    if (m_replaced) graph.disconnect(m_to);
    try {
        graph.connect(m_from, m_to);
    } catch (...) {
        if (m_replaced) graph.connect(*m_replaced, m_to);
        throw;
    }
}

void ConnectEdit::revert(Graph& graph) {
    graph.disconnect(m_to);
    if (m_replaced) graph.connect(*m_replaced, m_to);
}

void DisconnectEdit::apply(Graph& graph) {
    m_removed.clear();
    for (const Endpoint& input : m_inputs) {
        if (const auto source = graph.source(input.node, input.port))
            m_removed.push_back({*source, input});
        graph.disconnect(input);
    }
}

void DisconnectEdit::revert(Graph& graph) {
    connectAll(graph, m_removed);
}

// --- Values of one node or of the graph ------------------------------------------------------

void RenameEdit::apply(Graph& graph) {
    m_before = graph.node(m_node).name();
    graph.renameNode(m_node, m_name);
}

void RenameEdit::revert(Graph& graph) {
    graph.renameNode(m_node, m_before);
}

SetSettingEdit::SetSettingEdit(NodeId node, std::string name, std::string value)
    : m_node(node), m_name(std::move(name)), m_value(std::move(value)) {}

void SetSettingEdit::apply(Graph& graph) {
    Node& node = graph.node(m_node);
    m_before = node.settings().at(m_name).text();
    node.setSetting(m_name, m_value);
}

void SetSettingEdit::revert(Graph& graph) {
    graph.node(m_node).setSetting(m_name, *m_before);
}

void SetSizeEdit::apply(Graph& graph) {
    Node& node = graph.node(m_node);
    m_before = node.sizeOverride();
    node.setSizeOverride(m_size);
}

void SetSizeEdit::revert(Graph& graph) {
    graph.node(m_node).setSizeOverride(m_before);
}

void SetTimelineEdit::apply(Graph& graph) {
    m_before = graph.timeline();
    graph.setTimeline(m_timeline);
}

void SetTimelineEdit::revert(Graph& graph) {
    graph.setTimeline(m_before);
}

// --- ChangeNodeEdit --------------------------------------------------------------------------

ChangeNodeEdit::ChangeNodeEdit(NodeId node, std::function<void(Node&)> change,
                               const NodeRegistry& registry)
    : m_node(node), m_change(std::move(change)), m_registry(registry) {}

ChangeNodeEdit::State ChangeNodeEdit::stateOf(Graph& graph) const {
    return {serializeNode(graph.node(m_node)), edgesTouching(graph, {m_node})};
}

void ChangeNodeEdit::restore(Graph& graph, const State& state) const {
    replaceNode(graph, m_node, parseNode(state.text, m_registry, graph.baseDirectory()));
    connectAll(graph, state.edges);
}

void ChangeNodeEdit::apply(Graph& graph) {
    if (m_after) return restore(graph, *m_after);
    const State before = stateOf(graph);
    try {
        Node& node = graph.node(m_node);
        m_change(node);
        node.markDirty();
    } catch (...) {
        // A refused change may have done part of its work: put the node back as it was.
        if (serializeNode(graph.node(m_node)) != before.text) restore(graph, before);
        throw;
    }
    m_before = before;
    m_after = stateOf(graph);
}

void ChangeNodeEdit::revert(Graph& graph) {
    restore(graph, *m_before);
}

// --- GroupEdit, UngroupEdit ------------------------------------------------------------------

GroupEdit::GroupEdit(std::vector<NodeId> ids, std::string name)
    : m_ids(std::move(ids)), m_name(std::move(name)) {
    std::sort(m_ids.begin(), m_ids.end());
}

void GroupEdit::apply(Graph& graph) {
    const NodeId made = groupNodes(graph, m_ids, m_name);
    if (m_group == kNoNode) {
        m_group = made;
        m_name = graph.node(made).name();
    } else {
        graph.reassignId(made, m_group);
    }
}

void GroupEdit::revert(Graph& graph) {
    // The nodes come out in the order they went in, which is the order of their old ids.
    const std::vector<NodeId> restored = ungroupNode(graph, m_group);
    for (std::size_t i = 0; i < restored.size(); ++i) graph.reassignId(restored[i], m_ids[i]);
}

void UngroupEdit::apply(Graph& graph) {
    const bool first = m_restored.empty();
    if (first) {
        m_text = serializeNode(graph.node(m_group));
        m_edges = edgesTouching(graph, {m_group});
    }
    const std::vector<NodeId> restored = ungroupNode(graph, m_group);
    if (first) {
        m_restored = restored;
        return;
    }
    for (std::size_t i = 0; i < restored.size(); ++i) graph.reassignId(restored[i], m_restored[i]);
}

void UngroupEdit::revert(Graph& graph) {
    for (NodeId id : m_restored) graph.removeNode(id);
    std::unique_ptr<Node> group = parseNode(m_text, m_registry, graph.baseDirectory());
    const std::string name = group->name();
    graph.restoreNode(m_group, std::move(group), name);
    connectAll(graph, m_edges);
}

}  // namespace gratin
