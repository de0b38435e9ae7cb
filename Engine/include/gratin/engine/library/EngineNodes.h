#pragma once

#include "gratin/engine/core/NodeRegistry.h"

namespace gratin {

/** @brief Registers the engine's own node types: the generic kinds and the group nodes. */
void registerEngineNodes(NodeRegistry& registry);

}  // namespace gratin
