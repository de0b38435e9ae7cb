#include "gratin/engine/library/PluginNode.h"

#include <fstream>
#include <sstream>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Text.h"
#include "gratin/engine/gl/Texture.h"

namespace gratin {

void PluginNode::clean() {
    m_outputs.release();
    m_triangle.reset();
}

gl::Program PluginNode::fullscreenProgram(const std::string& fragmentSource) {
    // The vertex shader follows the fragment shader's #version line.
    std::string version = "450 core";
    if (fragmentSource.rfind("#version ", 0) == 0)
        version = fragmentSource.substr(9, fragmentSource.find('\n') - 9);
    return gl::Program::buildOrThrow(
        {{gl::ShaderStage::Vertex, gl::FullscreenTriangle::vertexShader(version)},
         {gl::ShaderStage::Fragment, fragmentSource}},
        "a plugin's shader");
}

gl::Program PluginNode::meshProgram(const std::string& vertexSource,
                                    const std::string& fragmentSource) {
    return gl::Program::buildOrThrow(
        {{gl::ShaderStage::Vertex, vertexSource}, {gl::ShaderStage::Fragment, fragmentSource}},
        "a plugin's shader");
}

void PluginNode::drawMesh(const gl::Program& program, const gl::Mesh& mesh,
                          const gl::RenderTargets& targets, glm::vec4 clear) {
    if (!targets.hasDepth()) throw Error("drawMesh() needs targets with a depth texture");
    targets.clear(clear.r, clear.g, clear.b, clear.a);
    targets.bind();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_BLEND);
    program.use();
    mesh.draw();
    glDisable(GL_DEPTH_TEST);
}

std::string PluginNode::readShaderFile(const std::string& path) {
    return readFileText(path, "shader file");
}

gl::RenderTargets& PluginNode::outputs(Size size, bool depth) {
    m_outputs.ensure(size, outputCount(), depth);
    return m_outputs;
}

void PluginNode::bindInput(int port, GLuint unit) const {
    if (const gl::Texture2D* t = inputTexture(port))
        t->bind(unit);
    else
        glBindTextureUnit(unit, 0);
}

Size PluginNode::inputSize(int port) const {
    return gl::Texture2D::sizeOf(inputTexture(port));
}

void PluginNode::drawFullscreen(const gl::Program& program, const gl::RenderTargets& targets) {
    if (!m_triangle) m_triangle = std::make_unique<gl::FullscreenTriangle>();
    targets.bind();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    program.use();
    m_triangle->draw();
}

}  // namespace gratin
