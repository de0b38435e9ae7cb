#pragma once

#include <cstddef>

#include "gratin/engine/core/Size.h"
#include "gratin/engine/gl/GlObject.h"
#include "gratin/engine/gl/TextureMemory.h"

namespace gratin::gl {

struct TextureTraits {
    static constexpr GlObjectKind kind = GlObjectKind::Texture;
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
    /** @brief Allocates width x height with @p levels mipmap levels (1 = no mipmaps).
     *  @throws Error saying how much was asked when it would pass the texture budget or the
     *          GPU cannot allocate it (see TextureMemory.h). */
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
    /** @brief Bytes of its storage, all levels. */
    std::size_t bytes() const { return m_reservation.bytes(); }

    void setFilter(Filter minify, Filter magnify);
    void setWrap(Wrap wrap);
    void bind(GLuint unit) const { glBindTextureUnit(unit, id()); }

private:
    int m_width = 0;
    int m_height = 0;
    int m_levels = 0;
    GLenum m_format = 0;
    TextureReservation m_reservation;
};

/**
 * @brief An immutable-storage 3D texture: a volume's voxels, owned by the node that reads the
 *        volume (edges stay 2D). Filled once through gl::uploadVolume().
 */
class Texture3D : public GlObject<TextureTraits> {
public:
    explicit Texture3D(NoCreateT) noexcept : GlObject(NoCreate) {}
    /** @brief Allocates width x height x depth of @p internalFormat (one level), clamped to
     *         the edge, linearly filtered.
     *  @throws Error saying how much was asked when it would pass the texture budget or the
     *          GPU cannot allocate it (GL_OUT_OF_MEMORY). */
    Texture3D(int width, int height, int depth, GLenum internalFormat, std::size_t bytes);
    Texture3D(Texture3D&&) noexcept = default;
    Texture3D& operator=(Texture3D&&) noexcept = default;

    int width() const { return m_width; }
    int height() const { return m_height; }
    int depth() const { return m_depth; }
    GLenum internalFormat() const { return m_format; }

    void setFilter(Filter filter);
    void bind(GLuint unit) const { glBindTextureUnit(unit, id()); }

private:
    int m_width = 0;
    int m_height = 0;
    int m_depth = 0;
    GLenum m_format = 0;
    TextureReservation m_reservation;
};

/** @brief The largest texture side the current context allows (GL_MAX_TEXTURE_SIZE), capped at
 *         kMaxTextureSize, the engine's own limit. */
int maxTextureSize();

/** @brief GL_MAX_3D_TEXTURE_SIZE of the current context: the largest side of a volume. */
int max3DTextureSize();

}  // namespace gratin::gl
