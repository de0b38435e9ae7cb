// PNG files through libpng: 8/16-bit in (sRGB decoded to linear), 8-bit sRGB RGBA out.
#include <png.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdio>

#include "ImageFormats.h"
#include "gratin/engine/io/AtomicFile.h"

namespace gratin {
namespace imagefile {
namespace {

// ------------------------------------------------------------------------------------------------
// PNG. libpng reports errors by longjmp; the functions calling setjmp keep only trivially
// destructible locals, and every C++ object lives in their callers.

// The largest text chunk read back (libpng's own limit is 8 MiB).
constexpr png_alloc_size_t kMaxTextBytes = png_alloc_size_t(32) << 20;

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

// The error pointer is the reader's or writer's message buffer (256 bytes).
void pngError(png_structp png, png_const_charp message) {
    std::snprintf(static_cast<char*>(png_get_error_ptr(png)), 256, "%s", message);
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

/** Opens @p path, checks its signature and makes libpng's structures, or fails naming it. */
void openPng(const std::string& path, PngReader& reader) {
    reader.file = std::fopen(path.c_str(), "rb");
    if (!reader.file) fail(path, "cannot open file for reading: " + errnoMessage(errno));
    png_byte signature[8] = {};
    if (std::fread(signature, 1, sizeof signature, reader.file) != sizeof signature ||
        png_sig_cmp(signature, 0, sizeof signature) != 0)
        fail(path, "not a PNG file");
    reader.png =
        png_create_read_struct(PNG_LIBPNG_VER_STRING, reader.message, pngError, pngWarning);
    if (reader.png) reader.info = png_create_info_struct(reader.png);
    if (!reader.png || !reader.info) fail(path, "cannot initialise libpng");
}

bool pngReadRows(PngReader& reader, png_bytepp rows) {
    if (setjmp(png_jmpbuf(reader.png))) return false;
    // The chunks after the image data are not read: they carry nothing we use.
    png_read_image(reader.png, rows);
    return true;
}

}  // namespace

Image readPng(const std::string& path) {
    PngReader reader;
    openPng(path, reader);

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

namespace {

bool pngReadText(PngReader& reader, ImageText& text) {
    if (setjmp(png_jmpbuf(reader.png))) return false;
    png_init_io(reader.png, reader.file);
    png_set_sig_bytes(reader.png, 8);
    png_read_info(reader.png, reader.info);  // the chunks before the image data
    png_textp chunks = nullptr;
    const int count = png_get_text(reader.png, reader.info, &chunks, nullptr);
    for (int i = 0; i < count; ++i)
        text.emplace_back(chunks[i].key, std::string(chunks[i].text, chunks[i].compression > 0
                                                                         ? chunks[i].itxt_length
                                                                         : chunks[i].text_length));
    return true;
}

}  // namespace

ImageText readPngText(const std::string& path) {
    PngReader reader;
    openPng(path, reader);
    // An image from anywhere: at most 64 text chunks of 32 MiB each are decompressed.
    png_set_chunk_cache_max(reader.png, 64);
    png_set_chunk_malloc_max(reader.png, kMaxTextBytes);
    ImageText text;
    if (!pngReadText(reader, text))
        fail(path, std::string("cannot read PNG file: ") + reader.message);
    return text;
}

namespace {

struct PngWriter {
    std::FILE* file = nullptr;
    png_structp png = nullptr;
    png_infop info = nullptr;
    char message[256] = {};

    PngWriter() = default;
    PngWriter(const PngWriter&) = delete;
    PngWriter& operator=(const PngWriter&) = delete;
    ~PngWriter() {
        if (png) png_destroy_write_struct(&png, info ? &info : nullptr);
        if (file) std::fclose(file);
    }
};

// 8-bit sRGB RGBA rows, with the text chunks before the image data (so that readPngText() need
// not decode the pixels).
bool pngWriteAll(PngWriter& writer, png_uint_32 width, png_uint_32 height, png_bytepp rows,
                 png_textp chunks, int chunkCount) {
    if (setjmp(png_jmpbuf(writer.png))) return false;
    png_init_io(writer.png, writer.file);
    png_set_IHDR(writer.png, writer.info, width, height, 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_sRGB_gAMA_and_cHRM(writer.png, writer.info, PNG_sRGB_INTENT_PERCEPTUAL);
    if (chunkCount > 0) png_set_text(writer.png, writer.info, chunks, chunkCount);
    png_write_info(writer.png, writer.info);
    png_write_image(writer.png, rows);
    png_write_end(writer.png, nullptr);
    return true;
}

std::uint8_t toByte(float v) {
    if (std::isnan(v)) return 0;
    return std::uint8_t(std::lround(std::clamp(v, 0.f, 1.f) * 255.f));
}

void writePngFile(const std::string& path, const std::string& temporary, const Image& image,
                  const ImageText& text) {
    std::vector<std::uint8_t> bytes(image.pixels.size());
    for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
        for (std::size_t c = 0; c < 3; ++c) {
            const float v = image.pixels[i + c];
            // Clamp before encoding: the sRGB curve is only meaningful on [0,1].
            bytes[i + c] = std::isnan(v) ? 0 : toByte(linearToSrgb(std::clamp(v, 0.f, 1.f)));
        }
        bytes[i + 3] = toByte(image.pixels[i + 3]);
    }

    std::vector<png_bytep> rows(std::size_t(image.height));
    for (int y = 0; y < image.height; ++y)
        rows[std::size_t(y)] = bytes.data() + 4 * std::size_t(y) * std::size_t(image.width);
    std::vector<png_text> chunks(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i].first.empty() || text[i].first.size() > 79)
            fail(path, "a PNG text key has 1 to 79 characters: '" + text[i].first + "'");
        if (text[i].second.size() >= kMaxTextBytes)
            fail(path, "the text '" + text[i].first + "' is larger than readPngText() reads (" +
                           std::to_string(kMaxTextBytes >> 20) + " MiB)");
        chunks[i].compression = PNG_ITXT_COMPRESSION_zTXt;
        chunks[i].key = const_cast<char*>(text[i].first.c_str());
        chunks[i].text = const_cast<char*>(text[i].second.c_str());
        chunks[i].itxt_length = text[i].second.size();
    }

    PngWriter writer;
    writer.file = std::fopen(temporary.c_str(), "wb");
    if (!writer.file) fail(path, "cannot create " + temporary + ": " + errnoMessage(errno));
    writer.png =
        png_create_write_struct(PNG_LIBPNG_VER_STRING, writer.message, pngError, pngWarning);
    if (writer.png) writer.info = png_create_info_struct(writer.png);
    if (!writer.png || !writer.info) fail(path, "cannot initialise libpng");
    const bool written = pngWriteAll(writer, png_uint_32(image.width), png_uint_32(image.height),
                                     rows.data(), chunks.data(), int(chunks.size()));
    const int flushError = std::fflush(writer.file) != 0 ? errno : 0;
    const bool closed = std::fclose(writer.file) == 0;
    writer.file = nullptr;
    if (!written) fail(path, std::string("cannot write PNG file: ") + writer.message);
    if (flushError || !closed)
        fail(path,
             "error writing " + temporary + (flushError ? ": " + errnoMessage(flushError) : ""));
}

}  // namespace
}  // namespace imagefile

using namespace imagefile;

void writePng(const std::string& path, const Image& image, const ImageText& text) {
    checkImageForWriting(path, image, "");
    guarded(path, "cannot write PNG file", [&] {
        writeAtomically(path, [&](const std::string& temporary) {
            writePngFile(path, temporary, image, text);
        });
    });
}

}  // namespace gratin
