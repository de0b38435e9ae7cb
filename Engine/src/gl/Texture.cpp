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

std::string formatName(GLenum format) {
    switch (format) {
        case GL_RGBA32F:
            return "RGBA32F";
        case GL_RGBA16F:
            return "RGBA16F";
        case GL_RG32F:
            return "RG32F";
        case GL_R32F:
            return "R32F";
        case GL_RGBA8:
            return "RGBA8";
        case GL_DEPTH_COMPONENT32F:
            return "depth";
        default:
            return "format " + std::to_string(format);
    }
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
    const std::size_t bytes = textureBytes(width, height, 1, internalFormat, levels);
    const std::string what = "a " + std::to_string(width) + "x" + std::to_string(height) + " " +
                             formatName(internalFormat) + " texture" +
                             (levels > 1 ? " with " + std::to_string(levels) + " levels" : "");
    m_reservation = TextureReservation(bytes, what);
    clearGlErrors();
    glTextureStorage2D(id(), levels, internalFormat, width, height);
    checkAllocation(bytes, what);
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
    const std::string what = "a " + size + " volume texture";
    m_reservation = TextureReservation(bytes, what);
    clearGlErrors();  // earlier errors are not this allocation's
    glTextureStorage3D(id(), 1, internalFormat, width, height, depth);
    checkAllocation(bytes, what);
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
