#pragma once

// What the image file formats share (internal to io/): errors that name the file, checks of
// images to write, and the readers and writers of each format that ImageFile.cpp dispatches to.
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/io/ImageFile.h"

namespace gratin::imagefile {

// Beyond this a header is far more likely corrupt than real, and allocating it would only end
// in bad_alloc or the OOM killer (2^30 pixels are 16 GiB of floats).
constexpr std::int64_t kMaxPixels = std::int64_t(1) << 30;

[[noreturn]] void fail(const std::string& path, const std::string& message);
std::string errnoMessage(int error);
[[noreturn]] void failUnknownExtension(const std::string& path);
std::string sizeText(std::int64_t w, std::int64_t h);
void checkImageForWriting(const std::string& path, const Image& image, const std::string& what);
std::ifstream openForReading(const std::string& path);

// Runs @p body, turning other exceptions (OpenEXR's Iex::BaseExc is a std::exception, and
// bad_alloc) into an Error that names the file.
template <class Body>
auto guarded(const std::string& path, const char* action, Body&& body) {
    try {
        return body();
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        fail(path, std::string(action) + ": " + e.what());
    }
}

/** One layer ("" = unprefixed channels); with @p fallBack, a file without unprefixed colour
 *  channels reads its first layer that has some. */
Image readExr(const std::string& path, const std::string& layer, bool fallBack);
/** A layer to write, by reference: writeImage() need not copy its image into an ImageLayer. */
struct LayerView {
    const std::string& name;
    const Image& image;
};
void writeExrLayers(const std::string& path, const std::vector<LayerView>& layers,
                    const RasterMetadata* metadata = nullptr, const ImageText& text = {});
Image readPng(const std::string& path);
ImageText readPngText(const std::string& path);
ImageText readExrText(const std::string& path);

}  // namespace gratin::imagefile
