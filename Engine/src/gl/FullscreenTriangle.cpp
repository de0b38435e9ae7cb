#include "gratin/engine/gl/FullscreenTriangle.h"

namespace gratin::gl {

std::string FullscreenTriangle::vertexShader(const std::string& glslVersion) {
    // Vertices (-1,-1), (3,-1), (-1,3): one triangle whose clipped part is the whole viewport.
    return "#version " + glslVersion +
           "\n"
           "out vec2 texcoord;\n"
           "void main() {\n"
           "    vec2 corner = vec2(float((gl_VertexID & 1) << 2), float((gl_VertexID & 2) << 1));\n"
           "    texcoord = corner * 0.5;\n"
           "    gl_Position = vec4(corner - 1.0, 0.0, 1.0);\n"
           "}\n";
}

void FullscreenTriangle::draw() const {
    m_vao.bind();
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace gratin::gl
