#include "gratin/engine/io/ImageFile.h"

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

void writeImage(const std::string& path, const Image& image) {
    const std::string ext = lowercaseExtension(path);
    static const std::string unnamed;
    if (ext == ".exr") return writeExrLayers(path, {LayerView{unnamed, image}});
    if (ext == ".png") return writePng(path, image);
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

float srgbToLinear(float encoded) {
    const double v = encoded;
    return float(v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4));
}

}  // namespace gratin
