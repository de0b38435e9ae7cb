#pragma once

#include <memory>

#include "gratin/engine/library/PluginNode.h"

namespace gratin::nodes {

/**
 * @brief 2D FFT on the GPU (paper 4.3): radix-4 Stockham stages (one radix-2 stage where log2 N
 *        is odd) along x then y, ping-ponging
 *        between two textures. A texel holds two complex numbers, (R + iG) and (B + iA), so one
 *        node transforms two complex images (or an RGB image's R and B channels as real parts).
 *        The inverse divides by the number of pixels, so forward then inverse is the identity.
 *        Sizes must be powers of two.
 */
class FftNode final : public PluginNode {
public:
    static constexpr const char* kTypeId = "gratin.filter.fft";
    static constexpr int kVersion = 1;
    static std::shared_ptr<NodeHandle> makeHandle();

    explicit FftNode(const NodeHandle& handle);
    void init() override;
    void apply() override;
    void clean() override;

private:
    gl::Program m_program{gl::NoCreate};
    gl::RenderTargets m_ping;
    gl::RenderTargets m_pong;
};

}  // namespace gratin::nodes
