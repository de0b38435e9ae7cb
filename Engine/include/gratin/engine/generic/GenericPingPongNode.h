#pragma once

#include <memory>

#include "gratin/engine/generic/FullscreenGenericNode.h"
#include "gratin/engine/gl/RenderTargets.h"

namespace gratin {

/**
 * @brief The generic ping-pong node (paper Figure 10): the user's fragment shader applied
 *        `passes` times, each pass reading the previous one's result through a `pingpongN`
 *        sampler per output (N = output index) and knowing its number from `numPass` (0 first).
 *        The first pass sees only the inputs (its pingpong samplers are unbound). Two sets of
 *        targets alternate, so nothing is copied; the outputs are the last pass's targets.
 */
class GenericPingPongNode final : public FullscreenGenericNode {
public:
    static constexpr const char* kTypeId = "gratin.generic.pingpong";
    static constexpr int kVersion = 1;
    static constexpr int kMaxPasses = 10000;
    static std::shared_ptr<NodeHandle> makeHandle();

    explicit GenericPingPongNode(const NodeHandle& handle);

    int passes() const { return m_passes; }
    /** @brief Number of passes, 1 to kMaxPasses (throws Error otherwise). */
    void setPasses(int passes);

    void apply() override;
    void clean() override;
    bool releaseOutputs() override;
    const gl::Texture2D* outputTexture(int port) const override;
    Size outputSize() const override;

protected:
    std::string kindDeclarations() const override;

private:
    int m_passes = 10;
    gl::RenderTargets m_targets[2];
    int m_last = 0;  // which targets the last pass wrote
};

}  // namespace gratin
