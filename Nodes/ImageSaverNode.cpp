#include "gratin/nodes/ImageSaverNode.h"

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Graph.h"
#include "gratin/engine/core/Text.h"
#include "gratin/engine/gl/GpuTransfer.h"
#include "gratin/engine/io/WriteAccess.h"
#include "gratin/nodes/OutputFile.h"
#include "gratin/nodes/Provenance.h"

namespace gratin::nodes {

std::shared_ptr<NodeHandle> ImageSaverNode::makeHandle() {
    NodeTypeInfo info;
    info.id = kTypeId;
    info.version = kVersion;
    info.name = "Save image";
    info.path = "Image/";
    info.description = "Writes its input to an EXR, PNG or GeoTIFF file, and passes it on.";
    info.help =
        "Each run writes the input: .exr as 32-bit float RGBA, .png as 8-bit sRGB (clamped),\n"
        ".tif as a GeoTIFF: 'tiff' float32 is data (one band: R; nodata -9999 where A = 0),\n"
        "uint8 is colour (RGBA, sRGB like PNG, transparent on nodata), uint8-gray one byte band\n"
        "(R, sRGB; nodata 0) as gdaldem hillshade writes. EXR and GeoTIFF carry\n"
        "the input's georeferencing (from a terrain file upstream), so GIS tools place them.\n"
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
    declareSetting(Setting::file("file", FileKind::Image, outputFileExtensions(), FileMode::Write)
                       .setLabel("File")
                       .setHelp("where to save; a run of '#' becomes the frame number")
                       .setRequired()
                       .bindText([this] { return m_file; },
                                 [this](const std::string& path) { setFile(path); }));
    declareSetting(
        Setting::enumeration("tiff", {readers::kTiffSampleNames.names.begin(),
                                      readers::kTiffSampleNames.names.end()})
            .setLabel("TIFF samples")
            .setHelp("float32: data, one band; uint8: colour, RGBA (GeoTIFF only)")
            .bindText([this] { return std::string(readers::kTiffSampleNames(m_tiffSamples)); },
                      [this](const std::string& text) {
                          setTiffSamples(*readers::kTiffSampleNames.parse(text));
                      }));
}

void ImageSaverNode::setTiffSamples(readers::TiffSamples samples) {
    if (samples == m_tiffSamples) return;
    m_tiffSamples = samples;
    markDirty();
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
    checkWriteAllowed(*this, path);
    // PNG and EXR carry how to make the image again (Provenance.h); a GeoTIFF does not.
    const ImageText provenance =
        holdsProvenance(path) ? provenanceOfSaver(*this, &m_inputHashes).toText() : ImageText{};
    writeOutputFile(path, {ImageLayer{"", gl::readbackImage(*input)}}, inputMetadata(0),
                    m_tiffSamples, provenance);
    m_lastWritten = path;
}

const gl::Texture2D* ImageSaverNode::outputTexture(int port) const {
    return port == 0 ? inputTexture(0) : nullptr;
}

Size ImageSaverNode::outputSize() const {
    return gl::Texture2D::sizeOf(outputTexture(0));
}

}  // namespace gratin::nodes
