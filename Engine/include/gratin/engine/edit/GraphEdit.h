#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gratin/engine/core/Graph.h"
#include "gratin/engine/core/NodeRegistry.h"

namespace gratin {

/**
 * @brief An edit of a graph with an exact inverse, on stable node ids: the workbench's undo
 *        history is a list of these. apply() does the edit (the first time, and on redo);
 *        revert() puts the graph back as it was, node ids included. Both touch only the nodes
 *        the edit names, so an undo re-reads no file and recompiles no shader elsewhere.
 *
 * apply() throws Error when the edit is refused (a cycle, a bad value) and then leaves the
 * graph unchanged. An edit is applied to, and reverted in, the same graph.
 */
class GraphEdit {
public:
    virtual ~GraphEdit() = default;
    virtual void apply(Graph& graph) = 0;
    virtual void revert(Graph& graph) = 0;
};

/** @brief Adds nodes and the edges between them (a new node, a paste). */
class AddNodesEdit final : public GraphEdit {
public:
    /** @brief Takes every node and edge of @p incoming (emptied); a name taken in the graph
     *         the edit is applied to gets a number ("img1 2"). */
    explicit AddNodesEdit(Graph& incoming);
    explicit AddNodesEdit(std::unique_ptr<Node> node);
    void apply(Graph& graph) override;
    void revert(Graph& graph) override;
    /** @brief Ids of the added nodes, once applied. */
    const std::vector<NodeId>& ids() const { return m_ids; }

private:
    std::vector<std::unique_ptr<Node>> m_nodes;
    std::vector<std::string> m_names;
    std::vector<std::pair<Endpoint, Endpoint>> m_edges;  // node indices into m_nodes
    std::vector<NodeId> m_ids;
};

/** @brief Removes nodes with their edges; revert puts them back under their ids. */
class RemoveNodesEdit final : public GraphEdit {
public:
    explicit RemoveNodesEdit(std::vector<NodeId> ids);
    void apply(Graph& graph) override;
    void revert(Graph& graph) override;

private:
    std::vector<NodeId> m_ids;
    std::vector<std::unique_ptr<Node>> m_removed;
    std::vector<std::string> m_names;
    std::vector<Connection> m_edges;
};

/** @brief Connects an output to an input, replacing the input's edge if it had one. */
class ConnectEdit final : public GraphEdit {
public:
    ConnectEdit(Endpoint from, Endpoint to) : m_from(from), m_to(to) {}
    void apply(Graph& graph) override;
    void revert(Graph& graph) override;

private:
    Endpoint m_from, m_to;
    std::optional<Endpoint> m_replaced;
};

/** @brief Removes the edges into some inputs. */
class DisconnectEdit final : public GraphEdit {
public:
    explicit DisconnectEdit(std::vector<Endpoint> inputs) : m_inputs(std::move(inputs)) {}
    void apply(Graph& graph) override;
    void revert(Graph& graph) override;

private:
    std::vector<Endpoint> m_inputs;
    std::vector<Connection> m_removed;
};

/** @brief Renames a node (Graph::renameNode's rules: unique, no '/' or ':'). */
class RenameEdit final : public GraphEdit {
public:
    RenameEdit(NodeId node, std::string name) : m_node(node), m_name(std::move(name)) {}
    void apply(Graph& graph) override;
    void revert(Graph& graph) override;

private:
    NodeId m_node;
    std::string m_name, m_before;
};

/** @brief Sets a declared setting from its text (see Node::setSetting). */
class SetSettingEdit final : public GraphEdit {
public:
    SetSettingEdit(NodeId node, std::string name, std::string value);
    void apply(Graph& graph) override;
    void revert(Graph& graph) override;

private:
    NodeId m_node;
    std::string m_name, m_value;
    std::optional<std::string> m_before;
};

/** @brief Sets or clears a node's fixed output size. */
class SetSizeEdit final : public GraphEdit {
public:
    SetSizeEdit(NodeId node, std::optional<Size> size) : m_node(node), m_size(size) {}
    void apply(Graph& graph) override;
    void revert(Graph& graph) override;

private:
    NodeId m_node;
    std::optional<Size> m_size, m_before;
};

/** @brief Changes the frame range and rate. */
class SetTimelineEdit final : public GraphEdit {
public:
    explicit SetTimelineEdit(const Timeline& timeline) : m_timeline(timeline) {}
    void apply(Graph& graph) override;
    void revert(Graph& graph) override;

private:
    Timeline m_timeline, m_before;
};

/**
 * @brief Any other change of one node (a generic node's ports, GLSL version, OpenGL settings
 *        or user parameters), made by a function. Undo and redo rebuild that node alone from its
 *        saved text, under its id, with the edges its ports still have.
 */
class ChangeNodeEdit final : public GraphEdit {
public:
    ChangeNodeEdit(NodeId node, std::function<void(Node&)> change, const NodeRegistry& registry);
    void apply(Graph& graph) override;
    void revert(Graph& graph) override;

private:
    struct State {
        std::string text;
        std::vector<Connection> edges;
    };
    State stateOf(Graph& graph) const;
    void restore(Graph& graph, const State& state) const;

    NodeId m_node;
    std::function<void(Node&)> m_change;
    const NodeRegistry& m_registry;
    std::optional<State> m_before, m_after;
};

/** @brief Folds nodes into a group (see groupNodes()); the group keeps its id on redo. */
class GroupEdit final : public GraphEdit {
public:
    GroupEdit(std::vector<NodeId> ids, std::string name = "");
    void apply(Graph& graph) override;
    void revert(Graph& graph) override;
    NodeId group() const { return m_group; }

private:
    std::vector<NodeId> m_ids;
    std::string m_name;
    NodeId m_group = kNoNode;
};

/** @brief Unfolds a group (see ungroupNode()); undo rebuilds the group from its saved text. */
class UngroupEdit final : public GraphEdit {
public:
    UngroupEdit(NodeId group, const NodeRegistry& registry)
        : m_group(group), m_registry(registry) {}
    void apply(Graph& graph) override;
    void revert(Graph& graph) override;
    /** @brief Ids of the nodes taken out of the group, once applied. */
    const std::vector<NodeId>& restored() const { return m_restored; }

private:
    NodeId m_group;
    const NodeRegistry& m_registry;
    std::string m_text;
    std::vector<Connection> m_edges;
    std::vector<NodeId> m_restored;
};

}  // namespace gratin
