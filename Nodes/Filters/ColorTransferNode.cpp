#include "ColorTransferNode.h"

#include "FilterShaders.h"
#include "gratin/engine/core/Error.h"

namespace gratin::nodes {

std::shared_ptr<NodeHandle> ColorTransferNode::makeHandle() {
    NodeTypeInfo info;
    info.id = kTypeId;
    info.version = kVersion;
    info.name = "Colour transfer";
    info.path = "Filter/Colour/";
    info.description = "Gives the image the palette's colour mean and spread (Reinhard et al.).";
    info.help =
        "Each channel of 'image' is shifted and scaled so that its mean and standard deviation\n"
        "become those of 'palette' (any size). 'space': rgb (linear RGB channels) or lab\n"
        "(Reinhard's decorrelated l-alpha-beta, the original method). 'amount' blends with the\n"
        "input (0 = unchanged). The output has the image's size.";
    info.inputs = {"image", "palette"};
    info.outputs = {"result"};
    return makeNodeHandle<ColorTransferNode>(std::move(info));
}

ColorTransferNode::ColorTransferNode(const NodeHandle& handle) : PluginNode(handle) {
    parameters().add(
        Parameter("space", ParameterType::Enum).setEnumItems({"rgb", "lab"}).setDefault({1}));
    parameters().add(Parameter("amount", ParameterType::Float).setRange(0, 1).setDefault({1.0}));
}

void ColorTransferNode::init() {
    // Both shaders share the colour space code; #version must stay the first line.
    const std::string version = "#version 450 core\n";
    m_statistics = fullscreenProgram(version + kLabSpaceGlsl + kColorStatisticsGlsl);
    m_transfer = fullscreenProgram(version + kLabSpaceGlsl + kColorTransferGlsl);
}

const gl::RenderTargets& ColorTransferNode::reduce(int port, std::vector<gl::RenderTargets>& steps,
                                                   bool lab) {
    Size size = inputSize(port);
    std::size_t count = 0;
    do {
        size = {(size.width + 3) / 4, (size.height + 3) / 4};
        if (steps.size() <= count) steps.emplace_back();
        steps[count++].ensure(size, 2);
    } while (size.width > 1 || size.height > 1);
    steps.resize(count);
    m_statistics.setUniform("values", 0);
    m_statistics.setUniform("squares", 1);
    m_statistics.setUniform("lab", int(lab));
    for (std::size_t i = 0; i < steps.size(); ++i) {
        if (i == 0) {
            bindInput(port, 0);
        } else {
            steps[i - 1].texture(0)->bind(0);
            steps[i - 1].texture(1)->bind(1);
        }
        m_statistics.setUniform("firstStep", int(i == 0));
        drawFullscreen(m_statistics, steps[i]);
    }
    return steps.back();
}

void ColorTransferNode::apply() {
    const Size size = inputSize(0);
    if (size.empty()) throw Error("input 'image' is not connected");
    if (inputSize(1).empty()) throw Error("input 'palette' is not connected");
    const bool lab = parameterValue("space") == 1.0;
    const gl::RenderTargets& image = reduce(0, m_imageSteps, lab);
    const gl::RenderTargets& palette = reduce(1, m_paletteSteps, lab);
    bindInput(0, 0);
    image.texture(0)->bind(1);
    image.texture(1)->bind(2);
    palette.texture(0)->bind(3);
    palette.texture(1)->bind(4);
    m_transfer.setUniform("image", 0);
    m_transfer.setUniform("imageSum", 1);
    m_transfer.setUniform("imageSquares", 2);
    m_transfer.setUniform("paletteSum", 3);
    m_transfer.setUniform("paletteSquares", 4);
    m_transfer.setUniform("lab", int(lab));
    m_transfer.setUniform("amount", float(parameterValue("amount")));
    drawFullscreen(m_transfer, outputs(size));
}

void ColorTransferNode::clean() {
    m_statistics = gl::Program(gl::NoCreate);
    m_transfer = gl::Program(gl::NoCreate);
    m_imageSteps.clear();
    m_paletteSteps.clear();
    PluginNode::clean();
}

}  // namespace gratin::nodes
