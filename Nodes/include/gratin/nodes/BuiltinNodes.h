#pragma once

#include "gratin/engine/NodeRegistry.h"

namespace gratin::nodes {

/** @brief Registers the engine's own types and this library's (image loader and saver). The
 *         other built-in nodes are plugins, found by NodeLibrary in lib/gratin/nodes. */
void registerBuiltinNodes(NodeRegistry& registry);

}  // namespace gratin::nodes
