#pragma once

#include <memory>
#include <vector>

#include "gratin/engine/library/PluginNode.h"

namespace gratin::nodes {

/**
 * @brief Poisson diffusion / reconstruction on the GPU with multigrid (paper 4.3): solves
 *        lap(u) = f on free pixels, u = c on fixed ones (constraint alpha > 0.5), with Neumann
 *        borders. A full-multigrid pass gives the first guess, then V-cycles of red-black
 *        Gauss-Seidel sweeps refine it. The coarse levels solve for the correction with
 *        coarsened coefficients (poissonCoarsen.glsl): a fixed pixel or border keeps grounding
 *        the coarse cells near it as a wall where it really is, and a coarse cell is fixed only
 *        when all its children are. Residuals are restricted by 2x2 sums over 4, corrections
 *        prolonged bilinearly. With no 'laplacian' input (f = 0) it diffuses the fixed colours
 *        smoothly into the free pixels (membrane interpolation).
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
        gl::RenderTargets f, coefficients, residual;  // coefficients: poissonCoarsen.glsl
        const gl::Texture2D* fTexture = nullptr;
        const gl::Texture2D* levelTexture = nullptr;  // the mask (finest) or the coefficients
        const gl::Texture2D* solution() const { return u[current].texture(0); }
    };
    void buildLevels(Size size);
    void relax(Level& level, bool finest, int colour, float omega,
               const gl::RenderTargets* into = nullptr);
    void smooth(Level& level, bool finest);  // one red-black sweep
    void restrictResidual(std::size_t l);
    void addCoarseCorrection(std::size_t l);
    void vCycle(std::size_t l);
    void fullMultigrid();

    gl::Program m_init{gl::NoCreate}, m_coefficients{gl::NoCreate}, m_coarsen{gl::NoCreate},
        m_stencil{gl::NoCreate}, m_restrict{gl::NoCreate}, m_prolong{gl::NoCreate};
    gl::RenderTargets m_finest;  // mask, right-hand side, starting guess of level 0
    std::vector<std::unique_ptr<Level>> m_levels;
    int m_smoothing = 3;
};

}  // namespace gratin::nodes
