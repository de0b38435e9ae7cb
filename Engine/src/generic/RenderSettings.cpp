#include "gratin/engine/generic/RenderSettings.h"

namespace gratin {
namespace gl {

void applyBlend(Blend blend) {
    if (blend == Blend::None) {
        glDisable(GL_BLEND);
        return;
    }
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    if (blend == Blend::Add)
        glBlendFunc(GL_ONE, GL_ONE);
    else
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
}

void applyDepthTest(DepthTest depth) {
    if (depth == DepthTest::Off) {
        glDisable(GL_DEPTH_TEST);
        return;
    }
    glEnable(GL_DEPTH_TEST);
    const GLenum functions[] = {GL_LESS, GL_LEQUAL, GL_GREATER, GL_ALWAYS};
    glDepthFunc(functions[static_cast<int>(depth)]);
}

void applySampling(const Texture2D& texture, Filter filter, Wrap wrap) {
    const bool mip = texture.levels() > 1;
    const GLint min = filter == Filter::Nearest ? (mip ? GL_NEAREST_MIPMAP_NEAREST : GL_NEAREST)
                                                : (mip ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    glTextureParameteri(texture.id(), GL_TEXTURE_MIN_FILTER, min);
    glTextureParameteri(texture.id(), GL_TEXTURE_MAG_FILTER,
                        filter == Filter::Nearest ? GL_NEAREST : GL_LINEAR);
    const GLint modes[] = {GL_CLAMP_TO_EDGE, GL_REPEAT, GL_MIRRORED_REPEAT, GL_CLAMP_TO_BORDER};
    glTextureParameteri(texture.id(), GL_TEXTURE_WRAP_S, modes[static_cast<int>(wrap)]);
    glTextureParameteri(texture.id(), GL_TEXTURE_WRAP_T, modes[static_cast<int>(wrap)]);
}

}  // namespace gl
}  // namespace gratin
