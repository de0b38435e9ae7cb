#pragma once

#include <memory>

#include "gratin/engine/library/PluginNode.h"

namespace gratin::nodes {

/**
 * @brief Separable Gaussian blur: a horizontal pass into a temporary texture, then a vertical
 *        pass into the output; taps out to 3 sigma, edges clamped.
 */
class GaussianBlurNode final : public PluginNode {
public:
    static constexpr const char* kTypeId = "gratin.filter.gaussian-blur";
    static constexpr int kVersion = 1;
    static std::shared_ptr<NodeHandle> makeHandle();

    explicit GaussianBlurNode(const NodeHandle& handle);
    void init() override;
    void apply() override;
    void clean() override;

    /** @brief Largest sigma: beyond it one pass would read more than 385 texels a pixel. */
    static constexpr float kMaxSigma = 64.f;

private:
    gl::Program m_program{gl::NoCreate};
    gl::RenderTargets m_horizontal;
};

}  // namespace gratin::nodes
