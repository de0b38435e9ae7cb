#include "gratin/nodes/ImageInputNode.h"

#include "gratin/engine/core/Error.h"
#include "gratin/engine/gl/GpuTransfer.h"

namespace gratin::nodes {

std::shared_ptr<NodeHandle> ImageInputNode::makeHandle() {
    NodeTypeInfo info;
    info.id = kTypeId;
    info.version = kVersion;
    info.name = "Image input";
    info.path = "Image/";
    info.description = "An image handed in by a program (C++, Python, VTK).";
    info.help =
        "The image a script gives (Pipeline::addImage, gratin.Pipeline.add_image in Python, the\n"
        "input ports of vtkGratinImageFilter), as an RGBA32F texture of its size, uploaded once\n"
        "each time it is given. A saved pipeline keeps this node but not its pixels: a program\n"
        "gives them again after loading.";
    info.outputs = {"image"};
    return makeNodeHandle<ImageInputNode>(std::move(info));
}

ImageInputNode::ImageInputNode(const NodeHandle& handle) : Node(handle) {}

void ImageInputNode::setImage(Image image) {
    if (image.empty() ||
        image.pixels.size() != std::size_t(image.width) * std::size_t(image.height) * 4)
        throw Error("an input image needs width x height x 4 values, got " +
                        std::to_string(image.width) + "x" + std::to_string(image.height) + " and " +
                        std::to_string(image.pixels.size()) + " values",
                    ErrorContext{.node = name()});
    m_image = std::move(image);
    m_uploaded = false;
    markDirty();
}

void ImageInputNode::apply() {
    if (m_image.empty())
        throw Error(
            "no image given: a program hands it in (images are not saved with the "
            "pipeline)");
    if (m_uploaded && m_texture) return;
    gl::replaceImage(m_texture, m_image);
    m_uploaded = true;
}

void ImageInputNode::clean() {
    m_texture = gl::Texture2D(gl::NoCreate);
    m_uploaded = false;
}

const gl::Texture2D* ImageInputNode::outputTexture(int port) const {
    return port == 0 && m_texture ? &m_texture : nullptr;
}

Size ImageInputNode::outputSize() const {
    return m_texture ? m_texture.size() : Size{};
}

}  // namespace gratin::nodes
