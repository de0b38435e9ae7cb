#pragma once

#include <functional>
#include <optional>
#include <string>

namespace gratin {
class Graph;
class Node;
}  // namespace gratin

namespace gratin::workbench {

/** @brief The file setting of the node types that have one (image loader and saver, object
 *         node): its text as written in the pipeline, how to change it, the dialog filter. */
struct FileSetting {
    std::string file;
    std::function<void(Node&, const std::string&)> set;
    const char* filter;
};

std::optional<FileSetting> fileSettingOf(Node& node);

/**
 * @brief Rewrites the relative file settings of @p graph's nodes (inside groups too) from
 *        @p oldBase to @p newBase, so they name the same files once the pipeline is saved in
 *        another folder.
 */
void rebaseFileSettings(Graph& graph, const std::string& oldBase, const std::string& newBase);

/** @brief Makes the relative file settings of @p graph's nodes absolute, from @p base. */
void makeFileSettingsAbsolute(Graph& graph, const std::string& base);

}  // namespace gratin::workbench
