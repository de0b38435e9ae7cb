#pragma once

#include "gratin/engine/NodeRegistry.h"

namespace gratin::nodes {

/** @brief Registers every built-in node of this library (and the engine's own types). */
void registerBuiltinNodes(NodeRegistry& registry);

}  // namespace gratin::nodes
