#include "gratin/engine/generic/GenericImageNode.h"

namespace gratin {

std::shared_ptr<NodeHandle> GenericImageNode::makeHandle() {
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

GenericImageNode::GenericImageNode(const NodeHandle& handle) : FullscreenGenericNode(handle) {
    setSource(gl::ShaderStage::Fragment, defaultSource(gl::ShaderStage::Fragment));
}

void GenericImageNode::apply() {
    ensureOutputs(resolveOutputSize());
    // A blending node draws over its clear colour; otherwise every pixel is written anyway.
    prepareTargets(targets(), renderSettings().blend != Blend::None);
    const gl::Program* program = ensureProgram();
    if (!program) {
        clearOutputs();
        return;
    }
    drawPass(*program, framebuffer());
}

}  // namespace gratin
