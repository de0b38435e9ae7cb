#pragma once

#include <functional>
#include <string>

namespace gratin {

class Graph;
class Node;
class Setting;

/** @brief Calls @p visit with every non-empty file setting of @p graph's nodes (inside groups
 *         too), its node and the node's path ("group/node"), in the graph's order. */
void forEachFileSetting(
    const Graph& graph,
    const std::function<void(const std::string& path, Node&, const Setting&)>& visit);

/**
 * @brief Rewrites the relative file settings of @p graph's nodes (inside groups too; any node
 *        kind that declares a file setting, plugins included) from @p oldBase to @p newBase, so
 *        they name the same files once the pipeline is saved in another folder.
 */
void rebaseFileSettings(Graph& graph, const std::string& oldBase, const std::string& newBase);

/** @brief Makes the relative file settings of @p graph's nodes absolute, from @p base. */
void makeFileSettingsAbsolute(Graph& graph, const std::string& base);

}  // namespace gratin
