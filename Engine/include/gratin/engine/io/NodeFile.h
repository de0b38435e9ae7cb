#pragma once

#include <memory>
#include <string>

#include "gratin/engine/core/Node.h"
#include "gratin/engine/core/NodeRegistry.h"

namespace gratin {

/** @brief Version of the .gratin-node format this engine writes and reads. */
inline constexpr int kNodeFileFormatVersion = 1;

/**
 * @brief The text of a node file (.gratin-node): @p node (a group, or a generic node with its
 *        settings and code) as a reusable node type with the id, version, name, library path,
 *        description and help of @p info. Ports come from the node.
 */
std::string serializeNodeFile(const Node& node, const NodeTypeInfo& info);

/** @brief Writes serializeNodeFile() atomically to @p path. */
void saveNodeFile(const Node& node, const NodeTypeInfo& info, const std::string& path);

/**
 * @brief Reads a node file and returns the handle of the node type it defines: instances are
 *        nodes of the stored node's class (group, generic image…) set up as stored, reporting
 *        the file's id and version. The handle refers to @p registry (for the stored node's
 *        type and the types inside a group), which must outlive it.
 * @throws Error naming the file, line and element for a bad file, or a stored node whose type
 *         is not installed.
 */
std::shared_ptr<NodeHandle> loadNodeFile(const std::string& path, const NodeRegistry& registry);

}  // namespace gratin
