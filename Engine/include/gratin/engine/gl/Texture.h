#pragma once

#include "gratin/engine/core/Size.h"
#include "gratin/engine/gl/GlObject.h"

namespace gratin::gl {

struct TextureTraits {
    static void destroy(GLuint id) { glDeleteTextures(1, &id); }
};

/** @brief Filtering of a texture when sampled. */
enum class Filter { Nearest, Linear };
/** @brief Wrapping of texture coordinates outside [0,1]. */
enum class Wrap { ClampToEdge, Repeat, MirroredRepeat, ClampToBorder };

/**
 * @brief An immutable-storage 2D texture (RGBA32F unless told otherwise) — what every graph
 *        edge carries. Contents are written by rendering into it or through GpuTransfer.
 */
class Texture2D : public GlObject<TextureTraits> {
public:
    explicit Texture2D(NoCreateT) noexcept : GlObject(NoCreate) {}
    /** @brief Allocates width x height with @p levels mipmap levels (1 = no mipmaps). */
    Texture2D(int width, int height, GLenum internalFormat = GL_RGBA32F, int levels = 1);
    Texture2D(Texture2D&&) noexcept = default;
    Texture2D& operator=(Texture2D&&) noexcept = default;

    int width() const { return m_width; }
    int height() const { return m_height; }
    int levels() const { return m_levels; }
    Size size() const { return {m_width, m_height}; }
    /** @brief The size of @p texture, empty for none (an unconnected input). */
    static Size sizeOf(const Texture2D* texture) { return texture ? texture->size() : Size{}; }
    GLenum internalFormat() const { return m_format; }

    void setFilter(Filter minify, Filter magnify);
    void setWrap(Wrap wrap);
    void bind(GLuint unit) const { glBindTextureUnit(unit, id()); }

private:
    int m_width = 0;
    int m_height = 0;
    int m_levels = 0;
    GLenum m_format = 0;
};

/** @brief The largest texture side the current context allows (GL_MAX_TEXTURE_SIZE), capped at
 *         kMaxTextureSize, the engine's own limit. */
int maxTextureSize();

}  // namespace gratin::gl
