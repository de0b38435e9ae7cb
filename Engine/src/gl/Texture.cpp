#include "gratin/engine/gl/Texture.h"

#include <algorithm>

#include "gratin/engine/core/Error.h"

namespace gratin::gl {
namespace {

GLuint createTexture(GLenum target) {
    GLuint id = 0;
    glCreateTextures(target, 1, &id);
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
    : GlObject(createTexture(GL_TEXTURE_2D)),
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

Texture3D::Texture3D(int width, int height, int depth, GLenum internalFormat, std::size_t bytes)
    : GlObject(createTexture(GL_TEXTURE_3D)),
      m_width(width),
      m_height(height),
      m_depth(depth),
      m_format(internalFormat) {
    const std::string size =
        std::to_string(width) + "x" + std::to_string(height) + "x" + std::to_string(depth);
    if (width <= 0 || height <= 0 || depth <= 0) throw Error("invalid 3D texture size " + size);
    for (int i = 0; i < 32 && glGetError() != GL_NO_ERROR; ++i) {
    }  // earlier errors are not this allocation's
    glTextureStorage3D(id(), 1, internalFormat, width, height, depth);
    if (const GLenum error = glGetError(); error != GL_NO_ERROR)
        throw Error("the GPU could not allocate " + std::to_string(bytes / (1024 * 1024)) +
                    " MiB for a " + size + " volume texture (" +
                    (error == GL_OUT_OF_MEMORY ? std::string("GL_OUT_OF_MEMORY")
                                               : "GL error " + std::to_string(error)) +
                    ")");
    setFilter(Filter::Linear);
    glTextureParameteri(id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTextureParameteri(id(), GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
}

void Texture3D::setFilter(Filter filter) {
    const GLint mode = filter == Filter::Nearest ? GL_NEAREST : GL_LINEAR;
    glTextureParameteri(id(), GL_TEXTURE_MIN_FILTER, mode);
    glTextureParameteri(id(), GL_TEXTURE_MAG_FILTER, mode);
}

int max3DTextureSize() {
    GLint size = 0;
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &size);
    return int(size);
}

int maxTextureSize() {
    GLint size = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &size);
    return std::min(int(size), kMaxTextureSize);
}

}  // namespace gratin::gl
