#pragma once

#include <string>
#include <vector>

#include "gratin/engine/core/Parameter.h"

namespace gratin {

/** @brief What a generic node's generated header declares. */
struct ShaderInterface {
    std::string glslVersion = "450 core";
    std::vector<std::string> inputs;   ///< one `uniform sampler2D` each
    std::vector<std::string> outputs;  ///< one `layout(location = i) out vec4` each (fragment)
    const ParameterSet* parameters = nullptr;  ///< one uniform each
    std::string kindDeclarations;  ///< what a kind adds (ping-pong and pyramid samplers ...)
};

/** @name Pieces every generic kind's header is made of.
 *  @{ */
std::string versionDirective(const std::string& glslVersion);
/** @brief Per input X: `uniform sampler2D X;` and its metadata (see RasterMetadata):
 *         `uniform vec2 X_cellSize;` (metres per pixel), `uniform float X_zFactor;` (value unit
 *         in metres) and `uniform vec2 X_range;` (min, max valid value). */
std::string samplerUniforms(const std::vector<std::string>& inputs);
/** @brief Names of the metadata uniforms of input @p input (X_cellSize, X_zFactor, X_range). */
std::string cellSizeUniform(const std::string& input);
std::string zFactorUniform(const std::string& input);
std::string rangeUniform(const std::string& input);
std::string parameterUniforms(const ParameterSet* parameters);
/** @brief `uniform float time;` (seconds) and `uniform int frame;`, set from the graph. */
std::string timeUniforms();
/** @brief @p name made a GLSL identifier (a file's array name for the header): characters other
 *         than letters, digits and '_' become '_', a leading digit or a reserved "gl_" prefix gets
 *         'a_' before it, and a GLSL keyword gets '_' after it. */
std::string glslIdentifier(const std::string& name);
/** @brief Names the header declares itself, unusable for ports and parameters. */
bool isReservedName(const std::string& name);
/** @brief True when @p name is a metadata uniform of one of @p inputs (so no parameter's). */
bool isInputMetadataName(const std::string& name, const std::vector<std::string>& inputs);
std::string fragmentOutputs(const std::vector<std::string>& outputs);
/** @} */

/**
 * @brief Header of the generic image node's fragment shader (paper Figure 6): version, outputs,
 *        input samplers, parameter uniforms, time uniforms, the kind's declarations, then
 *        `in vec2 texcoord;`.
 */
std::string imageFragmentHeader(const ShaderInterface& interface);

/** @brief Body a new image node starts with: copies the first input (a gradient with none). */
std::string defaultImageBody(const std::vector<std::string>& inputs,
                             const std::vector<std::string>& outputs);

/** @brief Number of lines of a header (user line = driver line - this). */
int lineCount(const std::string& text);

}  // namespace gratin
