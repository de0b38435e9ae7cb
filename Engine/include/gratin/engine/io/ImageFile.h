#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gratin/engine/core/Image.h"
#include "gratin/engine/core/RasterMetadata.h"

namespace gratin {

/** @brief Text an image file carries, as (key, value) pairs: PNG iTXt chunks (before the image
 *         data, zlib-compressed; read back in order), EXR string attributes (read back sorted
 *         by key, as OpenEXR keeps them). Gratin's provenance uses keys
 *         "gratin.*" (Nodes/Provenance.h). */
using ImageText = std::vector<std::pair<std::string, std::string>>;

/**
 * @brief Reads an image file chosen by extension (.exr or .png, case-insensitive).
 *
 * EXR: the unprefixed R, G, B, A channels (any pixel type, converted to float); a missing
 * alpha reads as 1, a single Y channel as grey. PNG: 8 or 16 bit, grey / grey+alpha / RGB /
 * RGBA / palette; colour channels are decoded from sRGB to linear, alpha stays linear.
 *
 * EXR details: the image is the data window (row 0 = its top row); the display window is
 * ignored. A file without unprefixed colour channels reads its first layer that has some
 * (see exrLayerNames()). Luminance/chroma files (Y, RY, BY) are converted to RGB by OpenEXR.
 * Other subsampled channels, deep files and parts after the first are not supported.
 * PNG details: colour is always taken as sRGB; gAMA, cHRM and iCCP chunks are ignored.
 * @throws Error naming the file when it is missing, unreadable, corrupt or of an unknown type.
 */
Image readImage(const std::string& path);

/**
 * @brief Reads the layer @p layer of an EXR file (channels "layer.R" ...); "" = unprefixed.
 *        Same conversions as readImage(); no fallback to another layer.
 * @throws Error naming the file (and listing its layers) when the layer has no R, G, B, A or Y.
 */
Image readExrLayer(const std::string& path, const std::string& layer);

/**
 * @brief Names of the layers of an EXR file ("" for unprefixed R/G/B/A channels), in file order.
 *
 * A layer is the part of a channel name before its last '.'. OpenEXR keeps channels sorted by
 * name, so "file order" is the order in which each prefix first appears in that sorted list.
 */
std::vector<std::string> exrLayerNames(const std::string& path);

/**
 * @brief Writes 32-bit float RGBA layers into one EXR file (ZIP compression). A single layer
 *        with an empty name is written as plain R, G, B, A channels; otherwise each layer's
 *        channels are "name.R", "name.G", "name.B", "name.A". All layers must have one size.
 *        The file is written to a temporary name and renamed, so a failure never leaves a
 *        half-written file.
 *
 * Among several layers, one with an empty name is also written as plain R, G, B, A (what
 * exrLayerNames() reports as ""). The temporary is "<path>.tmp-<pid>", in the same directory.
 * @throws Error naming the file for no layers, an empty image, a pixel buffer of the wrong
 *         size, layers of different sizes, duplicate names, or any failure to write.
 */
void writeExr(const std::string& path, const std::vector<ImageLayer>& layers,
              const RasterMetadata* metadata = nullptr, const ImageText& text = {});

/**
 * @brief The georeferencing writeExr() stored in a file's header, nullopt when it has none.
 *        Attributes: geoTransform (string of 6 numbers, GDAL's order), crsWkt (string),
 *        cellSizeMetres and valueRange (v2d), zFactor (double), valueUnit (string).
 * @throws Error naming the file when it cannot be read as EXR.
 */
std::optional<RasterMetadata> readExrMetadata(const std::string& path);

/**
 * @brief Writes an 8-bit RGBA PNG: values clamped to [0,1], colour sRGB-encoded. Atomic.
 *        Bytes are rounded to nearest; NaN writes as 0 (alpha included).
 */
void writePng(const std::string& path, const Image& image, const ImageText& text = {});

/** @brief Writes @p image as EXR or PNG depending on the extension of @p path. */
void writeImage(const std::string& path, const Image& image, const ImageText& text = {});

/**
 * @brief The text of a PNG (tEXt, zTXt and iTXt chunks before the image data, in file order) or
 *        EXR file (its string attributes, by key); empty when it has none.
 * @throws Error naming the file when it is missing, not PNG or EXR, or corrupt.
 */
ImageText readImageText(const std::string& path);
/** @brief The extensions writeImage() accepts, lower case without dots: "exr", "png". */
const std::vector<std::string>& writableImageExtensions();

/** @brief How interleaved pixel values are laid out (imageFromInterleaved()). */
struct InterleavedLayout {
    int width = 0;
    int height = 0;
    int channels = 4;             ///< 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA
    bool srgb8 = false;           ///< values 0..255: colour sRGB-encoded, alpha / 255
    bool bottomRowFirst = false;  ///< VTK's order (and GL's); else top row first
};

/**
 * @brief An RGBA image of interleaved values (a numpy array, a VTK array, decoded file rows):
 *        grey fills R, G and B, a missing alpha is 1, 8-bit sRGB colour is decoded to linear.
 * @throws Error for a channel count outside 1..4 or a size that does not match the values.
 */
Image imageFromInterleaved(const float* values, std::size_t count, const InterleavedLayout& layout);

/**
 * @brief Linear to sRGB transfer function (IEC 61966-2-1), on one component in [0,1]. Outside
 *        that range the curve extends (linear segment below 0, power segment above 1).
 */
float linearToSrgb(float linear);
/** @brief sRGB to linear transfer function (IEC 61966-2-1), on one component in [0,1]; extends
 *        outside it like linearToSrgb(). */
float srgbToLinear(float encoded);

}  // namespace gratin
