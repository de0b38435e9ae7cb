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
    auto loc = [this](const char* name) { return m_program.uniformLocation(name); };
    texture.bind(0);
    glUniform1i(loc("image"), 0);
    if (b) b->bind(1);
    glUniform1i(loc("imageB"), 1);
    glUniform1i(loc("hasB"), b ? 1 : 0);
    glUniform1f(loc("wipeX"), wipeX);
    glUniform4f(loc("viewport"), float(r.x()), float(r.y()), float(r.width()), float(r.height()));
    glUniform2f(loc("centre"), float(placement.centre.x()), float(placement.centre.y()));
    glUniform1f(loc("zoom"), float(placement.zoom));
    glUniform1i(loc("level"), std::max(0, s.level));
    glUniform1i(loc("channel"), int(s.channel));
    glUniform1i(loc("toneOperator"), int(s.toneOperator));
    glUniform1f(loc("exposure"), s.exposure);
    glUniform1i(loc("srgb"), s.srgb ? 1 : 0);
    glUniform1f(loc("gamma"), s.gamma);
    glUniform1i(loc("falseColour"), s.falseColour ? 1 : 0);
    glUniform2f(loc("range"), s.rangeMin, s.rangeMax);
    glUniform3fv(loc("stops"), GLsizei(kFalseColourStops.size()), kFalseColourStops[0].data());
    glUniform3f(loc("background"), 0.16f, 0.16f, 0.17f);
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
