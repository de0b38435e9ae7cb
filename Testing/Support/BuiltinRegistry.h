#pragma once

#include "gratin/engine/core/NodeRegistry.h"

namespace gratin::testing {

/** @brief A registry with every built-in node type (engine, Nodes/ and the built-in plugins
 *         of the build tree), made once. */
const NodeRegistry& builtinRegistry();

}  // namespace gratin::testing
