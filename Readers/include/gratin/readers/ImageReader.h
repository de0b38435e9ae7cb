#pragma once

#include <string>
#include <vector>

#include "gratin/engine/core/Image.h"

namespace gratin::readers {

/**
 * @brief Reads any image file Gratin knows, by extension (case-insensitive):
 *        .exr and .png through the engine (see gratin/engine/io/ImageFile.h), .jpg / .jpeg and
 *        .tif / .tiff through VTK's readers.
 *
 * JPEG and integer TIFF (8 or 16 bit) are colour: decoded from sRGB to linear, like PNG.
 * Floating-point TIFF is data (elevations, measurements): values are kept as they are. One
 * channel reads as grey, two as grey + alpha; a missing alpha is 1.
 * @throws Error naming the file when it is missing, unreadable, corrupt or of an unknown type.
 */
Image readImageFile(const std::string& path);

/** @brief The extensions readImageFile() accepts, lower case without dots: "exr", "png" ... */
const std::vector<std::string>& imageFileExtensions();

}  // namespace gratin::readers
