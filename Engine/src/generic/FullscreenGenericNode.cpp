#include "gratin/engine/generic/FullscreenGenericNode.h"

#include "gratin/engine/generic/ShaderHeader.h"

namespace gratin {

FullscreenGenericNode::FullscreenGenericNode(const NodeHandle& handle) : GenericNode(handle) {}

std::vector<gl::ShaderStage> FullscreenGenericNode::editableStages() const {
    return {gl::ShaderStage::Fragment};
}

std::string FullscreenGenericNode::header(gl::ShaderStage stage) const {
    if (stage != gl::ShaderStage::Fragment) return {};
    return imageFragmentHeader(
        {glslVersion(), inputNames(), outputNames(), &parameters(), kindDeclarations()});
}

std::string FullscreenGenericNode::defaultSource(gl::ShaderStage stage) const {
    return stage == gl::ShaderStage::Fragment ? defaultImageBody(inputNames(), outputNames()) : "";
}

std::vector<gl::ShaderSource> FullscreenGenericNode::programSources() const {
    return {{gl::ShaderStage::Vertex, gl::FullscreenTriangle::vertexShader(glslVersion())},
            {gl::ShaderStage::Fragment,
             header(gl::ShaderStage::Fragment) + source(gl::ShaderStage::Fragment)}};
}

void FullscreenGenericNode::init() {
    m_triangle = std::make_unique<gl::FullscreenTriangle>();
}

void FullscreenGenericNode::clean() {
    m_triangle.reset();
    GenericNode::clean();
}

void FullscreenGenericNode::drawPass(const gl::Program& program,
                                     const gl::Framebuffer& target) const {
    target.bindForDrawing();
    glDisable(GL_DEPTH_TEST);
    gl::applyBlend(renderSettings().blend);
    program.use();
    bindInputsAndParameters(program);
    m_triangle->draw();
    glDisable(GL_BLEND);
}

const RasterMetadata* FullscreenGenericNode::outputMetadata(int) const {
    const int port = firstConnectedInput();
    const RasterMetadata* input = port >= 0 ? inputMetadata(port) : nullptr;
    if (!input) return nullptr;
    m_derived =
        derivedRaster(*input, gl::Texture2D::sizeOf(inputTexture(port)), resolveOutputSize());
    return &m_derived;
}

}  // namespace gratin
