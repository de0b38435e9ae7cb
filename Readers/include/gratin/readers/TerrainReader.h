#pragma once

#include <optional>
#include <string>
#include <vector>

#include "gratin/engine/core/Image.h"
#include "gratin/engine/core/RasterMetadata.h"
#include "gratin/engine/core/Size.h"

namespace gratin::readers {

/** @brief How to read a terrain raster. */
struct TerrainOptions {
    /** @brief Keep one pixel in @p decimation along each axis (GDAL averages the others). */
    int decimation = 1;
    /** @brief Largest texture side the GPU takes (GL_MAX_TEXTURE_SIZE). */
    int maxTextureSize = kMaxTextureSize;
    /** @brief Everything but the pixels (no elevation image, no nodata count, a range GDAL
     *         samples): what a description needs, at little more than the cost of opening. */
    bool headerOnly = false;
};

/** @brief A digital elevation model read from a file. */
struct Terrain {
    /** @brief R = G = B = elevation in the file's unit, A = 1 where valid, 0 on nodata (whose
     *         R, G, B are 0). Row 0 is the northern (top) row: a south-up file is mirrored. */
    Image elevation;
    RasterMetadata metadata;
    std::string driver;                 ///< GDAL's driver ("GTiff/GeoTIFF")
    bool rangeSampled = false;          ///< headerOnly: the range is GDAL's sample of the file
    std::string sampleType;             ///< the band's type in the file ("Int16", "Float32")
    Size fileSize;                      ///< pixels in the file, before decimation
    std::optional<double> nodata;       ///< the band's nodata value, when it has one
    std::size_t validCount = 0;         ///< pixels that are not nodata
    std::vector<std::string> warnings;  ///< what the user should know (no georeferencing ...)
};

/**
 * @brief Reads band 1 of any raster GDAL opens (GeoTIFF, USGS ASCII DEM, SRTM .hgt, ESRI ASCII
 *        grid ...), with its georeferencing: geotransform, CRS as WKT, and the cell size in
 *        metres (for a geographic CRS, degrees converted on the CRS's ellipsoid at the raster's
 *        centre latitude). The band's scale and offset are applied; a unit of feet gives a
 *        z-factor of 0.3048. A raster without georeferencing reads with unit cells and a warning.
 * @throws Error naming the file for a missing, truncated or corrupt file, a raster whose every
 *         pixel is nodata, or one larger than the texture limit at the given decimation (the
 *         message gives the limit and the smallest decimation that fits).
 */
Terrain readTerrainFile(const std::string& path, const TerrainOptions& options = {});

/** @brief A few lines for a user: driver, size, CRS, origin, cell size, value range, nodata. */
std::string describeTerrain(const Terrain& terrain);

/** @brief Common DEM extensions (for file dialogs); GDAL opens more, whatever the name. */
const std::vector<std::string>& terrainFileExtensions();

}  // namespace gratin::readers
