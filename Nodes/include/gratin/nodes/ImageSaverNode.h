#pragma once

#include <map>
#include <memory>
#include <string>

#include "gratin/engine/core/Node.h"
#include "gratin/readers/GeoTiffWriter.h"

namespace gratin::nodes {

/**
 * @brief Writes its input to an image file (EXR 32-bit float, PNG 8-bit sRGB, or GeoTIFF, by
 *        extension; EXR and GeoTIFF keep the input's georeferencing) each time it runs, and passes
 * the input on unchanged (no copy). A '#' run in the path is the frame number, so an animation
 * writes one file per frame. This is the one node that reads a texture back during evaluation, by
 * design.
 */
class ImageSaverNode final : public Node {
public:
    static constexpr const char* kTypeId = "gratin.image.save";
    static constexpr int kVersion = 1;
    static std::shared_ptr<NodeHandle> makeHandle();

    explicit ImageSaverNode(const NodeHandle& handle);

    const std::string& file() const { return m_file; }
    void setFile(std::string path);
    readers::TiffSamples tiffSamples() const { return m_tiffSamples; }
    void setTiffSamples(readers::TiffSamples samples);
    /** @brief The path written at @p frame: absolute, or relative to the pipeline's folder. */
    std::string resolvedFile(int frame) const;
    /** @brief The file written by the last run, "" before. */
    const std::string& lastWritten() const { return m_lastWritten; }

    /** @brief A '#' in the path makes a file per frame: every frame change must write. */
    bool readsTime() const override { return m_file.find('#') != std::string::npos; }
    void apply() override;
    const gl::Texture2D* outputTexture(int port) const override;
    Size outputSize() const override;

private:
    std::string m_file;
    readers::TiffSamples m_tiffSamples = readers::TiffSamples::Float32;
    std::string m_lastWritten;
    std::map<std::string, std::string> m_inputHashes;  // the provenance's, across frames
};

}  // namespace gratin::nodes
