#pragma once

#include <array>
#include <glm/vec2.hpp>
#include <string>

#include "gratin/engine/core/Size.h"

namespace gratin {

/**
 * @brief What a data raster (a DEM, a measurement) says about its pixels: where they are on the
 *        Earth and what its values mean. It travels with the data along the edges (see
 *        Node::outputMetadata()), so a shaded result keeps its input's georeferencing, and every
 *        generic node's shader gets it as uniforms (`<input>_cellSize`, `_zFactor`, `_range`).
 *
 * Plain images have none (nullptr), which shaders see as a unit cell and a [0, 1] range.
 */
struct RasterMetadata {
    /** @brief GDAL's affine transform of the top-left pixel corner: x = t[0] + col t[1] + row
     *         t[2], y = t[3] + col t[4] + row t[5], in the CRS's units. */
    std::array<double, 6> geoTransform{0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
    std::string crsWkt;  ///< the coordinate reference system as WKT, "" when unknown
    /** @brief Size of one pixel on the ground in metres (x east, y north), converted from
     *         degrees at the raster's latitude for a geographic CRS; 1 when not georeferenced. */
    glm::dvec2 cellSizeMetres{1.0, 1.0};
    double zFactor = 1.0;   ///< values' unit in metres (0.3048 for elevations in feet)
    double minValue = 0.0;  ///< smallest valid value (nodata excluded)
    double maxValue = 1.0;  ///< largest valid value
    std::string valueUnit;  ///< the values' unit as the file names it ("m", "ft"), maybe ""

    bool georeferenced() const { return !crsWkt.empty(); }
    bool operator==(const RasterMetadata&) const = default;
};

/** @brief The same data over the same ground at another resolution: the geotransform and cell
 *         size rescaled from @p from to @p to pixels (nothing changes for equal or empty sizes). */
RasterMetadata resampled(const RasterMetadata& data, Size from, Size to);

/**
 * @brief The metadata of a new raster computed from one with @p data over the same ground
 *        (a hillshade of a DEM): the same place and CRS, the geotransform and cell size
 *        rescaled from @p from to @p to pixels, and new values of unknown unit (z-factor 1,
 *        range [0, 1], no unit).
 */
RasterMetadata derivedRaster(const RasterMetadata& data, Size from, Size to);

}  // namespace gratin
