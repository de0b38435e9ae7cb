#pragma once

#include <memory>
#include <optional>
#include <string>

#include "gratin/engine/core/Node.h"
#include "gratin/engine/gl/Texture.h"

namespace gratin::nodes {

/**
 * @brief Reads an image file (EXR or PNG) once and offers it as an RGBA32F texture. The file is
 *        read again only when its path changes, so evaluation transfers nothing in steady state.
 *        A relative path is resolved against the pipeline file's folder.
 */
class ImageLoaderNode final : public Node {
public:
    static constexpr const char* kTypeId = "gratin.image.load";
    static constexpr int kVersion = 1;
    static std::shared_ptr<NodeHandle> makeHandle();

    explicit ImageLoaderNode(const NodeHandle& handle);

    /** @brief The path as written in the pipeline (maybe relative). */
    const std::string& file() const { return m_file; }
    void setFile(std::string path);
    /** @brief The path actually read: absolute, or relative to the graph's base directory. */
    std::string resolvedFile() const;

    void apply() override;
    void clean() override;
    const gl::Texture2D* outputTexture(int port) const override;
    Size outputSize() const override;
    /** @brief The georeferencing an EXR written by Gratin carries in its header, else none. */
    const RasterMetadata* outputMetadata(int port) const override;

private:
    std::string m_file;
    std::string m_loadedFile;
    std::optional<RasterMetadata> m_metadata;
    gl::Texture2D m_texture{gl::NoCreate};
};

}  // namespace gratin::nodes
