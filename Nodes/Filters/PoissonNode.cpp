#include "PoissonNode.h"

#include <algorithm>

#include "FilterShaders.h"
#include "gratin/engine/core/Error.h"

namespace gratin::nodes {
namespace {

constexpr float kOmega = 0.8f;  // weighted Jacobi's best smoothing factor for the 5-point stencil
constexpr int kCoarsestSweeps = 40;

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
        "'cycles' multigrid V-cycles are run, each with 'smoothing' Jacobi sweeps before and\n"
        "after the coarse correction. The discrete Laplacian is the 5-point one, unit spacing.";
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
                         .setDefault({3}));
}

void PoissonNode::init() {
    m_init = fullscreenProgram(kPoissonInitGlsl);
    m_smooth = fullscreenProgram(kPoissonSmoothGlsl);
    m_residual = fullscreenProgram(kPoissonResidualGlsl);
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
        if (!m_levels.empty()) {
            level->f.ensure(s, 1);
            level->mask.ensure(s, 1);
            level->fTexture = level->f.texture(0);
            level->maskTexture = level->mask.texture(0);
        }
        m_levels.push_back(std::move(level));
        if (std::min(s.width, s.height) <= 2) break;
    }
}

void PoissonNode::smooth(Level& level, bool finest, float omega, const gl::RenderTargets* into) {
    level.solution()->bind(0);
    level.fTexture->bind(1);
    level.maskTexture->bind(2);
    m_smooth.setUniform("h2", level.h2);
    m_smooth.setUniform("omega", omega);
    m_smooth.setUniform("finest", int(finest));
    if (into) {
        drawFullscreen(m_smooth, *into);
        return;
    }
    drawFullscreen(m_smooth, level.u[1 - level.current]);
    level.current = 1 - level.current;
}

void PoissonNode::vCycle(std::size_t l) {
    Level& fine = *m_levels[l];
    const bool finest = l == 0;
    if (l + 1 == m_levels.size()) {
        for (int i = 0; i < kCoarsestSweeps; ++i) smooth(fine, finest, kOmega);
        return;
    }
    for (int i = 0; i < m_smoothing; ++i) smooth(fine, finest, kOmega);
    fine.solution()->bind(0);
    fine.fTexture->bind(1);
    fine.maskTexture->bind(2);
    m_residual.setUniform("h2", fine.h2);
    drawFullscreen(m_residual, fine.residual);

    Level& coarse = *m_levels[l + 1];
    fine.residual.texture(0)->bind(0);
    drawFullscreen(m_restrict, coarse.f);
    coarse.u[coarse.current].clear(0.f, 0.f, 0.f, 1.f);  // the correction starts at zero
    vCycle(l + 1);

    fine.solution()->bind(0);
    coarse.solution()->bind(1);
    fine.maskTexture->bind(2);
    drawFullscreen(m_prolong, fine.u[1 - fine.current]);
    fine.current = 1 - fine.current;
    for (int i = 0; i < m_smoothing; ++i) smooth(fine, finest, kOmega);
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

    // Level 0's mask, right-hand side and starting guess, then the coarse masks.
    m_finest.ensure(size, 3);
    bindInput(0, 0);
    bindInput(1, 1);
    m_init.setUniform("constraints", 0);
    m_init.setUniform("laplacian", 1);
    m_init.setUniform("hasLaplacian", int(!rhsSize.empty()));
    drawFullscreen(m_init, m_finest);
    Level& finest = *m_levels.front();
    finest.maskTexture = m_finest.texture(0);
    finest.fTexture = m_finest.texture(1);
    for (std::size_t l = 1; l < m_levels.size(); ++l) {
        m_levels[l - 1]->maskTexture->bind(0);
        drawFullscreen(m_restrict, m_levels[l]->mask);
    }
    for (const gl::Program* p : {&m_smooth, &m_residual, &m_prolong}) {
        p->setUniform("u", 0);
        p->setUniform("f", 1);
        p->setUniform("correction", 1);
        p->setUniform("mask", 2);
    }
    m_restrict.setUniform("fine", 0);

    // Start from the constraints (free pixels 0): the first sweep copies them into u.
    m_finest.texture(2)->bind(0);
    finest.fTexture->bind(1);
    finest.maskTexture->bind(2);
    m_smooth.setUniform("h2", 1.f);
    m_smooth.setUniform("omega", 0.f);
    m_smooth.setUniform("finest", 1);
    drawFullscreen(m_smooth, finest.u[finest.current]);
    for (int c = 0; c < int(parameterValue("cycles")); ++c) vCycle(0);
    smooth(finest, true, 0.f, &outputs(size));  // omega 0: a copy that keeps the fixed values
}

void PoissonNode::clean() {
    for (gl::Program* p : {&m_init, &m_smooth, &m_residual, &m_restrict, &m_prolong})
        *p = gl::Program(gl::NoCreate);
    m_finest.release();
    m_levels.clear();
    PluginNode::clean();
}

}  // namespace gratin::nodes
