#include "gratin/nodes/ImageLoaderNode.h"

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Graph.h"
#include "gratin/engine/core/Text.h"
#include "gratin/engine/gl/GpuTransfer.h"
#include "gratin/engine/io/ImageFile.h"
#include "gratin/readers/ImageReader.h"

namespace gratin::nodes {

std::shared_ptr<NodeHandle> ImageLoaderNode::makeHandle() {
    NodeTypeInfo info;
    info.id = kTypeId;
    info.version = kVersion;
    info.name = "Image file";
    info.path = "Image/";
    info.description = "Loads an EXR, PNG, JPEG or TIFF image.";
    info.help =
        "Reads the file once (again only when the path changes) into an RGBA32F texture of the\n"
        "image's size. EXR: the R, G, B, A channels, HDR values kept. PNG, JPEG and 8/16-bit\n"
        "TIFF: sRGB decoded to linear. Floating-point TIFF (elevations, measurements): values\n"
        "kept as they are. An EXR saved by Gratin from a terrain keeps its georeferencing (see\n"
        "the terrain file node). A relative path is relative to the pipeline file's folder.";
    info.outputs = {"image"};
    return makeNodeHandle<ImageLoaderNode>(std::move(info));
}

ImageLoaderNode::ImageLoaderNode(const NodeHandle& handle) : Node(handle) {
    // file="" is a node whose file is not chosen yet (made in the workbench): it loads, and
    // reports at its first run.
    declareSetting(Setting::file("file", FileKind::Image, readers::imageFileExtensions())
                       .setLabel("File")
                       .setHelp("the image to load")
                       .setRequired()
                       .bindText([this] { return m_file; },
                                 [this](const std::string& path) { setFile(path); }));
}

void ImageLoaderNode::setFile(std::string path) {
    if (path == m_file) return;
    m_file = std::move(path);
    markDirty();
}

std::string ImageLoaderNode::resolvedFile() const {
    return resolvePath(m_file);
}

void ImageLoaderNode::apply() {
    if (m_file.empty()) throw Error("no image file set");
    const std::string path = resolvedFile();
    if (m_texture && path == m_loadedFile) return;
    m_texture = gl::uploadImage(readers::readImageFile(path));
    m_metadata = lowercaseExtension(path) == ".exr" ? readExrMetadata(path) : std::nullopt;
    m_loadedFile = path;
}

void ImageLoaderNode::clean() {
    m_texture = gl::Texture2D(gl::NoCreate);
    m_loadedFile.clear();
}

const gl::Texture2D* ImageLoaderNode::outputTexture(int port) const {
    return port == 0 && m_texture ? &m_texture : nullptr;
}

const RasterMetadata* ImageLoaderNode::outputMetadata(int port) const {
    return port == 0 && m_texture && m_metadata ? &*m_metadata : nullptr;
}

Size ImageLoaderNode::outputSize() const {
    return m_texture ? m_texture.size() : Size{};
}

}  // namespace gratin::nodes
