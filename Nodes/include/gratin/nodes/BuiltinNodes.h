#pragma once

#include <memory>

#include "gratin/engine/core/NodeRegistry.h"
#include "gratin/engine/library/NodeLibrary.h"

namespace gratin::nodes {

/** @brief Registers the engine's own types and this library's (image loader and saver). The
 *         other built-in nodes are plugins, found by NodeLibrary in lib/gratin/nodes. */
void registerBuiltinNodes(NodeRegistry& registry);

/**
 * @brief Every node type: the built-in ones, then the node files and plugins of the node
 *        library's search path (NodeLibrary). Files that fail to load are listed in
 *        @p report's errors; they do not stop the others.
 */
std::unique_ptr<NodeRegistry> loadNodeTypes(LibraryReport& report);

}  // namespace gratin::nodes
