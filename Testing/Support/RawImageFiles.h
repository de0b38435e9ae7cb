#pragma once

// Image files written byte by byte, for tests of the engine's readers: the tests cannot use
// OpenEXR or libpng themselves (the engine links them privately), and need files the engine
// never writes (half and Y-only EXR, data windows, grey, 16-bit and palette PNG).
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace gratin::testing {

std::vector<unsigned char> readBytes(const std::string& path);
/** @throws std::runtime_error when the file cannot be written. */
void writeBytes(const std::string& path, const std::vector<unsigned char>& bytes);

/** @brief A channel of writeRawExr(). */
struct RawExrChannel {
    std::string name;
    int type = 1;  // 1 HALF, 2 FLOAT (OpenEXR's PixelType)
    int xSampling = 1;
    int ySampling = 1;
};

/**
 * @brief A minimal EXR file: one part, scan lines, no compression, HALF or FLOAT channels,
 *        data window from (@p x0, @p y0), @p width x @p height.
 * @param channels sorted by name, as the format requires
 * @param value the value of (channel index, x, y)
 */
void writeRawExr(const std::string& path, const std::vector<RawExrChannel>& channels, int x0,
                 int y0, int width, int height,
                 const std::function<float(std::size_t, int, int)>& value);

/** @brief The header attributes of an EXR file: name to (type, bytes). */
std::map<std::string, std::pair<std::string, std::vector<unsigned char>>> exrAttributes(
    const std::string& path);
/** @brief (name, pixel type) of each channel in a "chlist" attribute. */
std::vector<std::pair<std::string, int>> parseChannelList(const std::vector<unsigned char>& data);

/** @brief CRC-32 as PNG chunks use it. */
std::uint32_t crc32(const unsigned char* data, std::size_t size, std::uint32_t crc = 0);
/**
 * @brief A minimal PNG file: zlib "stored" blocks, filter 0; any colour type and bit depth >= 8.
 * @param rows the bytes of each row (without the filter byte)
 */
std::vector<unsigned char> makePng(int width, int height, int bitDepth, int colourType,
                                   const std::vector<std::vector<unsigned char>>& rows,
                                   const std::vector<unsigned char>& palette = {},
                                   const std::vector<unsigned char>& transparency = {});

}  // namespace gratin::testing
