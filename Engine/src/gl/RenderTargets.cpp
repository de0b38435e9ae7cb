#include "gratin/engine/gl/RenderTargets.h"

namespace gratin::gl {

void RenderTargets::ensure(Size size, int count) {
    if (size == m_size && this->count() == count && m_framebuffer) return;
    m_textures.clear();
    std::vector<const Texture2D*> targets;
    for (int i = 0; i < count; ++i) m_textures.emplace_back(size.width, size.height);
    for (const Texture2D& t : m_textures) targets.push_back(&t);
    m_framebuffer = Framebuffer(targets);
    m_size = size;
}

void RenderTargets::release() {
    m_textures.clear();
    m_framebuffer = Framebuffer(NoCreate);
    m_size = {};
}

void RenderTargets::clear(float r, float g, float b, float a) const {
    const float value[4] = {r, g, b, a};
    for (int i = 0; i < count(); ++i) glClearNamedFramebufferfv(m_framebuffer.id(), GL_COLOR, i, value);
}

}  // namespace gratin::gl
