#include "gratin/readers/TerrainReader.h"

#include <gdal.h>
#include <ogr_srs_api.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <sstream>

#include "GdalSupport.h"
#include "gratin/engine/core/Error.h"
#include "gratin/readers/ReadCount.h"

namespace gratin::readers {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& message) {
    throw Error(message, ErrorContext{.file = path});
}

struct DatasetCloser {
    void operator()(void* dataset) const { GDALClose(dataset); }
};
using Dataset = std::unique_ptr<void, DatasetCloser>;

struct SrsDeleter {
    void operator()(void* srs) const { OSRDestroySpatialReference(srs); }
};

/** The elevation unit in metres, from the band's unit name; 1 when it names none we know. */
double unitInMetres(std::string unit) {
    std::transform(unit.begin(), unit.end(), unit.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    if (unit == "ft" || unit == "foot" || unit == "feet" || unit == "international foot")
        return 0.3048;
    if (unit == "us-ft" || unit == "us survey foot" || unit == "ftus") return 1200.0 / 3937.0;
    return 1.0;
}

/**
 * Size of a pixel on the ground in metres. Projected CRS: the geotransform's steps in the CRS's
 * linear unit. Geographic CRS: degrees along the parallel and the meridian, by the ellipsoid's
 * radii of curvature at latitude @p latitude (prime vertical N cos(phi), meridional M).
 */
glm::dvec2 cellSizeInMetres(const std::array<double, 6>& t, OGRSpatialReferenceH srs,
                            double latitude) {
    const double stepX = std::hypot(t[1], t[4]);
    const double stepY = std::hypot(t[2], t[5]);
    if (!srs) return {stepX, stepY};
    if (OSRIsGeographic(srs)) {
        OGRErr err = OGRERR_NONE;
        const double a = OSRGetSemiMajor(srs, &err);
        const double inverseFlattening = OSRGetInvFlattening(srs, &err);
        const double f = inverseFlattening > 0.0 ? 1.0 / inverseFlattening : 0.0;
        const double e2 = f * (2.0 - f);
        const double radiansPerUnit = OSRGetAngularUnits(srs, nullptr);
        const double phi = latitude * radiansPerUnit;
        const double w = 1.0 - e2 * std::sin(phi) * std::sin(phi);
        const double primeVertical = a / std::sqrt(w);
        const double meridional = a * (1.0 - e2) / (w * std::sqrt(w));
        return {stepX * radiansPerUnit * primeVertical * std::cos(phi),
                stepY * radiansPerUnit * meridional};
    }
    const double metresPerUnit = OSRGetLinearUnits(srs, nullptr);
    return {stepX * metresPerUnit, stepY * metresPerUnit};
}

std::string formatNumber(double value) {
    std::ostringstream out;
    out.precision(10);
    out << value;
    return out.str();
}

}  // namespace

Terrain readTerrainFile(const std::string& path, const TerrainOptions& options) {
    countFileRead();
    if (!std::filesystem::exists(path)) fail(path, "no such file");
    if (std::filesystem::is_directory(path)) fail(path, "a folder, not a raster file");
    if (options.decimation < 1)
        fail(path, "decimation " + std::to_string(options.decimation) + " is not at least 1");
    ensureGdalRegistered();
    GdalMessages messages;

    Dataset dataset(
        GDALOpenEx(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr));
    if (!dataset) fail(path, messages.explain("GDAL cannot read this file as a raster"));
    Terrain terrain;
    GDALDriverH driver = GDALGetDatasetDriver(dataset.get());
    terrain.driver =
        std::string(GDALGetDriverShortName(driver)) + "/" + GDALGetDriverLongName(driver);
    const int bands = GDALGetRasterCount(dataset.get());
    if (bands < 1) fail(path, "the raster has no band");
    if (bands > 1)
        terrain.warnings.push_back("band 1 of " + std::to_string(bands) + " read as elevation");
    GDALRasterBandH band = GDALGetRasterBand(dataset.get(), 1);
    terrain.sampleType = GDALGetDataTypeName(GDALGetRasterDataType(band));

    const int width = GDALGetRasterXSize(dataset.get());
    const int height = GDALGetRasterYSize(dataset.get());
    if (width <= 0 || height <= 0) fail(path, "the raster has no pixels");
    terrain.fileSize = {width, height};
    const int d = options.decimation;
    const Size size{(width + d - 1) / d, (height + d - 1) / d};
    if (std::max(size.width, size.height) > options.maxTextureSize) {
        const int needed =
            (std::max(width, height) + options.maxTextureSize - 1) / options.maxTextureSize;
        fail(path,
             "the raster is " + terrain.fileSize.toString() +
                 (d > 1 ? " (" + size.toString() + " with decimation " + std::to_string(d) + ")"
                        : std::string()) +
                 ", larger than the GPU's texture limit of " +
                 std::to_string(options.maxTextureSize) + " pixels a side: set 'decimation' to " +
                 std::to_string(needed) + " or more");
    }

    // The values, averaged by GDAL when decimating (it leaves nodata out of the averages).
    std::vector<float> values(std::size_t(size.width) * std::size_t(size.height));
    GDALRasterIOExtraArg resample;
    INIT_RASTERIO_EXTRA_ARG(resample);
    resample.eResampleAlg = d > 1 ? GRIORA_Average : GRIORA_NearestNeighbour;
    if (GDALRasterIOEx(band, GF_Read, 0, 0, width, height, values.data(), size.width, size.height,
                       GDT_Float32, 0, 0, &resample) != CE_None)
        fail(path, messages.explain("the elevations cannot be read (truncated or corrupt?)"));
    int hasNodata = 0;
    const double nodata = GDALGetRasterNoDataValue(band, &hasNodata);
    // The validity mask: GDAL's, from an alpha band or a mask file; a nodata value alone is
    // compared here (the same test, without GDAL's second pass over the raster).
    const int maskFlags = GDALGetMaskFlags(band);
    std::vector<unsigned char> mask;
    if (!(maskFlags & GMF_ALL_VALID) && maskFlags != GMF_NODATA) {
        mask.resize(values.size());
        GDALRasterIOExtraArg nearest;
        INIT_RASTERIO_EXTRA_ARG(nearest);
        if (GDALRasterIOEx(GDALGetMaskBand(band), GF_Read, 0, 0, width, height, mask.data(),
                           size.width, size.height, GDT_Byte, 0, 0, &nearest) != CE_None)
            fail(path, messages.explain("the nodata mask cannot be read"));
    }
    const float nodataValue = float(nodata);
    auto valid = [&](std::size_t i) {
        if (!mask.empty()) return mask[i] != 0;
        return !(hasNodata && values[i] == nodataValue);
    };
    // Drivers may report a short read only as a warning; GDAL's failures are errors here.
    if (!messages.failures().empty())
        fail(path, messages.explain("the raster is damaged (truncated or corrupt?)"));

    if (hasNodata) terrain.nodata = nodata;
    int hasScale = 0, hasOffset = 0;
    const double scale = GDALGetRasterScale(band, &hasScale);
    const double offset = GDALGetRasterOffset(band, &hasOffset);
    const bool rescale = (hasScale && scale != 1.0) || (hasOffset && offset != 0.0);

    RasterMetadata& m = terrain.metadata;
    m.valueUnit = GDALGetRasterUnitType(band);
    m.zFactor = unitInMetres(m.valueUnit);
    m.minValue = std::numeric_limits<double>::infinity();
    m.maxValue = -std::numeric_limits<double>::infinity();
    terrain.elevation = Image(size.width, size.height);
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x) {
            const std::size_t i = std::size_t(y) * std::size_t(size.width) + std::size_t(x);
            double v = values[i];
            if (rescale) v = v * scale + offset;
            float* out = terrain.elevation.pixel(x, y);
            if (!valid(i) || !std::isfinite(v)) continue;  // stays (0, 0, 0, 0)
            out[0] = out[1] = out[2] = float(v);
            out[3] = 1.f;
            ++terrain.validCount;
            m.minValue = std::min(m.minValue, v);
            m.maxValue = std::max(m.maxValue, v);
        }
    if (terrain.validCount == 0)
        fail(path,
             "every pixel is nodata" +
                 (hasNodata ? " (nodata value " + formatNumber(nodata) + ")" : std::string()));

    // Georeferencing. Drivers answer a failed GDALGetGeoTransform with the identity.
    std::array<double, 6>& t = m.geoTransform;
    const bool hasTransform = GDALGetGeoTransform(dataset.get(), t.data()) == CE_None;
    const char* wkt = GDALGetProjectionRef(dataset.get());
    std::unique_ptr<void, SrsDeleter> srs;
    if (wkt && *wkt) {
        srs.reset(OSRNewSpatialReference(wkt));
        m.crsWkt = wkt;
    }
    if (!hasTransform) {
        t = RasterMetadata{}.geoTransform;
        m.crsWkt.clear();
        terrain.warnings.push_back("no georeferencing: cells of 1 unit, slopes in value units");
    } else {
        if (!srs)
            terrain.warnings.push_back(
                "no coordinate reference system: the cell size is taken as metres");
        const double centreLatitude = t[3] + 0.5 * width * t[4] + 0.5 * height * t[5];
        m.cellSizeMetres = cellSizeInMetres(t, srs.get(), centreLatitude);
    }
    // A decimated pixel covers d (or, at the last one, fewer) pixels of the file.
    const double sx = double(width) / size.width, sy = double(height) / size.height;
    t[1] *= sx, t[4] *= sx, t[2] *= sy, t[5] *= sy;
    m.cellSizeMetres *= glm::dvec2(sx, sy);
    return terrain;
}

std::string describeTerrain(const Terrain& terrain) {
    const RasterMetadata& m = terrain.metadata;
    std::ostringstream out;
    out << terrain.driver << ", " << terrain.fileSize.toString() << " " << terrain.sampleType;
    if (terrain.elevation.width != terrain.fileSize.width)
        out << ", read as " << terrain.elevation.width << "x" << terrain.elevation.height;
    out << "\n";
    if (m.georeferenced()) {
        std::unique_ptr<void, SrsDeleter> srs(OSRNewSpatialReference(m.crsWkt.c_str()));
        const char* name = srs ? OSRGetName(srs.get()) : nullptr;
        out << "CRS: " << (name ? name : "unnamed")
            << (srs && OSRIsGeographic(srs.get()) ? " (geographic)" : "") << "\n";
    } else {
        out << "CRS: none\n";
    }
    const auto& t = m.geoTransform;
    out << "origin (" << formatNumber(t[0]) << ", " << formatNumber(t[3]) << "), pixel "
        << formatNumber(t[1]) << " x " << formatNumber(t[5]) << "; cell "
        << formatNumber(m.cellSizeMetres.x) << " x " << formatNumber(m.cellSizeMetres.y) << " m\n";
    out << "values " << formatNumber(m.minValue) << " to " << formatNumber(m.maxValue)
        << (m.valueUnit.empty() ? "" : " " + m.valueUnit) << ", z-factor "
        << formatNumber(m.zFactor) << "; ";
    const std::size_t total = std::size_t(terrain.elevation.width) * terrain.elevation.height;
    if (terrain.nodata) out << "nodata " << formatNumber(*terrain.nodata) << ", ";
    out << (total - terrain.validCount) << " of " << total << " pixels without data";
    for (const std::string& w : terrain.warnings) out << "\nwarning: " << w;
    return out.str();
}

const std::vector<std::string>& terrainFileExtensions() {
    static const std::vector<std::string> extensions = {
        "tif", "tiff", "dem", "hgt", "asc", "bil", "flt", "img", "vrt", "dt0", "dt1", "dt2", "nc"};
    return extensions;
}

}  // namespace gratin::readers
