#pragma once

#include <memory>
#include <vector>

#include "gratin/engine/library/PluginNode.h"

namespace gratin::nodes {

/**
 * @brief Poisson diffusion / reconstruction on the GPU with multigrid V-cycles (paper 4.3):
 *        solves lap(u) = f on free pixels, u = c on fixed ones (constraint alpha > 0.5), with
 *        Neumann borders. Weighted-Jacobi smoothing, restriction of residuals by 2x2 means,
 *        bilinear prolongation of corrections; a coarse pixel with a fixed child is fixed.
 *        With no 'laplacian' input (f = 0) it diffuses the fixed colours smoothly into the free
 *        pixels (membrane interpolation).
 */
class PoissonNode final : public PluginNode {
public:
    static constexpr const char* kTypeId = "gratin.filter.poisson";
    static constexpr int kVersion = 1;
    static std::shared_ptr<NodeHandle> makeHandle();

    explicit PoissonNode(const NodeHandle& handle);
    void init() override;
    void apply() override;
    void clean() override;

private:
    struct Level {
        Size size;
        float h2 = 1.f;  // (grid spacing)^2 relative to the finest level
        gl::RenderTargets u[2];
        int current = 0;
        gl::RenderTargets f, mask, residual;
        const gl::Texture2D* fTexture = nullptr;
        const gl::Texture2D* maskTexture = nullptr;
        const gl::Texture2D* solution() const { return u[current].texture(0); }
    };
    void buildLevels(Size size);
    void smooth(Level& level, bool finest, float omega, const gl::RenderTargets* into = nullptr);
    void vCycle(std::size_t l);

    gl::Program m_init{gl::NoCreate}, m_smooth{gl::NoCreate}, m_residual{gl::NoCreate},
        m_restrict{gl::NoCreate}, m_prolong{gl::NoCreate};
    gl::RenderTargets m_finest;  // mask, right-hand side, starting guess of level 0
    std::vector<std::unique_ptr<Level>> m_levels;
    int m_smoothing = 3;
};

}  // namespace gratin::nodes
