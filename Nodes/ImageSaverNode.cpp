#include "gratin/nodes/ImageSaverNode.h"

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Graph.h"
#include "gratin/engine/core/Text.h"
#include "gratin/engine/gl/GpuTransfer.h"
#include "gratin/engine/io/ImageFile.h"

namespace gratin::nodes {

std::unique_ptr<NodeHandle> ImageSaverNode::makeHandle() {
    NodeTypeInfo info;
    info.id = kTypeId;
    info.version = kVersion;
    info.name = "Save image";
    info.path = "Image/";
    info.description = "Writes its input to an EXR or PNG file, and passes it on.";
    info.help =
        "Each run writes the input: .exr as 32-bit float RGBA, .png as 8-bit sRGB (clamped).\n"
        "A run of '#' in the path becomes the frame number (out-####.png), so rendering frames\n"
        "writes a sequence. A relative path is relative to the pipeline file's folder. The output\n"
        "is the input itself, so the saver can sit in the middle of a pipeline.";
    info.inputs = {"image"};
    info.outputs = {"image"};
    return makeNodeHandle<ImageSaverNode>(std::move(info));
}

ImageSaverNode::ImageSaverNode(const NodeHandle& handle) : Node(handle) {
    // file="" is a node whose file is not chosen yet (made in the workbench): it loads, and
    // reports at its first run.
    declareSetting(
        Setting::file("file", FileKind::Image, writableImageExtensions(), FileMode::Write)
            .setLabel("File")
            .setHelp("where to save; a run of '#' becomes the frame number")
            .setRequired()
            .bindText([this] { return m_file; },
                      [this](const std::string& path) { setFile(path); }));
}

void ImageSaverNode::setFile(std::string path) {
    if (path == m_file) return;
    m_file = std::move(path);
    markDirty();
}

std::string ImageSaverNode::resolvedFile(int frame) const {
    return resolvePath(m_file.find('#') == std::string::npos ? m_file : framePath(m_file, frame));
}

void ImageSaverNode::apply() {
    if (m_file.empty()) throw Error("no file to save to");
    const gl::Texture2D* input = inputTexture(0);
    if (!input) throw Error("input 'image' is not connected");
    const std::string path = resolvedFile(graph() ? graph()->frame() : 0);
    writeImage(path, gl::readbackImage(*input));
    m_lastWritten = path;
}

const gl::Texture2D* ImageSaverNode::outputTexture(int port) const {
    return port == 0 ? inputTexture(0) : nullptr;
}

Size ImageSaverNode::outputSize() const {
    return gl::Texture2D::sizeOf(outputTexture(0));
}

}  // namespace gratin::nodes
