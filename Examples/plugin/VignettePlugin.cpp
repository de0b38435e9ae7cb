// An example plugin: a vignette (darkened borders), with one parameter.
#include <gratin/engine/core/Error.h>
#include <gratin/engine/library/Plugin.h>
#include <gratin/engine/library/PluginNode.h>

namespace {

const char* kVignetteGlsl = R"glsl(#version 450 core
layout(location = 0) out vec4 result;
uniform sampler2D image;
uniform float strength;
in vec2 texcoord;
void main() {
    vec2 d = texcoord - 0.5;
    float falloff = clamp(1.0 - strength * dot(d, d) * 2.0, 0.0, 1.0);
    vec4 c = texture(image, texcoord);
    result = vec4(c.rgb * falloff, c.a);
}
)glsl";

class VignetteNode final : public gratin::PluginNode {
public:
    explicit VignetteNode(const gratin::NodeHandle& handle) : PluginNode(handle) {
        parameters().add(gratin::Parameter("strength", gratin::ParameterType::Float)
                             .setRange(0.0, 4.0)
                             .setLabel("Strength")
                             .setDefault({1.0}));
    }

    void init() override { m_program = fullscreenProgram(kVignetteGlsl); }

    void apply() override {
        const gratin::Size size = inputSize(0);
        if (size.empty()) throw gratin::Error("input 'image' is not connected");
        bindInput(0, 0);
        m_program.setUniform("image", 0);
        m_program.setUniform("strength", float(parameterValue("strength")));
        drawFullscreen(m_program, outputs(size));
    }

    void clean() override {
        m_program = gratin::gl::Program(gratin::gl::NoCreate);
        PluginNode::clean();
    }

private:
    gratin::gl::Program m_program{gratin::gl::NoCreate};
};

void registerNodes(gratin::NodeRegistry& registry) {
    gratin::NodeTypeInfo info;
    info.id = "example.vignette";
    info.version = 1;
    info.name = "Vignette";
    info.path = "Examples/";
    info.description = "Darkens the borders of the image.";
    info.help =
        "Multiplies the colour by 1 - 2 * strength * |texcoord - 0.5|^2, clamped to [0, 1].";
    info.inputs = {"image"};
    info.outputs = {"result"};
    registry.add(gratin::makeNodeHandle<VignetteNode>(info));
}

}  // namespace

GRATIN_PLUGIN("example-vignette", registerNodes)
