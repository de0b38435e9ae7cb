#include "gratin/engine/io/ImageFile.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <system_error>

#include "ImageFormats.h"
#include "gratin/engine/core/Text.h"

namespace gratin {
namespace imagefile {

[[noreturn]] void fail(const std::string& path, const std::string& message) {
    // Not ErrorContext{.file = path}: GCC 12 flags the omitted members (-Wextra).
    ErrorContext context;
    context.file = path;
    throw Error(message, std::move(context));
}

std::string errnoMessage(int error) {
    return std::error_code(error, std::generic_category()).message();
}

[[noreturn]] void failUnknownExtension(const std::string& path) {
    const std::string ext = lowercaseExtension(path);
    fail(path, (ext.empty() ? std::string("no file extension")
                            : "unsupported image file type '" + ext + "'") +
                   " (supported: .exr, .png)");
}

std::string sizeText(std::int64_t w, std::int64_t h) {
    return std::to_string(w) + "x" + std::to_string(h);
}

void checkImageForWriting(const std::string& path, const Image& image, const std::string& what) {
    if (image.width <= 0 || image.height <= 0) fail(path, "cannot write an empty image" + what);
    const std::size_t expected = std::size_t(image.width) * std::size_t(image.height) * 4;
    if (image.pixels.size() != expected)
        fail(path, "image" + what + " of " + sizeText(image.width, image.height) + " holds " +
                       std::to_string(image.pixels.size()) + " floats, expected " +
                       std::to_string(expected));
}

std::ifstream openForReading(const std::string& path) {
    std::ifstream stream(path, std::ios::binary);
    if (!stream) fail(path, "cannot open file for reading: " + errnoMessage(errno));
    return stream;
}

}  // namespace imagefile

using namespace imagefile;

Image readImage(const std::string& path) {
    const std::string ext = lowercaseExtension(path);
    if (ext == ".exr") return readExr(path, "", true);
    if (ext == ".png") return guarded(path, "cannot read PNG file", [&] { return readPng(path); });
    failUnknownExtension(path);
}

void writeImage(const std::string& path, const Image& image, const ImageText& text) {
    const std::string ext = lowercaseExtension(path);
    static const std::string unnamed;
    if (ext == ".exr") return writeExrLayers(path, {LayerView{unnamed, image}}, nullptr, text);
    if (ext == ".png") return writePng(path, image, text);
    failUnknownExtension(path);
}

ImageText readImageText(const std::string& path) {
    const std::string ext = lowercaseExtension(path);
    if (ext == ".exr") return readExrText(path);
    if (ext == ".png")
        return guarded(path, "cannot read PNG file", [&] { return readPngText(path); });
    failUnknownExtension(path);
}

const std::vector<std::string>& writableImageExtensions() {
    static const std::vector<std::string> extensions{"exr", "png"};
    return extensions;
}

// Computed in double so the float result is correctly rounded. Outside [0,1] the curve simply
// extends: the linear segment below 0, the power segment above 1.
float linearToSrgb(float linear) {
    const double v = linear;
    return float(v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055);
}

Image imageFromInterleaved(const float* values, std::size_t count,
                           const InterleavedLayout& layout) {
    const int c = layout.channels;
    if (c < 1 || c > 4)
        throw Error("an image has 1 to 4 channels per pixel, got " + std::to_string(c));
    if (layout.width < 1 || layout.height < 1 ||
        count != std::size_t(layout.width) * std::size_t(layout.height) * std::size_t(c))
        throw Error("an image of " + std::to_string(layout.width) + "x" +
                    std::to_string(layout.height) + " with " + std::to_string(c) +
                    " channels needs that many values, got " + std::to_string(count));
    const bool alpha = c == 2 || c == 4;
    const int colours = alpha ? c - 1 : c;
    std::array<float, 256> decode{};
    if (layout.srgb8)
        for (int i = 0; i < 256; ++i) decode[std::size_t(i)] = srgbToLinear(float(i) / 255.f);
    Image image(layout.width, layout.height);
    for (int y = 0; y < layout.height; ++y) {
        const int row = layout.bottomRowFirst ? layout.height - 1 - y : y;
        for (int x = 0; x < layout.width; ++x) {
            const float* in =
                values + (std::size_t(y) * std::size_t(layout.width) + std::size_t(x)) * c;
            float* out = image.pixel(x, row);
            for (int k = 0; k < colours; ++k)
                out[k] = layout.srgb8 ? decode[std::size_t(std::clamp(int(in[k]), 0, 255))] : in[k];
            if (colours == 1) out[1] = out[2] = out[0];
            out[3] = alpha ? (layout.srgb8 ? in[c - 1] / 255.f : in[c - 1]) : 1.f;
        }
    }
    return image;
}

float srgbToLinear(float encoded) {
    const double v = encoded;
    return float(v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4));
}

}  // namespace gratin
