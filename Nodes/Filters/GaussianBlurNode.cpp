#include "GaussianBlurNode.h"

#include <algorithm>
#include <cmath>

#include "FilterShaders.h"
#include "gratin/engine/core/Error.h"

namespace gratin::nodes {

std::shared_ptr<NodeHandle> GaussianBlurNode::makeHandle() {
    NodeTypeInfo info;
    info.id = kTypeId;
    info.version = kVersion;
    info.name = "Gaussian blur";
    info.path = "Filter/";
    info.description = "Separable Gaussian blur of standard deviation 'sigma' pixels.";
    info.help =
        "Blurs the input with a Gaussian of standard deviation sigma (in pixels of the input),\n"
        "as two 1D passes (x then y) taking every texel out to 3 sigma. Texels beyond the\n"
        "border repeat the edge. sigma = 0 copies the input. The output has the input's size.";
    info.inputs = {"image"};
    info.outputs = {"blurred"};
    return makeNodeHandle<GaussianBlurNode>(std::move(info));
}

GaussianBlurNode::GaussianBlurNode(const NodeHandle& handle) : PluginNode(handle) {
    parameters().add(Parameter("sigma", ParameterType::Float)
                         .setRange(0.0, kMaxSigma)
                         .setLabel("Sigma (pixels)")
                         .setDefault({2.0}));
}

void GaussianBlurNode::init() {
    m_program = fullscreenProgram(kGaussianBlurGlsl);
}

void GaussianBlurNode::apply() {
    const Size size = inputSize(0);
    if (size.empty()) throw Error("input 'image' is not connected");
    const float sigma = std::clamp(float(parameterValue("sigma")), 0.f, kMaxSigma);
    m_program.setUniform("sigma", sigma);
    m_program.setUniform("radius", int(std::ceil(3.f * sigma)));
    m_program.setUniform("image", 0);

    m_horizontal.ensure(size, 1);
    bindInput(0, 0);
    m_program.setUniform("direction", glm::ivec2(1, 0));
    drawFullscreen(m_program, m_horizontal);

    m_horizontal.texture(0)->bind(0);
    m_program.setUniform("direction", glm::ivec2(0, 1));
    drawFullscreen(m_program, outputs(size));
}

void GaussianBlurNode::clean() {
    m_program = gl::Program(gl::NoCreate);
    m_horizontal.release();
    PluginNode::clean();
}

}  // namespace gratin::nodes
