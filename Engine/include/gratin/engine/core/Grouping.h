#pragma once

#include <string>
#include <vector>

#include "gratin/engine/core/Graph.h"

namespace gratin {

/**
 * @brief Folds @p nodes of @p graph into one group node named @p name (paper Figure 4). Edges
 *        inside the selection move into the group; edges crossing its boundary become the
 *        group's ports (one input per distinct outside source, one output per distinct inside
 *        source, named after the inner ports). The results are the same as before.
 * @return the id of the new group in @p graph
 * @throws Error for an empty selection, unknown ids, or a selection with an outside node
 *         between two selected ones (grouping it would make a cycle); the graph is unchanged.
 */
NodeId groupNodes(Graph& graph, const std::vector<NodeId>& nodes, const std::string& name = "");

/**
 * @brief Puts the nodes of group @p group back into @p graph, reconnected as before grouping
 *        (names that clash get a suffix), and removes the group.
 * @return the ids of the restored nodes in @p graph
 */
std::vector<NodeId> ungroupNode(Graph& graph, NodeId group);

/** @brief The node at "a/b/c": node a of @p graph, then b inside group a, ...; nullptr if none. */
Node* findNodeByPath(Graph& graph, const std::string& path);

/** @brief @p node itself when it is in a pipeline's own graph, else the outermost group holding
 *         it (the node of the top graph that shows it). */
const Node& outermostNode(const Node& node);

}  // namespace gratin
