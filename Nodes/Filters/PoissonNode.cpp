#include "PoissonNode.h"

#include <algorithm>

#include "FilterShaders.h"
#include "gratin/engine/core/Error.h"

namespace gratin::nodes {
namespace {

// Red-black Gauss-Seidel over-relaxed by 1.15: with 2 + 2 sweeps it reduced the residual of the
// benchmark problem about x0.1 a V-cycle (weighted Jacobi, 3 + 3 sweeps: about x0.25).
constexpr float kOmega = 1.15f;
constexpr int kCoarsestSweeps = 20;

}  // namespace

std::shared_ptr<NodeHandle> PoissonNode::makeHandle() {
    NodeTypeInfo info;
    info.id = kTypeId;
    info.version = kVersion;
    info.name = "Poisson";
    info.path = "Filter/";
    info.description = "Poisson diffusion / reconstruction with a GPU multigrid solver.";
    info.help =
        "Solves lap(u) = f for every pixel whose 'constraints' alpha is <= 0.5, and u = the\n"
        "constraint's colour where alpha > 0.5; the image borders are Neumann (no flux).\n"
        "'laplacian' is f (rgb); without it f = 0 and the fixed colours diffuse smoothly.\n"
        "A full-multigrid pass gives the first guess; then 'cycles' V-cycles refine it, each with\n"
        "'smoothing' red-black Gauss-Seidel sweeps before and after the coarse correction.\n"
        "The discrete Laplacian is the 5-point one, unit spacing.";
    info.inputs = {"constraints", "laplacian"};
    info.outputs = {"solution"};
    return makeNodeHandle<PoissonNode>(std::move(info));
}

PoissonNode::PoissonNode(const NodeHandle& handle) : PluginNode(handle) {
    parameters().add(Parameter("cycles", ParameterType::Int)
                         .setRange(1, 100)
                         .setLabel("V-cycles")
                         .setDefault({10}));
    parameters().add(Parameter("smoothing", ParameterType::Int)
                         .setRange(1, 20)
                         .setLabel("Sweeps per level")
                         .setDefault({2}));
}

void PoissonNode::init() {
    m_init = fullscreenProgram(kPoissonInitGlsl);
    m_coefficients = fullscreenProgram(kPoissonCoefficientsGlsl);
    m_coarsen = fullscreenProgram(kPoissonCoarsenGlsl);
    m_stencil = fullscreenProgram(kPoissonStencilGlsl);
    m_restrict = fullscreenProgram(kPoissonRestrictGlsl);
    m_prolong = fullscreenProgram(kPoissonProlongGlsl);
}

void PoissonNode::buildLevels(Size size) {
    if (!m_levels.empty() && m_levels.front()->size == size) return;
    m_levels.clear();
    float h2 = 1.f;
    for (Size s = size;; s = {(s.width + 1) / 2, (s.height + 1) / 2}, h2 *= 4.f) {
        auto level = std::make_unique<Level>();
        level->size = s;
        level->h2 = h2;
        for (auto& u : level->u) u.ensure(s, 1);
        level->residual.ensure(s, 1);
        level->coefficients.ensure(s, 2);  // weights, grounding and fixed; grounding by side
        level->levelTexture = level->coefficients.texture(0);
        if (!m_levels.empty()) {
            level->f.ensure(s, 1);
            level->fTexture = level->f.texture(0);
        }
        m_levels.push_back(std::move(level));
        if (std::max(s.width, s.height) <= 2) break;  // the coarsest level is solved by sweeps
    }
}

void PoissonNode::relax(Level& level, bool finest, int colour, float omega,
                        const gl::RenderTargets* into) {
    level.solution()->bind(0);
    level.fTexture->bind(1);
    level.levelTexture->bind(2);
    m_stencil.setUniform("h2", level.h2);
    m_stencil.setUniform("omega", omega);
    m_stencil.setUniform("finest", int(finest));
    m_stencil.setUniform("residual", 0);
    m_stencil.setUniform("colour", colour);
    if (into) {
        drawFullscreen(m_stencil, *into);
        return;
    }
    drawFullscreen(m_stencil, level.u[1 - level.current]);
    level.current = 1 - level.current;
}

void PoissonNode::smooth(Level& level, bool finest) {
    relax(level, finest, 0, kOmega);
    relax(level, finest, 1, kOmega);
}

void PoissonNode::restrictResidual(std::size_t l) {
    Level& fine = *m_levels[l];
    fine.solution()->bind(0);
    fine.fTexture->bind(1);
    fine.levelTexture->bind(2);
    m_stencil.setUniform("h2", fine.h2);
    m_stencil.setUniform("finest", int(l == 0));
    m_stencil.setUniform("residual", 1);
    drawFullscreen(m_stencil, fine.residual);
    fine.residual.texture(0)->bind(0);
    drawFullscreen(m_restrict, m_levels[l + 1]->f);
}

void PoissonNode::addCoarseCorrection(std::size_t l) {
    Level& fine = *m_levels[l];
    fine.solution()->bind(0);
    m_levels[l + 1]->solution()->bind(1);
    fine.levelTexture->bind(2);
    drawFullscreen(m_prolong, fine.u[1 - fine.current]);
    fine.current = 1 - fine.current;
}

void PoissonNode::vCycle(std::size_t l) {
    Level& level = *m_levels[l];
    const bool finest = l == 0;
    if (l + 1 == m_levels.size()) {
        for (int i = 0; i < kCoarsestSweeps; ++i) smooth(level, finest);
        return;
    }
    for (int i = 0; i < m_smoothing; ++i) smooth(level, finest);
    restrictResidual(l);
    Level& coarse = *m_levels[l + 1];
    coarse.u[coarse.current].clear(0.f, 0.f, 0.f, 1.f);  // the correction starts at zero
    vCycle(l + 1);
    addCoarseCorrection(l);
    for (int i = 0; i < m_smoothing; ++i) smooth(level, finest);
}

void PoissonNode::fullMultigrid() {
    // The residual of the starting guess, restricted down to the coarsest level: each level's
    // correction problem. Solved from the coarsest up, each level starting from the coarser one's
    // prolonged solution and refined by one V-cycle; level 0 then gets its correction.
    const std::size_t coarsest = m_levels.size() - 1;
    if (coarsest == 0) return;
    restrictResidual(0);
    for (std::size_t l = 1; l < coarsest; ++l) {
        m_levels[l]->f.texture(0)->bind(0);
        drawFullscreen(m_restrict, m_levels[l + 1]->f);
    }
    for (std::size_t l = coarsest;; --l) {
        Level& level = *m_levels[l];
        level.u[level.current].clear(0.f, 0.f, 0.f, 1.f);
        if (l < coarsest) addCoarseCorrection(l);
        vCycle(l);
        if (l == 1) break;
    }
    addCoarseCorrection(0);
}

void PoissonNode::apply() {
    const Size size = inputSize(0);
    if (size.empty()) throw Error("input 'constraints' is not connected");
    const Size rhsSize = inputSize(1);
    if (!rhsSize.empty() && rhsSize != size)
        throw Error("'laplacian' is " + rhsSize.toString() + " but 'constraints' is " +
                    size.toString());
    m_smoothing = int(parameterValue("smoothing"));
    buildLevels(size);

    // Level 0's mask, right-hand side and starting guess, then every level's coefficients.
    m_finest.ensure(size, 3);
    bindInput(0, 0);
    bindInput(1, 1);
    m_init.setUniform("constraints", 0);
    m_init.setUniform("laplacian", 1);
    m_init.setUniform("hasLaplacian", int(!rhsSize.empty()));
    drawFullscreen(m_init, m_finest);
    Level& finest = *m_levels.front();
    m_finest.texture(0)->bind(0);
    m_coefficients.setUniform("mask", 0);
    drawFullscreen(m_coefficients, finest.coefficients);
    m_coarsen.setUniform("fineCoefficients", 0);
    m_coarsen.setUniform("fineGrounding", 1);
    for (std::size_t l = 1; l < m_levels.size(); ++l) {
        m_levels[l - 1]->coefficients.texture(0)->bind(0);
        m_levels[l - 1]->coefficients.texture(1)->bind(1);
        drawFullscreen(m_coarsen, m_levels[l]->coefficients);
    }
    finest.levelTexture = m_finest.texture(0);
    finest.fTexture = m_finest.texture(1);
    m_stencil.setUniform("u", 0);
    m_stencil.setUniform("f", 1);
    m_stencil.setUniform("level", 2);
    m_prolong.setUniform("u", 0);
    m_prolong.setUniform("correction", 1);
    m_prolong.setUniform("mask", 2);
    m_restrict.setUniform("fine", 0);

    // Start from the constraints (free pixels 0): the first sweep copies them into u.
    finest.current = 0;
    m_finest.texture(2)->bind(0);
    finest.fTexture->bind(1);
    finest.levelTexture->bind(2);
    m_stencil.setUniform("h2", 1.f);
    m_stencil.setUniform("omega", 0.f);
    m_stencil.setUniform("finest", 1);
    m_stencil.setUniform("residual", 0);
    m_stencil.setUniform("colour", -1);
    drawFullscreen(m_stencil, finest.u[finest.current]);
    fullMultigrid();
    for (int c = 0; c < int(parameterValue("cycles")); ++c) vCycle(0);
    relax(finest, true, -1, 0.f, &outputs(size));  // omega 0: a copy that keeps the fixed values
}

void PoissonNode::clean() {
    for (gl::Program* p :
         {&m_init, &m_coefficients, &m_coarsen, &m_stencil, &m_restrict, &m_prolong})
        *p = gl::Program(gl::NoCreate);
    m_finest.release();
    m_levels.clear();
    PluginNode::clean();
}

}  // namespace gratin::nodes
