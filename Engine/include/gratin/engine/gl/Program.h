#pragma once

#include <cstdint>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "gratin/engine/core/EnumNames.h"
#include "gratin/engine/core/Parameter.h"
#include "gratin/engine/gl/GlObject.h"

namespace gratin::gl {

enum class ShaderStage { Vertex, TessControl, TessEvaluation, Geometry, Fragment };

/** @brief The names files and messages use. */
inline constexpr auto kShaderStageNames =
    enumNames<ShaderStage>("vertex", "tess-control", "tess-evaluation", "geometry", "fragment");
inline const char* toString(ShaderStage stage) {
    return kShaderStageNames(stage);
}

struct ShaderSource {
    ShaderStage stage;
    std::string code;
};

/** @brief One diagnostic of the GLSL compiler or linker, with the line it names (if any). */
struct ShaderMessage {
    ShaderStage stage = ShaderStage::Fragment;
    int line = -1;        ///< line in the compiled source as the driver numbers it; -1 unknown
    bool isError = true;  ///< false for warnings
    bool fromLinker = false;
    std::string text;  ///< the driver's message without its location prefix
};

/**
 * @brief Splits a driver's info log into messages. Understands Mesa ("0:12(3): error: ..."),
 *        NVIDIA ("0(12) : error C1008: ...") and the "ERROR: 0:12: ..." style of others.
 */
std::vector<ShaderMessage> parseShaderLog(ShaderStage stage, const std::string& log);

struct ProgramTraits {
    static constexpr GlObjectKind kind = GlObjectKind::Program;
    static void destroy(GLuint id) { glDeleteProgram(id); }
};

struct ProgramBuildResult;

/** @brief A linked GLSL program with a cache of uniform locations. */
class Program : public GlObject<ProgramTraits> {
public:
    explicit Program(NoCreateT) noexcept : GlObject(NoCreate) {}
    Program(Program&&) noexcept = default;
    Program& operator=(Program&&) noexcept = default;

    /** @brief Compiles and links; failure is an expected outcome, reported in the result. */
    static ProgramBuildResult build(const std::vector<ShaderSource>& sources);
    /** @brief For programs that must compile (built into a plugin or the application): throws
     *         Error "@p what does not compile:" followed by every message with its stage and line.
     */
    static Program buildOrThrow(const std::vector<ShaderSource>& sources, const std::string& what);
    /** @brief Number of build() calls in this process (tests count recompilations). */
    static std::uint64_t buildCount();

    /** @brief Location of a uniform, -1 when the program has no such active uniform. */
    GLint uniformLocation(const std::string& name) const;

    /** @name Uniforms by name, set without binding the program; a name the program does not
     *        use (declared but optimised away) is ignored. The one place GL uniforms are set.
     *  @{ */
    void setUniform(const std::string& name, float v) const;
    void setUniform(const std::string& name, int v) const;
    void setUniform(const std::string& name, glm::ivec2 v) const;
    void setUniform(const std::string& name, glm::vec2 v) const;
    void setUniform(const std::string& name, glm::vec3 v) const;
    void setUniform(const std::string& name, glm::vec4 v) const;
    void setUniform(const std::string& name, const glm::mat3& v) const;
    void setUniform(const std::string& name, const glm::mat4& v) const;
    /** @brief A vec3 array uniform from @p count consecutive x y z triples. */
    void setUniformVec3Array(const std::string& name, const float* xyz, int count) const;
    /** @brief A float array uniform from @p count values. */
    void setUniformFloatArray(const std::string& name, const float* values, int count) const;
    /** @brief A vec4 array uniform from @p count consecutive x y z w quadruples. */
    void setUniformVec4Array(const std::string& name, const float* xyzw, int count) const;
    /** @brief Parameter @p p as the uniform of its name and GLSL type (see glslType()). */
    void setUniform(const Parameter& p) const;
    /** @} */
    void use() const { glUseProgram(id()); }

private:
    explicit Program(GLuint id) noexcept : GlObject(id) {}
    mutable std::unordered_map<std::string, GLint> m_locations;
};

struct ProgramBuildResult {
    Program program{NoCreate};            ///< empty when the build failed
    std::vector<ShaderMessage> messages;  ///< errors and warnings of every stage and the linker
    bool ok() const { return bool(program); }
};

}  // namespace gratin::gl
