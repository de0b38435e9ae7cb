#include "gratin/readers/GeoTiffWriter.h"

#include <gdal.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "GdalSupport.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Log.h"
#include "gratin/engine/io/AtomicFile.h"
#include "gratin/engine/io/ImageFile.h"

namespace gratin::readers {
namespace {

/** One band of the image: channel @p channel of every pixel, as float or as a byte. */
std::vector<float> floatBand(const Image& image, int channel) {
    std::vector<float> band(std::size_t(image.width) * std::size_t(image.height));
    for (std::size_t i = 0; i < band.size(); ++i) {
        const float* p = &image.pixels[i * 4];
        band[i] = p[3] == 0.f || !std::isfinite(p[channel]) ? float(kTiffNodata) : p[channel];
    }
    return band;
}

/** Channel @p channel as bytes; with @p nodataZero, 0 where alpha is 0 and at least 1 elsewhere. */
std::vector<unsigned char> byteBand(const Image& image, int channel, bool nodataZero = false) {
    std::vector<unsigned char> band(std::size_t(image.width) * std::size_t(image.height));
    for (std::size_t i = 0; i < band.size(); ++i) {
        float v = image.pixels[i * 4 + std::size_t(channel)];
        if (!std::isfinite(v)) v = 0.f;
        v = std::clamp(v, 0.f, 1.f);
        if (channel != 3) v = linearToSrgb(v);  // alpha stays linear
        band[i] = static_cast<unsigned char>(std::lround(v * 255.f));
        if (nodataZero)
            band[i] = image.pixels[i * 4 + 3] == 0.f ? 0 : std::max<unsigned char>(band[i], 1);
    }
    return band;
}

/** True when some pixel's G or B differs from its R: a colour image, not one value a pixel. */
bool isColour(const Image& image) {
    for (std::size_t i = 0; i < image.pixels.size(); i += 4)
        if (image.pixels[i + 1] != image.pixels[i] || image.pixels[i + 2] != image.pixels[i])
            return true;
    return false;
}

int bandCount(TiffSamples samples) {
    return samples == TiffSamples::UInt8 ? 4 : 1;
}

/** Writes the bands and georeferencing into the created dataset; false on a GDAL failure. */
bool fill(GDALDatasetH dataset, const Image& image, const RasterMetadata* metadata,
          TiffSamples samples) {
    if (metadata) {
        std::array<double, 6> t = metadata->geoTransform;
        if (GDALSetGeoTransform(dataset, t.data()) != CE_None) return false;
        if (!metadata->crsWkt.empty() &&
            GDALSetProjection(dataset, metadata->crsWkt.c_str()) != CE_None)
            return false;
    }
    const int w = image.width, h = image.height;
    if (samples == TiffSamples::Float32) {
        GDALRasterBandH band = GDALGetRasterBand(dataset, 1);
        GDALSetRasterNoDataValue(band, kTiffNodata);
        if (metadata && !metadata->valueUnit.empty())
            GDALSetRasterUnitType(band, metadata->valueUnit.c_str());
        std::vector<float> values = floatBand(image, 0);
        return GDALRasterIO(band, GF_Write, 0, 0, w, h, values.data(), w, h, GDT_Float32, 0, 0) ==
               CE_None;
    }
    if (samples == TiffSamples::UInt8Gray) {
        GDALRasterBandH band = GDALGetRasterBand(dataset, 1);
        GDALSetRasterNoDataValue(band, 0.0);
        std::vector<unsigned char> bytes = byteBand(image, 0, true);
        return GDALRasterIO(band, GF_Write, 0, 0, w, h, bytes.data(), w, h, GDT_Byte, 0, 0) ==
               CE_None;
    }
    for (int channel = 0; channel < 4; ++channel) {
        std::vector<unsigned char> bytes = byteBand(image, channel);
        if (GDALRasterIO(GDALGetRasterBand(dataset, channel + 1), GF_Write, 0, 0, w, h,
                         bytes.data(), w, h, GDT_Byte, 0, 0) != CE_None)
            return false;
    }
    return true;
}

}  // namespace

void writeGeoTiff(const std::string& path, const Image& image, const RasterMetadata* metadata,
                  TiffSamples samples) {
    const ErrorContext where{.file = path};
    if (image.empty()) throw Error("nothing to write: the image is empty", where);
    ensureGdalRegistered();
    GdalMessages messages;
    GDALDriverH driver = GDALGetDriverByName("GTiff");
    if (!driver) throw Error("GDAL has no GeoTIFF driver", where);

    if (samples != TiffSamples::UInt8 && isColour(image))
        logWarning(path +
                   ": a colour image written as one band (its red channel); --tiff uint8 "
                   "or the saver's tiff=uint8 keeps the colour");
    std::vector<const char*> options = {"COMPRESS=DEFLATE", "TILED=YES"};
    if (samples == TiffSamples::UInt8)
        options.insert(options.end(), {"PHOTOMETRIC=RGB", "ALPHA=YES"});
    options.push_back(nullptr);
    struct Closer {
        void operator()(void* dataset) const { GDALClose(dataset); }
    };
    writeAtomically(path, [&](const std::string& temporary) {
        std::unique_ptr<void, Closer> dataset(
            GDALCreate(driver, temporary.c_str(), image.width, image.height, bandCount(samples),
                       samples == TiffSamples::Float32 ? GDT_Float32 : GDT_Byte,
                       const_cast<char**>(options.data())));
        if (!dataset) throw Error(messages.explain("GDAL cannot create the file"), where);
        const bool written = fill(dataset.get(), image, metadata, samples);
        dataset.reset();  // closes and flushes: its failures are reported through the handler
        if (!written || !messages.failures().empty())
            throw Error(messages.explain("writing the GeoTIFF failed"), where);
    });
}

}  // namespace gratin::readers
