#pragma once

#include <string>
#include <vector>

#include "gratin/engine/core/Image.h"
#include "gratin/engine/core/RasterMetadata.h"
#include "gratin/engine/io/ImageFile.h"
#include "gratin/readers/GeoTiffWriter.h"

namespace gratin::nodes {

/** @brief What the saver node and `gratin render` write, lower case without dots: exr, png,
 *         tif, tiff. */
const std::vector<std::string>& outputFileExtensions();

/**
 * @brief Writes a node's output by extension: .exr every layer as 32-bit float (with
 *        @p metadata as header attributes), .png the first layer as 8-bit sRGB, .tif / .tiff the
 *        first layer as a GeoTIFF of @p samples with @p metadata's georeferencing.
 * @throws Error naming the file for an unknown extension or a failed write.
 */
void writeOutputFile(const std::string& path, const std::vector<ImageLayer>& layers,
                     const RasterMetadata* metadata,
                     readers::TiffSamples samples = readers::TiffSamples::Float32,
                     const ImageText& text = {});

}  // namespace gratin::nodes
