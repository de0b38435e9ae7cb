#include "gratin/engine/gl/RenderTargets.h"

namespace gratin::gl {

void RenderTargets::ensure(Size size, int count, bool depth, GLenum format) {
    if (size == m_size && this->count() == count && hasDepth() == depth && format == m_format &&
        m_framebuffer)
        return;
    m_textures.clear();
    std::vector<const Texture2D*> targets;
    for (int i = 0; i < count; ++i) m_textures.emplace_back(size.width, size.height, format);
    for (const Texture2D& t : m_textures) targets.push_back(&t);
    m_depth =
        depth ? Texture2D(size.width, size.height, GL_DEPTH_COMPONENT32F) : Texture2D(NoCreate);
    m_framebuffer = Framebuffer(targets, 0, depth ? &m_depth : nullptr);
    m_size = size;
    m_format = format;
}

void RenderTargets::release() {
    m_textures.clear();
    m_depth = Texture2D(NoCreate);
    m_framebuffer = Framebuffer(NoCreate);
    m_size = {};
}

void RenderTargets::clear(float r, float g, float b, float a) const {
    const float value[4] = {r, g, b, a};
    for (int i = 0; i < count(); ++i)
        glClearNamedFramebufferfv(m_framebuffer.id(), GL_COLOR, i, value);
    const float far = 1.f;
    if (m_depth) glClearNamedFramebufferfv(m_framebuffer.id(), GL_DEPTH, 0, &far);
}

}  // namespace gratin::gl
