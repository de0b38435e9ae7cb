#include "gratin/engine/GenericImageNode.h"

#include "gratin/engine/ShaderHeader.h"

namespace gratin {

std::unique_ptr<NodeHandle> GenericImageNode::makeHandle() {
    NodeTypeInfo info;
    info.id = kTypeId;
    info.version = kVersion;
    info.name = "Image";
    info.path = "Generic/";
    info.description = "A fragment shader of yours, drawn over the whole output image.";
    info.help =
        "Write the body of a fragment shader. The header is generated from the node's settings:\n"
        "one `uniform sampler2D` per input, one `layout(location = i) out vec4` per output,\n"
        "one uniform per parameter, and `in vec2 texcoord` (0..1 over the output).\n"
        "The output size is the first input's, or the pipeline's default size without input.";
    info.inputs = {"image"};
    info.outputs = {"result"};
    return makeNodeHandle<GenericImageNode>(std::move(info));
}

GenericImageNode::GenericImageNode(const NodeHandle& handle) : GenericNode(handle) {
    setSource(gl::ShaderStage::Fragment, defaultSource(gl::ShaderStage::Fragment));
}

std::string GenericImageNode::defaultSource(gl::ShaderStage stage) const {
    return stage == gl::ShaderStage::Fragment ? defaultImageBody(inputNames(), outputNames()) : "";
}

std::vector<gl::ShaderStage> GenericImageNode::editableStages() const {
    return {gl::ShaderStage::Fragment};
}

std::string GenericImageNode::header(gl::ShaderStage stage) const {
    if (stage != gl::ShaderStage::Fragment) return {};
    return imageFragmentHeader({glslVersion(), inputNames(), outputNames(), &parameters()});
}

std::vector<gl::ShaderSource> GenericImageNode::programSources() const {
    return {{gl::ShaderStage::Vertex, gl::FullscreenTriangle::vertexShader(glslVersion())},
            {gl::ShaderStage::Fragment,
             header(gl::ShaderStage::Fragment) + source(gl::ShaderStage::Fragment)}};
}

void GenericImageNode::init() {
    m_triangle = std::make_unique<gl::FullscreenTriangle>();
}

void GenericImageNode::clean() {
    m_triangle.reset();
    GenericNode::clean();
}

void GenericImageNode::apply() {
    ensureOutputs(resolveOutputSize());
    const gl::Program* program = ensureProgram();
    if (!program) {
        clearOutputs();
        return;
    }
    framebuffer().bindForDrawing();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    program->use();
    bindInputsAndParameters(*program);
    m_triangle->draw();
}

}  // namespace gratin
