#include "gratin/nodes/TransferFunctionNode.h"

#include <algorithm>

#include "NodeShaders.h"
#include "gratin/engine/core/Error.h"

namespace gratin::nodes {

std::shared_ptr<NodeHandle> TransferFunctionNode::makeHandle() {
    NodeTypeInfo info;
    info.id = kTypeId;
    info.version = kVersion;
    info.name = "Transfer function";
    info.path = "Volume/";
    info.description = "A colour and opacity ramp for volumes, as a resolution x 1 image.";
    info.help =
        "Draws a piecewise-linear ramp of colour (linear RGB) and opacity (per voxel spacing)\n"
        "into a resolution x 1 image: texel i holds the ramp at i / (resolution - 1). Connect\n"
        "it to a volume node's 'transfer' input, which reads it with transferAt(transfer, v).\n"
        "Presets: grey, viridis (matplotlib's, 5 stops), ct-skin-bone (for CT, placed for the\n"
        "'headsq' head); 'custom' uses the points setting: 'position r g b a; ...', positions\n"
        "ascending in [0, 1]. The window parameter puts the ramp's [0, 1] at [window.x,\n"
        "window.y] of the volume's normalized values (keyframe it to sweep the ramp); opacity\n"
        "scales every opacity.";
    info.outputs = {"transfer"};
    return makeNodeHandle<TransferFunctionNode>(std::move(info));
}

TransferFunctionNode::TransferFunctionNode(const NodeHandle& handle)
    : PluginNode(handle), m_points(transferPreset("grey")) {
    std::vector<std::string> presets = transferPresetNames();
    presets.push_back("custom");
    declareSetting(
        Setting::enumeration("preset", presets)
            .setLabel("Preset")
            .setHelp("the ramp's points, or 'custom' for the points below")
            .bindText([this] { return m_preset; }, [this](const std::string& p) { setPreset(p); }));
    declareSetting(Setting::text("points")
                       .setLabel("Points")
                       .setHelp("'position r g b a; ...' (used when the preset is 'custom')")
                       .bindText([this] { return formatTransferPoints(m_points); },
                                 [this](const std::string& t) { setPointsText(t); }));
    declareSetting(
        Setting::integer("resolution", 2, 4096)
            .setLabel("Resolution")
            .setHelp("texels of the ramp")
            .bindInteger([this] { return m_resolution; }, [this](int n) { setResolution(n); }));
    parameters().add(Parameter("window", ParameterType::Vec2)
                         .setLabel("Window")
                         .setRange(0.0, 1.0)
                         .setDefault({0.0, 1.0}));
    parameters().add(Parameter("opacity", ParameterType::Float)
                         .setLabel("Opacity")
                         .setRange(0.0, 4.0)
                         .setDefault({1.0}));
}

const std::vector<TransferPoint>& TransferFunctionNode::points() const {
    return m_preset == "custom" ? m_points : transferPreset(m_preset);
}

void TransferFunctionNode::setPreset(const std::string& preset) {
    if (preset != "custom") transferPreset(preset);  // throws for an unknown name
    if (preset == m_preset) return;
    m_preset = preset;
    markDirty();
}

void TransferFunctionNode::setPointsText(const std::string& text) {
    std::vector<TransferPoint> points = parseTransferPoints(text);
    if (int(points.size()) > kMaxPoints)
        throw Error("a transfer function has at most " + std::to_string(kMaxPoints) +
                    " points, not " + std::to_string(points.size()));
    if (points == m_points) return;
    m_points = std::move(points);
    markDirty();
}

void TransferFunctionNode::setResolution(int texels) {
    if (texels < 2 || texels > 4096)
        throw Error("a transfer function has 2 to 4096 texels, not " + std::to_string(texels));
    if (texels == m_resolution) return;
    m_resolution = texels;
    markDirty();
}

void TransferFunctionNode::init() {
    m_program = fullscreenProgram(kTransferFunctionGlsl);
}

void TransferFunctionNode::apply() {
    const std::vector<TransferPoint>& ramp = points();
    std::vector<float> positions;
    std::vector<float> colors;
    for (const TransferPoint& p : ramp) {
        positions.push_back(p.position);
        colors.insert(colors.end(), {p.color.r, p.color.g, p.color.b, p.color.a});
    }
    m_program.setUniform("count", int(ramp.size()));
    m_program.setUniformFloatArray("positions", positions.data(), int(positions.size()));
    m_program.setUniformVec4Array("colors", colors.data(), int(ramp.size()));
    m_program.setUniform("window", glm::vec2(float(parameterValue("window", 0)),
                                             float(parameterValue("window", 1))));
    m_program.setUniform("opacity", float(parameterValue("opacity")));
    m_program.setUniform("width", float(m_resolution));
    drawFullscreen(m_program, outputs(Size{m_resolution, 1}));
}

void TransferFunctionNode::clean() {
    m_program = gl::Program(gl::NoCreate);
    PluginNode::clean();
}

}  // namespace gratin::nodes
