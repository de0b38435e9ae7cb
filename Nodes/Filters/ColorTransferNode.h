#pragma once

#include <memory>
#include <vector>

#include "gratin/engine/library/PluginNode.h"

namespace gratin::nodes {

/**
 * @brief Colour transfer by mean and variance (Reinhard et al. 2001; paper Figure 1, bottom):
 *        the image's per-channel mean and standard deviation are matched to the palette's, in
 *        RGB or in the l-alpha-beta space. Statistics come from a GPU reduction (4x4 blocks per
 *        step down to one texel), so nothing leaves the GPU.
 */
class ColorTransferNode final : public PluginNode {
public:
    static constexpr const char* kTypeId = "gratin.filter.color-transfer";
    static constexpr int kVersion = 1;
    static std::shared_ptr<NodeHandle> makeHandle();

    explicit ColorTransferNode(const NodeHandle& handle);
    void init() override;
    void apply() override;
    void clean() override;

private:
    /** Reduces input @p port to 1x1 totals; returns the last step's targets (sum, squares). */
    const gl::RenderTargets& reduce(int port, std::vector<gl::RenderTargets>& steps, bool lab);

    gl::Program m_statistics{gl::NoCreate}, m_transfer{gl::NoCreate};
    std::vector<gl::RenderTargets> m_imageSteps, m_paletteSteps;
};

}  // namespace gratin::nodes
