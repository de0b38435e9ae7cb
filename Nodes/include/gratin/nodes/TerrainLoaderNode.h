#pragma once

#include <memory>
#include <string>

#include "gratin/engine/core/Node.h"
#include "gratin/engine/gl/Texture.h"

namespace gratin::nodes {

/**
 * @brief Reads a digital elevation model through GDAL (GeoTIFF, USGS DEM, SRTM, ESRI ASCII grid
 *        ...) into a texture: R = G = B = elevation, A = 1 where valid and 0 on nodata. Its
 *        georeferencing and value range travel on as the output's RasterMetadata, so every
 *        node downstream keeps them and its shader gets them as uniforms. Read again only when
 *        the file or the decimation changes.
 */
class TerrainLoaderNode final : public Node {
public:
    static constexpr const char* kTypeId = "gratin.terrain.load";
    static constexpr int kVersion = 1;
    static std::shared_ptr<NodeHandle> makeHandle();

    explicit TerrainLoaderNode(const NodeHandle& handle);

    const std::string& file() const { return m_file; }
    void setFile(std::string path);
    int decimation() const { return m_decimation; }
    void setDecimation(int factor);

    void apply() override;
    void clean() override;
    const gl::Texture2D* outputTexture(int port) const override;
    Size outputSize() const override;
    const RasterMetadata* outputMetadata(int port) const override;
    /** @brief The file's driver, size, CRS, cell size and elevation range (reads the file
     *         when it was not read yet; the error when it cannot be read). */
    std::string summary() const override;

private:
    /** @brief What a read depends on: the resolved path and the decimation. */
    std::string readKey() const;

    std::string m_file;
    int m_decimation = 1;
    std::string m_loaded;  ///< resolved path + decimation of the texture
    gl::Texture2D m_texture{gl::NoCreate};
    RasterMetadata m_metadata;
    mutable std::string m_summary;  ///< describeTerrain() of m_summaryOf
    mutable std::string m_summaryOf;
};

}  // namespace gratin::nodes
