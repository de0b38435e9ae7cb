#include "gratin/engine/gl/Framebuffer.h"

#include <algorithm>
#include <array>

#include "gratin/engine/core/Error.h"

namespace gratin::gl {
namespace {

GLuint createFramebuffer() {
    GLuint id = 0;
    glCreateFramebuffers(1, &id);
    return id;
}

constexpr int kMaxAttachments = 8;

}  // namespace

Framebuffer::Framebuffer(const std::vector<const Texture2D*>& colorTargets, int level,
                         const Texture2D* depth)
    : GlObject(createFramebuffer()) {
    if (colorTargets.empty() || colorTargets.size() > kMaxAttachments)
        throw Error("a framebuffer needs 1 to 8 colour targets, got " +
                    std::to_string(colorTargets.size()));
    m_attachmentCount = int(colorTargets.size());
    m_width = std::max(1, colorTargets[0]->width() >> level);
    m_height = std::max(1, colorTargets[0]->height() >> level);
    std::array<GLenum, kMaxAttachments> drawBuffers{};
    for (int i = 0; i < m_attachmentCount; ++i) {
        glNamedFramebufferTexture(id(), GL_COLOR_ATTACHMENT0 + i, colorTargets[i]->id(), level);
        drawBuffers[i] = GL_COLOR_ATTACHMENT0 + i;
    }
    glNamedFramebufferDrawBuffers(id(), m_attachmentCount, drawBuffers.data());
    if (depth) glNamedFramebufferTexture(id(), GL_DEPTH_ATTACHMENT, depth->id(), 0);
    const GLenum status = glCheckNamedFramebufferStatus(id(), GL_DRAW_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw Error("framebuffer incomplete (status " + std::to_string(status) + ")");
}

void Framebuffer::bindForDrawing() const {
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, id());
    glViewport(0, 0, m_width, m_height);
}

}  // namespace gratin::gl
