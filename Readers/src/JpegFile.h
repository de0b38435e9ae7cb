#pragma once

#include <string>

#include "gratin/engine/core/Image.h"

namespace gratin::readers {

/**
 * @brief Reads a JPEG through libjpeg: colour (grey, RGB, YCbCr, CMYK) decoded from sRGB to
 *        linear, row 0 the top row. libjpeg rather than vtkJPEGReader, which leaks its buffers
 *        on every corrupt file (found by fuzzing: Documentation/reliability.md). A file cut short
 *        is an error here, not a grey patch.
 * @throws Error naming the file and what libjpeg said.
 */
Image readJpeg(const std::string& path);

}  // namespace gratin::readers
