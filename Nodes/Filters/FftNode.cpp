#include "FftNode.h"

#include <bit>

#include "FilterShaders.h"
#include "gratin/engine/core/Error.h"

namespace gratin::nodes {
namespace {

bool isPowerOfTwo(int n) {
    return n > 0 && (n & (n - 1)) == 0;
}

}  // namespace

std::shared_ptr<NodeHandle> FftNode::makeHandle() {
    NodeTypeInfo info;
    info.id = kTypeId;
    info.version = kVersion;
    info.name = "FFT";
    info.path = "Filter/Frequency/";
    info.description = "Forward or inverse 2D Fourier transform on the GPU.";
    info.help =
        "Each texel holds two complex numbers: (R + iG) and (B + iA). For a real image put it in\n"
        "R (and B) with G = A = 0. The spectrum is in natural order: texel (0, 0) is the zero\n"
        "frequency, texel (u, v) the frequency (u, v) cycles per image (u > W/2 are negative\n"
        "frequencies). 'inverse' transforms back and divides by W x H. Sizes: powers of two.";
    info.inputs = {"signal"};
    info.outputs = {"spectrum"};
    return makeNodeHandle<FftNode>(std::move(info));
}

FftNode::FftNode(const NodeHandle& handle) : PluginNode(handle) {
    parameters().add(Parameter("inverse", ParameterType::Bool).setLabel("Inverse transform"));
}

void FftNode::init() {
    m_program = fullscreenProgram(kFftPassGlsl);
}

void FftNode::apply() {
    const Size size = inputSize(0);
    if (size.empty()) throw Error("input 'signal' is not connected");
    if (!isPowerOfTwo(size.width) || !isPowerOfTwo(size.height))
        throw Error("the FFT needs power-of-two sizes, got " + size.toString());
    const bool inverse = parameterValue("inverse") != 0.0;
    m_ping.ensure(size, 1);
    m_pong.ensure(size, 1);
    m_program.setUniform("signal", 0);
    m_program.setUniform("sign", inverse ? 1.f : -1.f);

    // Every stage reads the previous one's texture; the last writes the output. Radix 4, with
    // one radix-2 stage first where log2(N) is odd.
    struct Stage {
        int axis, radix, ns;
    };
    std::vector<Stage> stages;
    for (int axis = 0; axis < 2; ++axis) {
        const int n = axis == 0 ? size.width : size.height;
        int ns = 1;
        if (std::countr_zero(unsigned(n)) % 2 == 1) {
            stages.push_back({axis, 2, ns});
            ns = 2;
        }
        for (; ns < n; ns *= 4) stages.push_back({axis, 4, ns});
    }
    const gl::Texture2D* source = inputTexture(0);
    if (stages.empty()) {  // 1x1: the transform is the identity
        const gl::RenderTargets& out = outputs(size);
        glCopyImageSubData(source->id(), GL_TEXTURE_2D, 0, 0, 0, 0, out.texture(0)->id(),
                           GL_TEXTURE_2D, 0, 0, 0, 0, 1, 1, 1);
        return;
    }
    for (std::size_t s = 0; s < stages.size(); ++s) {
        const bool last = s + 1 == stages.size();
        const gl::RenderTargets& target = last ? outputs(size) : (s % 2 == 0 ? m_ping : m_pong);
        source->bind(0);
        m_program.setUniform("axis", stages[s].axis);
        m_program.setUniform("radix", stages[s].radix);
        m_program.setUniform("stage", stages[s].ns);
        m_program.setUniform("scale",
                             last && inverse ? 1.f / float(size.width * size.height) : 1.f);
        drawFullscreen(m_program, target);
        source = target.texture(0);
    }
}

void FftNode::clean() {
    m_program = gl::Program(gl::NoCreate);
    m_ping.release();
    m_pong.release();
    PluginNode::clean();
}

}  // namespace gratin::nodes
