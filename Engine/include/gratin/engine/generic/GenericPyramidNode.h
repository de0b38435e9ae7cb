#pragma once

#include <memory>
#include <vector>

#include "gratin/engine/generic/FullscreenGenericNode.h"
#include "gratin/engine/gl/Framebuffer.h"
#include "gratin/engine/gl/Texture.h"

namespace gratin {

/**
 * @brief The generic pyramid node (paper Figure 9): mipmapped outputs whose every level the
 *        user's fragment shader computes, fine to coarse or coarse to fine. The header gives
 *        `nbLevels`, `numLevel` (0 = finest), `isFinest`, `isCoarsest` and, per output N, a
 *        `prevLevelN` sampler holding the level computed just before (nothing on the first).
 *        Nodes downstream read any level with textureLod().
 */
class GenericPyramidNode final : public FullscreenGenericNode {
public:
    static constexpr const char* kTypeId = "gratin.generic.pyramid";
    static constexpr int kVersion = 1;
    static std::shared_ptr<NodeHandle> makeHandle();

    enum class Order { FineToCoarse, CoarseToFine };

    explicit GenericPyramidNode(const NodeHandle& handle);

    Order order() const { return m_order; }
    void setOrder(Order order);

    void apply() override;
    void clean() override;
    bool releaseOutputs() override;
    const gl::Texture2D* outputTexture(int port) const override;
    Size outputSize() const override { return m_size; }

    /** @brief Levels of a full mipmap chain of @p size (down to 1x1). */
    static int levelCount(Size size);

protected:
    std::string kindDeclarations() const override;

private:
    void allocate(Size size);

    Order m_order = Order::FineToCoarse;
    std::vector<gl::Texture2D> m_outputs;
    std::vector<gl::Framebuffer> m_levels;  // one framebuffer per level, all outputs attached
    Size m_size;
};

}  // namespace gratin
