#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <memory>
#include <string>

#include "gratin/engine/core/Node.h"
#include "gratin/engine/gl/FullscreenTriangle.h"
#include "gratin/engine/gl/Mesh.h"
#include "gratin/engine/gl/Program.h"
#include "gratin/engine/gl/RenderTargets.h"

namespace gratin {

/**
 * @brief Base of compiled nodes (paper 4.3, Figure 11): override init() to build programs,
 *        apply() to draw, clean() to release (call PluginNode::clean() too). The helpers cover
 *        what most plugins need: programs from GLSL, uniforms, input binding, full-screen
 *        passes into the outputs or into temporary targets for multi-pass algorithms.
 */
class PluginNode : public Node {
public:
    using Node::Node;

    const gl::Texture2D* outputTexture(int port) const override { return m_outputs.texture(port); }
    bool releaseOutputs() override {
        m_outputs.release();
        return true;
    }
    Size outputSize() const override { return m_outputs.size(); }
    void clean() override;

protected:
    /** @brief A complete fragment shader linked with the full-screen vertex shader (which
     *         writes `out vec2 texcoord`). @throws Error with the compiler's messages. */
    static gl::Program fullscreenProgram(const std::string& fragmentSource);
    /** @brief The text of a GLSL file (for plugins that ship shaders beside the library). */
    static std::string readShaderFile(const std::string& path);

    /** @brief The output targets, (re)allocated at @p size: one texture per output, and a
     *         depth texture when @p depth (needed by drawMesh()). */
    gl::RenderTargets& outputs(Size size, bool depth = false);
    /** @brief The output targets as they are. */
    const gl::RenderTargets& outputs() const { return m_outputs; }

    /** @brief Binds input @p port's texture to @p unit (no texture when unconnected). */
    void bindInput(int port, GLuint unit) const;
    /** @brief Size of input @p port's texture; empty when unconnected. */
    Size inputSize(int port) const;

    /** @brief Draws @p program over the whole of @p targets. */
    void drawFullscreen(const gl::Program& program, const gl::RenderTargets& targets);
    /**
     * @brief Draws @p mesh with @p program into @p targets (which need a depth texture), cleared
     *        first to @p clear, with the depth test LESS. The program reads attributes
     *        0 position, 1 normal, 2 texture coordinates (gl::Mesh). @throws Error without depth.
     */
    void drawMesh(const gl::Program& program, const gl::Mesh& mesh,
                  const gl::RenderTargets& targets, glm::vec4 clear = glm::vec4(0.f));
    /** @brief Links a vertex and a fragment shader (complete sources). @throws Error. */
    static gl::Program meshProgram(const std::string& vertexSource,
                                   const std::string& fragmentSource);

    /** @brief Component @p i of parameter @p name (throws Error when there is none). */
    double parameterValue(const std::string& name, int i = 0) const {
        return parameters().at(name).component(i);
    }

private:
    gl::RenderTargets m_outputs;
    std::unique_ptr<gl::FullscreenTriangle> m_triangle;
};

}  // namespace gratin
