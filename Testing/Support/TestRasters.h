#pragma once

#include <gdal.h>

#include <functional>
#include <string>
#include <vector>

namespace gratin::testing {

/** @brief What a test raster says about itself (GDAL's terms). */
struct TestRaster {
    int width = 0, height = 0;
    std::vector<float> values;          ///< rows in file order (row 0 first)
    const double* transform = nullptr;  ///< the geotransform, none when nullptr
    int epsg = 0;                       ///< the CRS, none when 0
    const char* unit = nullptr;         ///< the band's unit ("ft"), none when nullptr
    const double* nodata = nullptr;     ///< the band's nodata value, none when nullptr
};

/** @brief Writes @p raster as a Float32 GeoTIFF with GDAL, as a user's tool would; false when
 *         GDAL fails. */
bool writeTestRaster(const std::string& path, const TestRaster& raster);

/** @brief @p width x @p height values of @p f(x, y), x east and y north in metres of the cell
 *         centres from the raster's south-west corner, rows north first. */
std::vector<float> sampleField(int width, int height, double cellX, double cellY,
                               const std::function<double(double, double)>& f);

/** @brief `gdaldem MODE` of @p source (hillshade, slope, aspect …) with @p args, computed by
 *         GDAL's own GDALDEMProcessing into an in-memory dataset (close it with GDALClose);
 *         nullptr when GDAL fails. */
GDALDatasetH runGdaldem(GDALDatasetH source, const std::string& mode,
                        std::vector<std::string> args);

}  // namespace gratin::testing
