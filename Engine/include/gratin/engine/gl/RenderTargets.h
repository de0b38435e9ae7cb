#pragma once

#include <vector>

#include "gratin/engine/core/Size.h"
#include "gratin/engine/gl/Framebuffer.h"
#include "gratin/engine/gl/Texture.h"

namespace gratin::gl {

/**
 * @brief A node's outputs: one texture per output (RGBA32F unless told otherwise), all attached
 *        to one framebuffer (attachment i = output i = `layout(location = i)`). Reallocated
 *        only when the size, the number of outputs or their format changes.
 */
class RenderTargets {
public:
    /** @brief Makes sure there are @p count textures of @p size in @p format, and a depth
     *         texture when @p depth (3D kinds draw with a depth test). */
    void ensure(Size size, int count, bool depth = false, GLenum format = GL_RGBA32F);
    void release();

    int count() const { return int(m_textures.size()); }
    Size size() const { return m_size; }
    const Texture2D* texture(int i) const {
        return i >= 0 && i < count() ? &m_textures[std::size_t(i)] : nullptr;
    }
    const Framebuffer& framebuffer() const { return m_framebuffer; }
    bool hasDepth() const { return bool(m_depth); }
    /** @brief The depth texture (GL_DEPTH_COMPONENT32F), nullptr without one. */
    const Texture2D* depth() const { return m_depth ? &m_depth : nullptr; }
    /** @brief Binds the framebuffer with the viewport on the whole size. */
    void bind() const { m_framebuffer.bindForDrawing(); }
    /** @brief Clears every colour target to the colour given, and the depth to 1 (far). */
    void clear(float r = 0.f, float g = 0.f, float b = 0.f, float a = 0.f) const;

private:
    std::vector<Texture2D> m_textures;
    Texture2D m_depth{NoCreate};
    Framebuffer m_framebuffer{NoCreate};
    Size m_size;
    GLenum m_format = GL_RGBA32F;
};

}  // namespace gratin::gl
