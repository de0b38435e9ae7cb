#pragma once

#include <string>

namespace gratin {
class Graph;
}  // namespace gratin

namespace gratin::workbench {

/**
 * @brief Rewrites the relative file settings of @p graph's nodes (inside groups too; any node
 *        kind that declares a file setting, plugins included) from @p oldBase to @p newBase, so
 *        they name the same files once the pipeline is saved in another folder.
 */
void rebaseFileSettings(Graph& graph, const std::string& oldBase, const std::string& newBase);

/** @brief Makes the relative file settings of @p graph's nodes absolute, from @p base. */
void makeFileSettingsAbsolute(Graph& graph, const std::string& base);

}  // namespace gratin::workbench
