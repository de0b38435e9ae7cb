#include "gratin/nodes/TerrainLoaderNode.h"

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Log.h"
#include "gratin/engine/gl/GpuTransfer.h"
#include "gratin/readers/TerrainReader.h"

namespace gratin::nodes {

std::shared_ptr<NodeHandle> TerrainLoaderNode::makeHandle() {
    NodeTypeInfo info;
    info.id = kTypeId;
    info.version = kVersion;
    info.name = "Terrain file";
    info.path = "Terrain/";
    info.description = "Loads a digital elevation model (GeoTIFF, USGS DEM, SRTM, ASCII grid).";
    info.help =
        "Reads band 1 of any raster GDAL opens into a texture: R = G = B = elevation in the "
        "file's\n"
        "unit, A = 1 where valid, 0 on nodata. The georeferencing travels with the data to every\n"
        "node downstream (and to GeoTIFF and EXR files saved from them): geotransform, CRS, the\n"
        "cell size in metres (converted from degrees at the raster's latitude for a geographic\n"
        "CRS) and the range of valid elevations. A shader reading input X gets them as the\n"
        "uniforms X_cellSize (vec2, metres), X_zFactor (elevation unit in metres: 0.3048 for\n"
        "feet) and X_range (vec2, min and max elevation). A raster without georeferencing loads\n"
        "with unit cells and a warning. 'decimation' keeps one pixel in N (GDAL averages the\n"
        "others), for rasters larger than the GPU's texture limit.";
    info.outputs = {"elevation"};
    return makeNodeHandle<TerrainLoaderNode>(std::move(info));
}

TerrainLoaderNode::TerrainLoaderNode(const NodeHandle& handle) : Node(handle) {
    declareSetting(Setting::file("file", FileKind::Terrain, readers::terrainFileExtensions())
                       .setLabel("File")
                       .setHelp("the elevation raster; any format GDAL reads")
                       .setRequired()
                       .bindText([this] { return m_file; },
                                 [this](const std::string& path) { setFile(path); }));
    declareSetting(Setting::integer("decimation", 1, 64)
                       .setLabel("Decimation")
                       .setHelp("keep one pixel in N along each axis (GDAL averages the others)")
                       .bindInteger([this] { return m_decimation; },
                                    [this](int factor) { setDecimation(factor); }));
}

void TerrainLoaderNode::setFile(std::string path) {
    if (path == m_file) return;
    m_file = std::move(path);
    markDirty();
}

void TerrainLoaderNode::setDecimation(int factor) {
    if (factor < 1) throw Error("decimation must be at least 1");
    if (factor == m_decimation) return;
    m_decimation = factor;
    markDirty();
}

std::string TerrainLoaderNode::readKey() const {
    return resolvePath(m_file) + "|" + std::to_string(m_decimation);
}

void TerrainLoaderNode::apply() {
    if (m_file.empty()) throw Error("no terrain file set");
    const std::string path = resolvePath(m_file);
    const std::string key = readKey();
    if (m_texture && key == m_loaded) return;
    readers::Terrain terrain = readers::readTerrainFile(
        path, {.decimation = m_decimation, .maxTextureSize = gl::maxTextureSize()});
    for (const std::string& warning : terrain.warnings) logWarning(path + ": " + warning);
    m_texture = gl::uploadImage(terrain.elevation);
    m_summary = readers::describeTerrain(terrain);
    m_metadata = std::move(terrain.metadata);
    m_summaryOf = m_loaded = key;
}

void TerrainLoaderNode::clean() {
    m_texture = gl::Texture2D(gl::NoCreate);
    m_loaded.clear();
}

const gl::Texture2D* TerrainLoaderNode::outputTexture(int port) const {
    return port == 0 && m_texture ? &m_texture : nullptr;
}

Size TerrainLoaderNode::outputSize() const {
    return m_texture ? m_texture.size() : Size{};
}

const RasterMetadata* TerrainLoaderNode::outputMetadata(int port) const {
    return port == 0 && m_texture ? &m_metadata : nullptr;
}

std::string TerrainLoaderNode::summary() const {
    if (m_file.empty()) return {};
    const std::string key = readKey();
    if (key != m_summaryOf) {
        // The header only: a description must not decode a large raster on the GUI thread (the
        // first run gives the whole of it).
        try {
            m_summary = readers::describeTerrain(readers::readTerrainFile(
                resolvePath(m_file), {.decimation = m_decimation, .headerOnly = true}));
        } catch (const std::exception& e) {
            m_summary = e.what();
        }
        m_summaryOf = key;
    }
    return m_summary;
}

}  // namespace gratin::nodes
