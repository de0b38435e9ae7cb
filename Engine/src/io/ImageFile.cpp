#include "gratin/engine/io/ImageFile.h"

#include <OpenEXR/ImfArray.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfCompression.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfRgbaFile.h>
#include <OpenEXR/ImfStdIO.h>
#include <png.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <system_error>
#include <utility>

#include "gratin/engine/io/AtomicFile.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Text.h"

namespace gratin {

namespace {

namespace fs = std::filesystem;

// Beyond this a header is far more likely corrupt than real, and allocating it would only end
// in bad_alloc or the OOM killer (2^30 pixels are 16 GiB of floats).
constexpr std::int64_t kMaxPixels = std::int64_t(1) << 30;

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

// ------------------------------------------------------------------------------------------------
// EXR

std::ifstream openForReading(const std::string& path) {
    std::ifstream stream(path, std::ios::binary);
    if (!stream) fail(path, "cannot open file for reading: " + errnoMessage(errno));
    return stream;
}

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

std::vector<std::string> layerNamesOf(const Imf::ChannelList& channels) {
    std::vector<std::string> names;
    std::set<std::string> seen;
    for (auto it = channels.begin(); it != channels.end(); ++it) {
        const std::string channel = it.name();
        const std::size_t dot = channel.rfind('.');
        std::string layer = dot == std::string::npos ? std::string() : channel.substr(0, dot);
        if (seen.insert(layer).second) names.push_back(std::move(layer));
    }
    return names;
}

bool hasColourChannel(const Imf::ChannelList& channels, const std::string& prefix) {
    for (const char* c : {"R", "G", "B", "A", "Y"})
        if (channels.findChannel(prefix + c)) return true;
    return false;
}

std::string joinLayerNames(const std::vector<std::string>& names) {
    std::string text;
    for (const std::string& name : names) {
        if (!text.empty()) text += ", ";
        text += name.empty() ? "(unnamed)" : "'" + name + "'";
    }
    return text.empty() ? "none" : text;
}

// Luminance/chroma files (Y, RY, BY, chroma subsampled) need OpenEXR's own reconstruction; they
// are half precision by nature, so going through Imf::Rgba loses nothing.
Image readExrLuminanceChroma(const std::string& path, const std::string& layer) {
    std::ifstream stream = openForReading(path);
    Imf::StdIFStream input(stream, path.c_str());
    Imf::RgbaInputFile file(input, layer);
    const Imath::Box2i dw = file.dataWindow();
    const int width = dw.max.x - dw.min.x + 1;
    const int height = dw.max.y - dw.min.y + 1;
    Imf::Array2D<Imf::Rgba> rgba(height, width);
    // OpenEXR addresses base + x + y * width in data-window coordinates; the base pointer lies
    // outside the array, so it is computed on integers (pointer arithmetic there would be UB).
    const std::ptrdiff_t origin = dw.min.x + std::ptrdiff_t(dw.min.y) * width;
    auto* base = reinterpret_cast<Imf::Rgba*>(reinterpret_cast<std::uintptr_t>(&rgba[0][0]) -
                                              std::uintptr_t(origin) * sizeof(Imf::Rgba));
    file.setFrameBuffer(base, 1, std::size_t(width));
    file.readPixels(dw.min.y, dw.max.y);
    Image image(width, height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const Imf::Rgba& in = rgba[y][x];
            float* out = image.pixel(x, y);
            out[0] = in.r;
            out[1] = in.g;
            out[2] = in.b;
            out[3] = (file.channels() & Imf::WRITE_A) ? float(in.a) : 1.f;
        }
    }
    return image;
}

// Reads one layer ("" = unprefixed channels). With @p fallBack, a file without unprefixed colour
// channels reads its first layer that has some instead of failing.
Image readExr(const std::string& path, const std::string& requestedLayer, bool fallBack) {
    std::ifstream stream = openForReading(path);
    return guarded(path, "cannot read EXR file", [&]() -> Image {
        Imf::StdIFStream input(stream, path.c_str());
        Imf::InputFile file(input);
        const Imf::Header& header = file.header();
        const Imf::ChannelList& channels = header.channels();

        std::string layer = requestedLayer;
        if (!hasColourChannel(channels, layer.empty() ? "" : layer + ".")) {
            const std::vector<std::string> names = layerNamesOf(channels);
            const auto usable = std::find_if(names.begin(), names.end(), [&](const auto& name) {
                return hasColourChannel(channels, name.empty() ? "" : name + ".");
            });
            if (!fallBack || usable == names.end()) {
                const bool known = std::find(names.begin(), names.end(), layer) != names.end();
                std::string what = layer.empty() ? "no unprefixed R, G, B, A or Y channel"
                                   : known ? "layer '" + layer + "' has no R, G, B, A or Y channel"
                                           : "no layer '" + layer + "'";
                fail(path, what + " (layers: " + joinLayerNames(names) + ")");
            }
            layer = *usable;
        }
        const std::string prefix = layer.empty() ? "" : layer + ".";
        auto find = [&](const char* c) { return channels.findChannel(prefix + c); };

        const bool rgb = find("R") || find("G") || find("B");
        const bool luminance = !rgb && find("Y");
        if (luminance && (find("RY") || find("BY"))) {
            stream.close();
            return readExrLuminanceChroma(path, layer);
        }
        for (const char* c : {"R", "G", "B", "A", "Y"}) {
            const Imf::Channel* channel = find(c);
            if (channel && (channel->xSampling != 1 || channel->ySampling != 1))
                fail(path, "subsampled channel '" + prefix + c + "' is not supported");
        }

        const Imath::Box2i dw = header.dataWindow();
        const std::int64_t width = std::int64_t(dw.max.x) - dw.min.x + 1;
        const std::int64_t height = std::int64_t(dw.max.y) - dw.min.y + 1;
        if (width <= 0 || height <= 0 || width * height > kMaxPixels)
            fail(path, "unsupported data window size " + sizeText(width, height));

        Image image(static_cast<int>(width), static_cast<int>(height));
        Imf::FrameBuffer frameBuffer;
        // FLOAT slices make OpenEXR convert half and uint samples; absent channels get the fill.
        auto insert = [&](const std::string& name, int component, double fill) {
            frameBuffer.insert(
                name,
                Imf::Slice::Make(Imf::FLOAT, image.pixels.data() + component, dw, 4 * sizeof(float),
                                 4 * sizeof(float) * std::size_t(width), 1, 1, fill));
        };
        if (luminance) {
            insert(prefix + "Y", 0, 0.0);
        } else {
            insert(prefix + "R", 0, 0.0);
            insert(prefix + "G", 1, 0.0);
            insert(prefix + "B", 2, 0.0);
        }
        insert(prefix + "A", 3, 1.0);
        file.setFrameBuffer(frameBuffer);
        file.readPixels(dw.min.y, dw.max.y);

        if (luminance) {
            for (std::size_t i = 0; i < image.pixels.size(); i += 4)
                image.pixels[i + 1] = image.pixels[i + 2] = image.pixels[i];
        }
        return image;
    });
}

// A layer to write, by reference: writeImage() need not copy its image into an ImageLayer.
struct LayerView {
    const std::string& name;
    const Image& image;
};

void writeExrFile(const std::string& path, const std::string& temporary,
                  const std::vector<LayerView>& layers) {
    const int width = layers.front().image.width;
    const int height = layers.front().image.height;

    Imf::Header header(width, height);
    header.compression() = Imf::ZIP_COMPRESSION;
    Imf::FrameBuffer frameBuffer;
    for (const LayerView& layer : layers) {
        const std::string prefix = layer.name.empty() ? "" : layer.name + ".";
        const char* names[] = {"R", "G", "B", "A"};
        for (int c = 0; c < 4; ++c) {
            const std::string name = prefix + names[c];
            header.channels().insert(name, Imf::Channel(Imf::FLOAT));
            frameBuffer.insert(
                name, Imf::Slice::Make(Imf::FLOAT, layer.image.pixels.data() + c, Imath::V2i(0, 0),
                                       width, height, 4 * sizeof(float),
                                       4 * sizeof(float) * std::size_t(width)));
        }
    }

    // Our own ofstream, so that a failure to flush on close is seen: OutputFile's destructor,
    // which writes the line offset table, swallows errors.
    std::ofstream stream(temporary, std::ios::binary | std::ios::trunc);
    if (!stream) fail(path, "cannot create " + temporary + ": " + errnoMessage(errno));
    {
        Imf::StdOFStream output(stream, temporary.c_str());
        Imf::OutputFile file(output, header);
        file.setFrameBuffer(frameBuffer);
        file.writePixels(height);
    }
    stream.close();
    if (!stream) fail(path, "error writing " + temporary);
}

void writeExrLayers(const std::string& path, const std::vector<LayerView>& layers) {
    if (layers.empty()) fail(path, "no layers to write");
    std::set<std::string> names;
    for (const LayerView& layer : layers) {
        const std::string what = layer.name.empty() ? "" : " '" + layer.name + "'";
        checkImageForWriting(path, layer.image, what);
        const Image& first = layers.front().image;
        if (layer.image.width != first.width || layer.image.height != first.height)
            fail(path, "layer sizes differ: " + sizeText(first.width, first.height) + " vs " +
                           sizeText(layer.image.width, layer.image.height));
        if (!names.insert(layer.name).second)
            fail(path, "duplicate layer name '" + layer.name + "'");
    }
    guarded(path, "cannot write EXR file", [&] {
        writeAtomically(
            path, [&](const std::string& temporary) { writeExrFile(path, temporary, layers); });
    });
}

// ------------------------------------------------------------------------------------------------
// PNG. libpng reports errors by longjmp; the functions calling setjmp keep only trivially
// destructible locals, and every C++ object lives in their callers.

struct PngReader {
    std::FILE* file = nullptr;
    png_structp png = nullptr;
    png_infop info = nullptr;
    char message[256] = {};

    PngReader() = default;
    PngReader(const PngReader&) = delete;
    PngReader& operator=(const PngReader&) = delete;
    ~PngReader() {
        if (png) png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
        if (file) std::fclose(file);
    }
};

struct PngLayout {
    png_uint_32 width = 0;
    png_uint_32 height = 0;
    int bitDepth = 0;
    int channels = 0;
    std::size_t rowBytes = 0;
};

void pngError(png_structp png, png_const_charp message) {
    auto* reader = static_cast<PngReader*>(png_get_error_ptr(png));
    std::snprintf(reader->message, sizeof reader->message, "%s", message);
    png_longjmp(png, 1);
}

// Warnings (e.g. "iCCP: known incorrect sRGB profile") are harmless; keep stderr quiet.
void pngWarning(png_structp, png_const_charp) {}

// Asks libpng for 8- or 16-bit RGBA whatever the file holds.
bool pngReadLayout(PngReader& reader, PngLayout& layout) {
    if (setjmp(png_jmpbuf(reader.png))) return false;
    png_init_io(reader.png, reader.file);
    png_set_sig_bytes(reader.png, 8);
    png_read_info(reader.png, reader.info);

    const int colourType = png_get_color_type(reader.png, reader.info);
    const int bitDepth = png_get_bit_depth(reader.png, reader.info);
    if (colourType == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(reader.png);
    if (colourType == PNG_COLOR_TYPE_GRAY && bitDepth < 8)
        png_set_expand_gray_1_2_4_to_8(reader.png);
    if (png_get_valid(reader.png, reader.info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(reader.png);
    if (!(colourType & PNG_COLOR_MASK_COLOR)) png_set_gray_to_rgb(reader.png);
    if (!(colourType & PNG_COLOR_MASK_ALPHA) &&
        !png_get_valid(reader.png, reader.info, PNG_INFO_tRNS))
        png_set_add_alpha(reader.png, 0xffff, PNG_FILLER_AFTER);
    png_set_interlace_handling(reader.png);
    png_read_update_info(reader.png, reader.info);

    layout.width = png_get_image_width(reader.png, reader.info);
    layout.height = png_get_image_height(reader.png, reader.info);
    layout.bitDepth = png_get_bit_depth(reader.png, reader.info);
    layout.channels = png_get_channels(reader.png, reader.info);
    layout.rowBytes = png_get_rowbytes(reader.png, reader.info);
    return true;
}

bool pngReadRows(PngReader& reader, png_bytepp rows) {
    if (setjmp(png_jmpbuf(reader.png))) return false;
    // The chunks after the image data are not read: they carry nothing we use.
    png_read_image(reader.png, rows);
    return true;
}

Image readPng(const std::string& path) {
    PngReader reader;
    reader.file = std::fopen(path.c_str(), "rb");
    if (!reader.file) fail(path, "cannot open file for reading: " + errnoMessage(errno));
    png_byte signature[8] = {};
    if (std::fread(signature, 1, sizeof signature, reader.file) != sizeof signature ||
        png_sig_cmp(signature, 0, sizeof signature) != 0)
        fail(path, "not a PNG file");

    reader.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &reader, pngError, pngWarning);
    if (reader.png) reader.info = png_create_info_struct(reader.png);
    if (!reader.png || !reader.info) fail(path, "cannot initialise libpng");

    PngLayout layout;
    if (!pngReadLayout(reader, layout))
        fail(path, std::string("cannot read PNG file: ") + reader.message);
    if (layout.channels != 4 || (layout.bitDepth != 8 && layout.bitDepth != 16))
        fail(path, "unexpected PNG layout after conversion");
    if (std::int64_t(layout.width) * layout.height > kMaxPixels)
        fail(path, "unsupported PNG size " + sizeText(layout.width, layout.height));

    std::vector<png_byte> data(layout.rowBytes * layout.height);
    std::vector<png_bytep> rows(layout.height);
    for (png_uint_32 y = 0; y < layout.height; ++y) rows[y] = data.data() + y * layout.rowBytes;
    if (!pngReadRows(reader, rows.data()))
        fail(path, std::string("cannot read PNG file: ") + reader.message);

    Image image(static_cast<int>(layout.width), static_cast<int>(layout.height));
    float* out = image.pixels.data();
    if (layout.bitDepth == 8) {
        float decode[256];
        for (int i = 0; i < 256; ++i) decode[i] = srgbToLinear(float(i) / 255.f);
        for (png_uint_32 y = 0; y < layout.height; ++y) {
            const png_byte* in = rows[y];
            for (png_uint_32 x = 0; x < layout.width; ++x, in += 4, out += 4) {
                out[0] = decode[in[0]];
                out[1] = decode[in[1]];
                out[2] = decode[in[2]];
                out[3] = float(in[3]) / 255.f;
            }
        }
    } else {
        for (png_uint_32 y = 0; y < layout.height; ++y) {
            const png_byte* in = rows[y];
            for (png_uint_32 x = 0; x < layout.width; ++x, in += 8, out += 4) {
                // PNG samples are big-endian.
                for (int c = 0; c < 4; ++c) {
                    const float v = float((unsigned(in[2 * c]) << 8) | in[2 * c + 1]) / 65535.f;
                    out[c] = c < 3 ? srgbToLinear(v) : v;
                }
            }
        }
    }
    return image;
}

std::uint8_t toByte(float v) {
    if (std::isnan(v)) return 0;
    return std::uint8_t(std::lround(std::clamp(v, 0.f, 1.f) * 255.f));
}

void writePngFile(const std::string& path, const std::string& temporary, const Image& image) {
    std::vector<std::uint8_t> bytes(image.pixels.size());
    for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
        for (std::size_t c = 0; c < 3; ++c) {
            const float v = image.pixels[i + c];
            // Clamp before encoding: the sRGB curve is only meaningful on [0,1].
            bytes[i + c] = std::isnan(v) ? 0 : toByte(linearToSrgb(std::clamp(v, 0.f, 1.f)));
        }
        bytes[i + 3] = toByte(image.pixels[i + 3]);
    }

    png_image png = {};
    png.version = PNG_IMAGE_VERSION;
    png.width = png_uint_32(image.width);
    png.height = png_uint_32(image.height);
    png.format = PNG_FORMAT_RGBA;

    std::FILE* file = std::fopen(temporary.c_str(), "wb");
    if (!file) fail(path, "cannot create " + temporary + ": " + errnoMessage(errno));
    const bool written = png_image_write_to_stdio(&png, file, 0, bytes.data(), 0, nullptr) != 0;
    const int flushError = std::fflush(file) != 0 ? errno : 0;
    const bool closed = std::fclose(file) == 0;
    if (!written) fail(path, std::string("cannot write PNG file: ") + png.message);
    if (flushError || !closed)
        fail(path,
             "error writing " + temporary + (flushError ? ": " + errnoMessage(flushError) : ""));
}

}  // namespace

Image readImage(const std::string& path) {
    const std::string ext = lowercaseExtension(path);
    if (ext == ".exr") return readExr(path, "", true);
    if (ext == ".png") return guarded(path, "cannot read PNG file", [&] { return readPng(path); });
    failUnknownExtension(path);
}

Image readExrLayer(const std::string& path, const std::string& layer) {
    return readExr(path, layer, false);
}

std::vector<std::string> exrLayerNames(const std::string& path) {
    std::ifstream stream = openForReading(path);
    return guarded(path, "cannot read EXR file", [&] {
        Imf::StdIFStream input(stream, path.c_str());
        Imf::InputFile file(input);
        return layerNamesOf(file.header().channels());
    });
}

void writeExr(const std::string& path, const std::vector<ImageLayer>& layers) {
    std::vector<LayerView> views;
    views.reserve(layers.size());
    for (const ImageLayer& layer : layers) views.push_back({layer.name, layer.image});
    writeExrLayers(path, views);
}

void writePng(const std::string& path, const Image& image) {
    checkImageForWriting(path, image, "");
    guarded(path, "cannot write PNG file", [&] {
        writeAtomically(
            path, [&](const std::string& temporary) { writePngFile(path, temporary, image); });
    });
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
