#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gratin/engine/core/Node.h"
#include "gratin/engine/generic/RenderSettings.h"
#include "gratin/engine/gl/Framebuffer.h"
#include "gratin/engine/gl/Program.h"
#include "gratin/engine/gl/RenderTargets.h"
#include "gratin/engine/gl/Texture.h"

namespace gratin {

/**
 * @brief The texture format of a generic node's outputs, chosen per node where the user accepts
 *        less: 16, 8, 8 or 4 bytes a texel, so memory and bandwidth are halved or quartered. The
 *        header is the same for all (vec4 outputs; what a format lacks is dropped, and reads
 *        back as 0, with alpha 1). Half floats keep 11 significant bits, up to 65504.
 */
enum class OutputPrecision { Rgba32f, Rgba16f, Rg32f, R32f };
inline constexpr auto kOutputPrecisionNames =
    enumNames<OutputPrecision>("rgba32f", "rgba16f", "rg32f", "r32f");
inline const char* toString(OutputPrecision precision) {
    return kOutputPrecisionNames(precision);
}
/** @brief GL_RGBA32F, GL_RGBA16F, GL_RG32F or GL_R32F. */
GLenum glFormat(OutputPrecision precision);

/**
 * @brief Base of the generic nodes (paper 4.2): GLSL written by the user, with a header the
 *        engine generates from the node's settings. Holds what every kind shares — GLSL version,
 *        input and output names, user parameters, the sources of the editable stages, program
 *        building (keeping the last good program when a new one fails) and the output targets.
 *        Each kind adds its header and its draw.
 */
class GenericNode : public Node {
public:
    explicit GenericNode(const NodeHandle& handle);

    bool acceptsUserParameters() const override { return true; }
    /** @brief Adds a uniform to the header; throws Error for a name clash. */
    void addUserParameter(Parameter parameter) override;
    void removeUserParameter(const std::string& name) override;
    /** @brief None: a generic node draws new values, and only the full-screen kinds are maps
     *         of their input (FullscreenGenericNode). */
    const RasterMetadata* outputMetadata(int) const override { return nullptr; }

    const std::string& glslVersion() const { return m_glslVersion; }
    void setGlslVersion(const std::string& version);

    /**
     * @brief Renames / adds / removes ports; edges of ports whose names stay are kept.
     * @throws Error for names that are not GLSL identifiers, duplicates, or no/too many outputs.
     */
    void setPortNames(std::vector<std::string> inputs, std::vector<std::string> outputs);

    /** @brief Stages whose code the user writes. */
    virtual std::vector<gl::ShaderStage> editableStages() const = 0;
    /** @brief True for an editable stage that is used, and saved, only when its code is not
     *         blank (the mesh kinds' tessellation and geometry stages). */
    virtual bool isOptionalStage(gl::ShaderStage) const { return false; }
    /** @brief The generated header of @p stage (what comes before the user's code). */
    virtual std::string header(gl::ShaderStage stage) const = 0;
    /** @brief Names the kind's header declares (uniforms, attributes, helper functions),
     *         refused for parameters and ports like "texcoord" and "time". */
    virtual std::vector<std::string> headerNames() const { return {}; }
    /** @brief The code a new node of this kind starts with, for the current ports. */
    virtual std::string defaultSource(gl::ShaderStage stage) const = 0;

    const std::string& source(gl::ShaderStage stage) const;
    /** @brief True when the code of @p stage holds more than white space. */
    bool hasCode(gl::ShaderStage stage) const;
    /** @brief Replaces the user's code of @p stage; it is compiled at the next apply(). */
    void setSource(gl::ShaderStage stage, std::string code);

    /** @brief Compiler and linker messages of the last build, lines counted in the user's code. */
    const std::vector<gl::ShaderMessage>& shaderMessages() const { return m_messages; }
    /** @brief True once a program has compiled (it stays in use when a later edit fails). */
    bool hasProgram() const { return bool(m_program); }
    /** @brief The stages of the program in use, which may be older than the current code. */
    const std::vector<gl::ShaderStage>& programStages() const { return m_programStages; }

    /** @brief True when the compiled code reads `time` or `frame` (or nothing compiled yet). */
    bool readsTime() const override { return !m_program || m_usesTime; }

    /** @brief Clear colour, blending, depth test, output filtering and wrapping. */
    const RenderSettings& renderSettings() const { return m_render; }
    void setRenderSettings(const RenderSettings& settings);
    /** @brief The kind's defaults (the splat kind adds by default; others do not blend). */
    virtual RenderSettings defaultRenderSettings() const { return {}; }

    const gl::Texture2D* outputTexture(int port) const override;
    Size outputSize() const override { return m_targets.size(); }

    /** @brief Declared setting "precision" (RGBA32F by default; files omit it then). */
    OutputPrecision outputPrecision() const { return m_precision; }
    void setOutputPrecision(OutputPrecision precision);
    /** @brief The GL format of the outputs: what every kind allocates them in. */
    GLenum outputFormat() const { return glFormat(m_precision); }

    void clean() override;
    bool releaseOutputs() override;

protected:
    /** @brief Gives @p targets the output filtering and wrapping, and clears them to the clear
     *         colour when @p clear (kinds that do not overwrite every pixel, or that blend). */
    void prepareTargets(const gl::RenderTargets& targets, bool clear) const;

    /** @brief Every stage of the program: generated ones (e.g. the full-screen vertex shader)
     *         and the user's, each with its header. */
    virtual std::vector<gl::ShaderSource> programSources() const = 0;
    /** @brief A mistake in which stages have code (a tess-control stage without a
     *         tess-evaluation one), reported like a compile error of that stage instead of
     *         building; none by default. */
    virtual std::optional<gl::ShaderMessage> stageSetError() const { return std::nullopt; }

    /** @brief Rebuilds the program if code or settings changed. Returns the program to draw with
     *         (the last good one when the new one failed), nullptr when none ever compiled. */
    const gl::Program* ensureProgram();
    /** @brief (Re)allocates one texture per output at @p size in outputFormat(), attached to
     *         one FBO. */
    void ensureOutputs(Size size);
    /** @brief Binds input textures to units 0..n-1 and sets the samplers and parameters.
     *         An unconnected input samples as (0, 0, 0, 1), GL's value for no texture. */
    void bindInputsAndParameters(const gl::Program& program) const;
    const gl::Framebuffer& framebuffer() const { return m_targets.framebuffer(); }
    const gl::RenderTargets& targets() const { return m_targets; }
    /** @brief Clears every output to transparent black (no program to draw with). */
    void clearOutputs() const;

    /** @brief Marks the program out of date (a setting that changes the header changed). */
    void invalidateProgram();

private:
    bool isHeaderName(const std::string& name) const;

    std::string m_glslVersion = "450 core";
    std::map<gl::ShaderStage, std::string> m_sources;
    gl::Program m_program{gl::NoCreate};
    std::vector<gl::ShaderStage> m_programStages;
    bool m_programOutOfDate = true;
    RenderSettings m_render;
    OutputPrecision m_precision = OutputPrecision::Rgba32f;
    bool m_usesTime = false;
    std::string m_buildError;
    std::vector<gl::ShaderMessage> m_messages;
    gl::RenderTargets m_targets;
};

}  // namespace gratin
