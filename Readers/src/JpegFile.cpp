#include "JpegFile.h"

#include <csetjmp>
#include <memory>
#include <vector>

// jpeglib.h needs FILE and size_t declared before it.
// clang-format off
#include <cstdio>
#include <jpeglib.h>
#include <jerror.h>
// clang-format on

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Size.h"
#include "gratin/engine/io/ImageFile.h"

namespace gratin::readers {
namespace {

/** libjpeg reports errors through a callback that must not return: it jumps back to
 *  readJpeg(), which cleans up and throws (no C++ exception crosses libjpeg's C frames). */
struct ErrorManager {
    jpeg_error_mgr pub;
    std::jmp_buf jump;
    char message[JMSG_LENGTH_MAX];
};

[[noreturn]] void onError(j_common_ptr info) {
    auto* errors = reinterpret_cast<ErrorManager*>(info->err);
    (*info->err->format_message)(info, errors->message);
    std::longjmp(errors->jump, 1);
}

void onMessage(j_common_ptr info, int level) {
    // A file cut short is an error (libjpeg would fill the rest with grey); other warnings
    // (extraneous bytes before a marker...) are what photos often have, and are let pass.
    if (level < 0 && info->err->msg_code == JWRN_JPEG_EOF) onError(info);
}

}  // namespace

Image readJpeg(const std::string& path) {
    // What lives across setjmp() is made before it and not reassigned after (a jump back
    // destroys nothing and restores no register): the samples live behind a pointer.
    std::FILE* const file = std::fopen(path.c_str(), "rb");
    if (!file) throw Error("cannot open the JPEG file", ErrorContext{.file = path});
    jpeg_decompress_struct info{};
    ErrorManager errors{};
    const auto samples = std::make_unique<std::vector<unsigned char>>();
    info.err = jpeg_std_error(&errors.pub);
    errors.pub.error_exit = onError;
    errors.pub.emit_message = onMessage;
    auto fail = [&](const std::string& message) {
        jpeg_destroy_decompress(&info);
        std::fclose(file);
        throw Error(message, ErrorContext{.file = path});
    };
    if (setjmp(errors.jump))
        fail("corrupt or unsupported JPEG file: " + std::string(errors.message));
    jpeg_create_decompress(&info);
    jpeg_stdio_src(&info, file);
    jpeg_read_header(&info, TRUE);
    // Before decompressing: a progressive file reserves its whole image at the start.
    if (info.image_width > unsigned(kMaxTextureSize) ||
        info.image_height > unsigned(kMaxTextureSize))
        fail(std::to_string(info.image_width) + "x" + std::to_string(info.image_height) +
             " is larger than the largest texture (" + std::to_string(kMaxTextureSize) +
             " pixels across)");
    // CMYK (print files; Adobe's are stored inverted) is converted below, as libjpeg does not.
    const bool cmyk = info.jpeg_color_space == JCS_CMYK || info.jpeg_color_space == JCS_YCCK;
    info.out_color_space = cmyk ? JCS_CMYK : info.num_components == 1 ? JCS_GRAYSCALE : JCS_RGB;
    jpeg_start_decompress(&info);
    const int width = int(info.output_width), height = int(info.output_height);
    const int channels = info.output_components;
    const bool inverted = cmyk && info.saw_Adobe_marker;
    try {
        samples->resize(std::size_t(width) * std::size_t(height) * std::size_t(channels));
    } catch (const std::bad_alloc&) {
        fail("not enough memory for a " + std::to_string(width) + "x" + std::to_string(height) +
             " image");
    }
    while (info.output_scanline < info.output_height) {
        JSAMPROW row = samples->data() + std::size_t(info.output_scanline) * std::size_t(width) *
                                             std::size_t(channels);
        jpeg_read_scanlines(&info, &row, 1);
    }
    jpeg_finish_decompress(&info);
    jpeg_destroy_decompress(&info);
    std::fclose(file);

    Image image(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const unsigned char* in =
                samples->data() +
                (std::size_t(y) * std::size_t(width) + std::size_t(x)) * std::size_t(channels);
            float* out = image.pixel(x, y);
            for (int k = 0; k < 3; ++k) {
                float value = float(in[channels == 1 ? 0 : k]) / 255.f;
                if (cmyk) {  // colour = (1 - ink) (1 - black)
                    const float ink = inverted ? 1.f - value : value;
                    const float black = inverted ? 1.f - in[3] / 255.f : in[3] / 255.f;
                    value = (1.f - ink) * (1.f - black);
                }
                out[k] = srgbToLinear(value);
            }
            out[3] = 1.f;
        }
    return image;
}

}  // namespace gratin::readers
