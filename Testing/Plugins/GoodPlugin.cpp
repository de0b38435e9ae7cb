// A test plugin: two versions of one node type, installed side by side.
#include "gratin/engine/core/Graph.h"
#include "gratin/engine/library/Plugin.h"
#include "gratin/engine/library/PluginNode.h"

namespace {

/** Fills its output with the parameter 'value' (a different default per version). */
class ConstantNode final : public gratin::PluginNode {
public:
    explicit ConstantNode(const gratin::NodeHandle& handle) : PluginNode(handle) {
        parameters().add(gratin::Parameter("value", gratin::ParameterType::Float)
                             .setDefault({double(handle.info().version)}));
    }
    void init() override {
        m_program = fullscreenProgram(
            "#version 450 core\nlayout(location = 0) out vec4 o;\nuniform float value;\n"
            "void main() { o = vec4(value); }\n");
    }
    void apply() override {
        m_program.setUniform("value", float(parameterValue("value")));
        drawFullscreen(m_program,
                       outputs(graph() ? graph()->defaultOutputSize() : gratin::Size{1, 1}));
    }
    void clean() override {
        m_program = gratin::gl::Program(gratin::gl::NoCreate);
        PluginNode::clean();
    }

private:
    gratin::gl::Program m_program{gratin::gl::NoCreate};
};

void registerNodes(gratin::NodeRegistry& registry) {
    for (int version : {1, 2}) {
        gratin::NodeTypeInfo info;
        info.id = "test.constant";
        info.version = version;
        info.name = "Constant";
        info.path = "Test/";
        info.outputs = {"value"};
        registry.add(gratin::makeNodeHandle<ConstantNode>(info));
    }
}

}  // namespace

GRATIN_PLUGIN("test-good", registerNodes)
