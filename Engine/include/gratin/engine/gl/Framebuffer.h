#pragma once

#include <vector>

#include "gratin/engine/gl/GlObject.h"
#include "gratin/engine/gl/Texture.h"

namespace gratin::gl {

struct FramebufferTraits {
    static constexpr GlObjectKind kind = GlObjectKind::Framebuffer;
    static void destroy(GLuint id) { glDeleteFramebuffers(1, &id); }
};

/**
 * @brief A framebuffer whose colour attachments are a node's output textures (several outputs
 *        = multiple render targets, attachment i = layout(location = i)).
 */
class Framebuffer : public GlObject<FramebufferTraits> {
public:
    explicit Framebuffer(NoCreateT) noexcept : GlObject(NoCreate) {}
    /** @brief Attaches level @p level of each texture as colour attachment i, in order, and
     *         @p depth (a depth texture of the same size) when given. */
    explicit Framebuffer(const std::vector<const Texture2D*>& colorTargets, int level = 0,
                         const Texture2D* depth = nullptr);
    Framebuffer(Framebuffer&&) noexcept = default;
    Framebuffer& operator=(Framebuffer&&) noexcept = default;

    /** @brief Binds for drawing with all attachments enabled and the viewport set to their size. */
    void bindForDrawing() const;
    int width() const { return m_width; }
    int height() const { return m_height; }

private:
    int m_width = 0;
    int m_height = 0;
    int m_attachmentCount = 0;
};

}  // namespace gratin::gl
