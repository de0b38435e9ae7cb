#pragma once

#include "gratin/engine/NodeRegistry.h"

namespace gratin::testing {

/** @brief A registry with every built-in node type (engine and Nodes/), made once. */
const NodeRegistry& builtinRegistry();

}  // namespace gratin::testing
