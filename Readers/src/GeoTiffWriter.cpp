#include "gratin/readers/GeoTiffWriter.h"

#include <gdal.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <system_error>
#include <vector>

#include "GdalSupport.h"
#include "gratin/engine/core/Error.h"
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

std::vector<unsigned char> byteBand(const Image& image, int channel) {
    std::vector<unsigned char> band(std::size_t(image.width) * std::size_t(image.height));
    for (std::size_t i = 0; i < band.size(); ++i) {
        float v = image.pixels[i * 4 + std::size_t(channel)];
        if (!std::isfinite(v)) v = 0.f;
        v = std::clamp(v, 0.f, 1.f);
        if (channel != 3) v = linearToSrgb(v);  // alpha stays linear
        band[i] = static_cast<unsigned char>(std::lround(v * 255.f));
    }
    return band;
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

    const bool colour = samples == TiffSamples::UInt8;
    std::vector<const char*> options = {"COMPRESS=DEFLATE", "TILED=YES"};
    if (colour) options.insert(options.end(), {"PHOTOMETRIC=RGB", "ALPHA=YES"});
    options.push_back(nullptr);
    const std::string temporary = path + ".tmp-" + std::to_string(::getpid()) + ".tif";
    GDALDatasetH dataset =
        GDALCreate(driver, temporary.c_str(), image.width, image.height, colour ? 4 : 1,
                   colour ? GDT_Byte : GDT_Float32, const_cast<char**>(options.data()));
    if (!dataset) throw Error(messages.explain("GDAL cannot create the file"), where);
    const bool written = fill(dataset, image, metadata, samples);
    GDALClose(dataset);  // flushes: its failures are reported through the handler
    std::error_code ignored;
    if (!written || !messages.failures().empty()) {
        std::filesystem::remove(temporary, ignored);
        throw Error(messages.explain("writing the GeoTIFF failed"), where);
    }
    std::filesystem::rename(temporary, path, ignored);
    if (ignored) {
        std::filesystem::remove(temporary, ignored);
        throw Error("cannot move the written file into place", where);
    }
}

}  // namespace gratin::readers
