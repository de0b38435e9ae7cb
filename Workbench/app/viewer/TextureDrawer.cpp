#include "viewer/TextureDrawer.h"

#include <QOpenGLContext>
#include <algorithm>

#include "WorkbenchShaders.h"
#include "gratin/engine/gl/FullscreenTriangle.h"

namespace gratin::workbench {

TextureDrawer::TextureDrawer()
    : m_program(gl::Program::buildOrThrow(
          {{gl::ShaderStage::Vertex, gl::FullscreenTriangle::vertexShader("450 core")},
           {gl::ShaderStage::Fragment, kTextureDisplayGlsl}},
          "the viewer's display shader")) {}

GLuint TextureDrawer::vertexArrayOfCurrentContext() {
    QOpenGLContext* context = QOpenGLContext::currentContext();
    if (auto it = m_vertexArrays.find(context); it != m_vertexArrays.end()) return it.value();
    GLuint vao = 0;
    glCreateVertexArrays(1, &vao);
    m_vertexArrays.insert(context, vao);
    // The array dies with its context; only forget it.
    QObject::connect(context, &QOpenGLContext::aboutToBeDestroyed, context,
                     [this, context] { m_vertexArrays.remove(context); });
    return vao;
}

void TextureDrawer::draw(const gl::Texture2D& texture, const TexturePlacement& placement,
                         const ViewSettings& s, const gl::Texture2D* b, float wipeX) {
    const QRect& r = placement.viewport;
    if (r.isEmpty()) return;
    glViewport(r.x(), r.y(), r.width(), r.height());
    glEnable(GL_SCISSOR_TEST);
    glScissor(r.x(), r.y(), r.width(), r.height());
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    m_program.use();
    const gl::Program& p = m_program;
    texture.bind(0);
    p.setUniform("image", 0);
    if (b) b->bind(1);
    p.setUniform("imageB", 1);
    p.setUniform("hasB", b ? 1 : 0);
    p.setUniform("wipeX", wipeX);
    p.setUniform("viewport", glm::vec4(r.x(), r.y(), r.width(), r.height()));
    p.setUniform("centre", glm::vec2(placement.centre.x(), placement.centre.y()));
    p.setUniform("zoom", float(placement.zoom));
    p.setUniform("level", std::max(0, s.level));
    p.setUniform("channel", int(s.channel));
    p.setUniform("toneOperator", int(s.toneOperator));
    p.setUniform("exposure", s.exposure);
    p.setUniform("srgb", s.srgb ? 1 : 0);
    p.setUniform("gamma", s.gamma);
    p.setUniform("falseColour", s.falseColour ? 1 : 0);
    p.setUniform("range", glm::vec2(s.rangeMin, s.rangeMax));
    p.setUniformVec3Array("stops", kFalseColourStops[0].data(), int(kFalseColourStops.size()));
    p.setUniform("background", glm::vec3(0.16f, 0.16f, 0.17f));
    glBindVertexArray(vertexArrayOfCurrentContext());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glBindTextureUnit(0, 0);
    glBindTextureUnit(1, 0);
    glUseProgram(0);
    glDisable(GL_SCISSOR_TEST);
}

double TextureDrawer::fitZoom(QSize textureSize, QSize viewport) {
    if (textureSize.isEmpty() || viewport.isEmpty()) return 1.0;
    return std::min(double(viewport.width()) / textureSize.width(),
                    double(viewport.height()) / textureSize.height());
}

}  // namespace gratin::workbench
