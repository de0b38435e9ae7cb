#include "gratin/engine/gl/Texture.h"

#include <algorithm>

#include "gratin/engine/core/Error.h"

namespace gratin::gl {
namespace {

GLuint createTexture() {
    GLuint id = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &id);
    return id;
}

GLint toGl(Wrap wrap) {
    switch (wrap) {
        case Wrap::ClampToEdge:
            return GL_CLAMP_TO_EDGE;
        case Wrap::Repeat:
            return GL_REPEAT;
        case Wrap::MirroredRepeat:
            return GL_MIRRORED_REPEAT;
        case Wrap::ClampToBorder:
            return GL_CLAMP_TO_BORDER;
    }
    return GL_CLAMP_TO_EDGE;
}

}  // namespace

Texture2D::Texture2D(int width, int height, GLenum internalFormat, int levels)
    : GlObject(createTexture()),
      m_width(width),
      m_height(height),
      m_levels(levels),
      m_format(internalFormat) {
    if (width <= 0 || height <= 0 || levels <= 0)
        throw Error("invalid texture size " + std::to_string(width) + "x" + std::to_string(height));
    glTextureStorage2D(id(), levels, internalFormat, width, height);
    setFilter(Filter::Linear, Filter::Linear);
    setWrap(Wrap::ClampToEdge);
}

void Texture2D::setFilter(Filter minify, Filter magnify) {
    const bool mip = m_levels > 1;
    GLint min = minify == Filter::Nearest ? (mip ? GL_NEAREST_MIPMAP_NEAREST : GL_NEAREST)
                                          : (mip ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    glTextureParameteri(id(), GL_TEXTURE_MIN_FILTER, min);
    glTextureParameteri(id(), GL_TEXTURE_MAG_FILTER,
                        magnify == Filter::Nearest ? GL_NEAREST : GL_LINEAR);
}

void Texture2D::setWrap(Wrap wrap) {
    glTextureParameteri(id(), GL_TEXTURE_WRAP_S, toGl(wrap));
    glTextureParameteri(id(), GL_TEXTURE_WRAP_T, toGl(wrap));
}

int maxTextureSize() {
    GLint size = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &size);
    return std::min(int(size), kMaxTextureSize);
}

}  // namespace gratin::gl
