#pragma once

#include <string>

#include "gratin/engine/core/EnumNames.h"
#include "gratin/engine/core/Image.h"
#include "gratin/engine/core/RasterMetadata.h"

namespace gratin::readers {

/** @brief What a GeoTIFF stores. */
enum class TiffSamples {
    Float32,    ///< data: one float band (R), nodata -9999 where alpha is 0 (slopes, elevations)
    UInt8,      ///< colour: RGBA bytes, sRGB-encoded like PNG, alpha band transparent on nodata
    UInt8Gray,  ///< grey: one byte band (R, sRGB-encoded), nodata 0 where alpha is 0 (valid
                ///< pixels are 1 to 255), as gdaldem hillshade writes
};
inline constexpr auto kTiffSampleNames = enumNames<TiffSamples>("float32", "uint8", "uint8-gray");

/** @brief The nodata value of Float32 GeoTIFFs (gdaldem's). */
inline constexpr double kTiffNodata = -9999.0;

/**
 * @brief Writes @p image as a deflate-compressed GeoTIFF through GDAL, with @p metadata's
 *        geotransform and CRS when given (so GIS tools place it), to a temporary file renamed
 *        into place: a failure never leaves a half-written file.
 * A colour image written as Float32 or UInt8Gray (R only) is written, with a warning in the log.
 * @throws Error naming the file when GDAL cannot write it.
 */
void writeGeoTiff(const std::string& path, const Image& image, const RasterMetadata* metadata,
                  TiffSamples samples);

}  // namespace gratin::readers
