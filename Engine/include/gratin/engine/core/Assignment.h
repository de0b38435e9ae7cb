#pragma once

#include <string>

#include "gratin/engine/core/Graph.h"

namespace gratin {

/**
 * @brief Sets what @p target names, as `gratin render --set` and scripts do:
 *        "NODE.PARAM" a parameter, @p value in the pipeline file's text form (components
 *        separated by spaces, "1 0 0 1"), a constant that replaces the parameter's keyframes;
 *        "NODE:SETTING" a setting, a relative file made absolute against the current directory
 *        (where the command or script runs). NODE is a path into groups: "blur/x.radius".
 * @return true when keyframes were replaced (worth a note to the user)
 * @throws Error naming the node for a malformed target, an unknown node, parameter or
 *         setting, or a value that does not fit.
 */
bool assign(Graph& graph, const std::string& target, const std::string& value);

}  // namespace gratin
