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

/**
 * Band 1 into terrain.elevation at @p size (GDAL averages when decimating, leaving nodata out),
 * with its validity, the band's scale and offset, and the range of valid values.
 */
void readElevations(Terrain& terrain, GDALRasterBandH band, Size size, const GdalMessages& messages,
                    const std::string& path) {
    const Size file = terrain.fileSize;
    std::vector<float> values(std::size_t(size.width) * std::size_t(size.height));
    GDALRasterIOExtraArg resample;
    INIT_RASTERIO_EXTRA_ARG(resample);
    resample.eResampleAlg = size != file ? GRIORA_Average : GRIORA_NearestNeighbour;
    if (GDALRasterIOEx(band, GF_Read, 0, 0, file.width, file.height, values.data(), size.width,
                       size.height, GDT_Float32, 0, 0, &resample) != CE_None)
        fail(path, messages.explain("the elevations cannot be read (truncated or corrupt?)"));
    // The validity mask: GDAL's, from an alpha band or a mask file; a nodata value alone is
    // compared here (the same test, without GDAL's second pass over the raster), unless it is a
    // double that no float equals.
    const bool hasNodata = terrain.nodata.has_value();
    const double nodata = terrain.nodata.value_or(0.0);
    const int maskFlags = GDALGetMaskFlags(band);
    const bool nodataIsFloat = !hasNodata || double(float(nodata)) == nodata || std::isnan(nodata);
    std::vector<unsigned char> mask;
    if (!(maskFlags & GMF_ALL_VALID) && (maskFlags != GMF_NODATA || !nodataIsFloat)) {
        mask.resize(values.size());
        GDALRasterIOExtraArg nearest;
        INIT_RASTERIO_EXTRA_ARG(nearest);
        if (GDALRasterIOEx(GDALGetMaskBand(band), GF_Read, 0, 0, file.width, file.height,
                           mask.data(), size.width, size.height, GDT_Byte, 0, 0,
                           &nearest) != CE_None)
            fail(path, messages.explain("the nodata mask cannot be read"));
    }
    const float nodataValue = float(nodata);
    auto valid = [&](std::size_t i) {
        if (!mask.empty()) return mask[i] != 0;
        return !(hasNodata && values[i] == nodataValue);  // NaN: not finite, dropped below
    };
    // A driver may report a damaged block as a failure and still return CE_None: an error here.
    if (!messages.failures().empty())
        fail(path, messages.explain("the raster is damaged (truncated or corrupt?)"));

    int hasScale = 0, hasOffset = 0;
    const double scale = GDALGetRasterScale(band, &hasScale);
    const double offset = GDALGetRasterOffset(band, &hasOffset);
    const bool rescale = (hasScale && scale != 1.0) || (hasOffset && offset != 0.0);
    RasterMetadata& m = terrain.metadata;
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
}

/** Mirrors the image's rows (@p rows) or columns: a south-up or east-left raster made north-up. */
void mirror(Image& image, bool rows) {
    const int w = image.width, h = image.height;
    for (int y = 0; y < (rows ? h / 2 : h); ++y)
        for (int x = 0; x < (rows ? w : w / 2); ++x) {
            float* a = image.pixel(x, y);
            float* b = rows ? image.pixel(x, h - 1 - y) : image.pixel(w - 1 - x, y);
            std::swap_ranges(a, a + 4, b);
        }
}

/**
 * The raster's place: geotransform, CRS, cell size in metres; north-up (a south-up or east-left
 * raster is mirrored, its transform with it, since every shader takes row 0 as north); and the
 * elevation unit from the CRS when the band names none. Drivers answer a failed
 * GDALGetGeoTransform with the identity.
 */
void georeference(Terrain& terrain, GDALDatasetH dataset) {
    RasterMetadata& m = terrain.metadata;
    std::array<double, 6>& t = m.geoTransform;
    if (GDALGetGeoTransform(dataset, t.data()) != CE_None) {
        t = RasterMetadata{}.geoTransform;
        terrain.warnings.push_back("no georeferencing: cells of 1 unit, slopes in value units");
        return;
    }
    const Size file = terrain.fileSize;
    if (t[5] > 0.0) {  // south-up
        mirror(terrain.elevation, true);
        t[0] += file.height * t[2], t[3] += file.height * t[5], t[2] = -t[2], t[5] = -t[5];
    }
    if (t[1] < 0.0) {  // east-left
        mirror(terrain.elevation, false);
        t[0] += file.width * t[1], t[3] += file.width * t[4], t[1] = -t[1], t[4] = -t[4];
    }
    if (t[2] != 0.0 || t[4] != 0.0)
        terrain.warnings.push_back(
            "rotated geotransform: shaded as if north were up (directions turn with the grid)");

    const char* wkt = GDALGetProjectionRef(dataset);
    std::unique_ptr<void, SrsDeleter> srs;
    if (wkt && *wkt) {
        srs.reset(OSRNewSpatialReference(wkt));
        m.crsWkt = wkt;
    } else {
        terrain.warnings.push_back(
            "no coordinate reference system: the cell size is taken as metres");
    }
    const double centreLatitude = t[3] + 0.5 * file.width * t[4] + 0.5 * file.height * t[5];
    m.cellSizeMetres = cellSizeInMetres(t, srs.get(), centreLatitude);
    if (!srs) return;
    if (OSRIsGeographic(srs.get())) {
        // One cell size for the whole raster: east-west distances are those of its centre.
        const double radians = OSRGetAngularUnits(srs.get(), nullptr);
        const double north = t[3] * radians, south = (t[3] + file.height * t[5]) * radians;
        const double spread = std::abs(std::cos(north) - std::cos(south)) /
                              std::max(std::cos(centreLatitude * radians), 1e-6);
        if (spread > 0.02)
            terrain.warnings.push_back("the raster spans " +
                                       formatNumber(std::abs(file.height * t[5])) +
                                       " degrees of latitude: east-west cells differ by up to " +
                                       formatNumber(std::round(spread * 50.0)) +
                                       " % from the centre's size used for slopes");
    } else if (m.valueUnit.empty()) {
        // gdaldem's assumption too: elevations in the unit of the horizontal coordinates.
        const char* unitName = nullptr;
        const double metresPerUnit = OSRGetLinearUnits(srs.get(), const_cast<char**>(&unitName));
        if (metresPerUnit != 1.0) {
            m.zFactor = metresPerUnit;
            terrain.warnings.push_back(std::string("the band names no elevation unit: taken in ") +
                                       (unitName ? unitName : "the CRS's unit") + ", like x and y");
        }
    }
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
    messages.clear();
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
    // Bands interleaved by pixel are decoded together: band 1 of a block costs every band's
    // bytes (an 877-byte TIFF of 5,632 bands made GDAL decode 1.1 GB; found by fuzzing). Past
    // kMostBandsByPixel, that is refused even in small blocks: an 813-byte TIFF of 65,535 bands
    // in rows of 327 pixels had GDAL allocate and clear 42 MB for each read of its 327 values
    // (0.8 s natively, 2 s under ASan, timeouts while fuzzing; found by fuzzing).
    constexpr int kMostBandsByPixel = 1024;
    if (const char* interleave =
            GDALGetMetadataItem(dataset.get(), "INTERLEAVE", "IMAGE_STRUCTURE");
        bands > 1 && interleave && std::string_view(interleave) == "PIXEL") {
        int blockWidth = 0, blockHeight = 0;
        GDALGetBlockSize(band, &blockWidth, &blockHeight);
        const double block = double(blockWidth) * double(blockHeight) * double(bands) *
                             double(GDALGetDataTypeSizeBytes(GDALGetRasterDataType(band)));
        constexpr double kLargestBlock = 256.0 * 1024 * 1024;
        if (block > kLargestBlock)
            fail(path, std::to_string(bands) + " bands interleaved by pixel in blocks of " +
                           std::to_string(blockWidth) + " x " + std::to_string(blockHeight) +
                           ": reading band 1 would decode " +
                           std::to_string(std::uint64_t(block / (1024 * 1024))) +
                           " MiB a block (at most 256 MiB)");
        if (bands > kMostBandsByPixel)
            fail(path, std::to_string(bands) +
                           " bands interleaved by pixel: reading band 1 would decode " +
                           std::to_string(bands) + " samples for each of its values (at most " +
                           std::to_string(kMostBandsByPixel) + " bands interleaved by pixel)");
    }

    const int width = GDALGetRasterXSize(dataset.get());
    const int height = GDALGetRasterYSize(dataset.get());
    if (width <= 0 || height <= 0) fail(path, "the raster has no pixels");
    // A text grid holds each value as at least a digit and a separator. GDAL reads a cut one
    // line after line, going back over the lines before each missing one: minutes for a few
    // bytes that declare thousands of rows (found by fuzzing).
    const std::string shortName = GDALGetDriverShortName(driver);
    if (shortName == "AAIGrid" || shortName == "GRASSASCIIGrid") {  // (textGrid, below)
        const std::uint64_t needed = 2 * std::uint64_t(width) * std::uint64_t(height);
        const std::uint64_t size = std::filesystem::file_size(path);
        if (size < needed)
            fail(path, "the grid declares " + std::to_string(height) + " rows of " +
                           std::to_string(width) + " values (at least " + std::to_string(needed) +
                           " bytes as text), the file has " + std::to_string(size) +
                           ": it is cut short");
    }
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

    int hasNodata = 0;
    const double nodata = GDALGetRasterNoDataValue(band, &hasNodata);
    if (hasNodata) terrain.nodata = nodata;
    RasterMetadata& m = terrain.metadata;
    m.valueUnit = GDALGetRasterUnitType(band);
    m.zFactor = unitInMetres(m.valueUnit);
    // A text grid has no random access: GDAL samples a range by reading every row up to each
    // sampled one, again after each bad row (50 s for a 108 KB grid; found by fuzzing). Its
    // range waits for the whole read.
    const bool textGrid = shortName == "AAIGrid" || shortName == "GRASSASCIIGrid";
    if (!options.headerOnly) {
        readElevations(terrain, band, size, messages, path);
    } else if (double range[2];
               !textGrid && GDALComputeRasterMinMax(band, TRUE, range) == CE_None) {
        m.minValue = range[0], m.maxValue = range[1];  // from a sample of the raster
        terrain.rangeSampled = true;
    }

    georeference(terrain, dataset.get());
    // GDAL resamples the file's pixels uniformly into the decimated ones: each covers
    // width / size.width of them across (not exactly d when d does not divide the width).
    m = resampled(m, terrain.fileSize, size);
    return terrain;
}

std::string describeTerrain(const Terrain& terrain) {
    const RasterMetadata& m = terrain.metadata;
    std::ostringstream out;
    out << terrain.driver << ", " << terrain.fileSize.toString() << " " << terrain.sampleType;
    if (!terrain.elevation.empty() &&
        Size{terrain.elevation.width, terrain.elevation.height} != terrain.fileSize)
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
    if (terrain.elevation.empty() && !terrain.rangeSampled) {  // a text grid's header
        out << "values not read yet (a text grid is read in full)"
            << (m.valueUnit.empty() ? "" : ", unit " + m.valueUnit) << ", z-factor "
            << formatNumber(m.zFactor)
            << (terrain.nodata ? ", nodata " + formatNumber(*terrain.nodata) : std::string());
    } else if (terrain.elevation.empty()) {  // read with headerOnly: a sampled range
        out << "values about " << formatNumber(m.minValue) << " to " << formatNumber(m.maxValue)
            << (m.valueUnit.empty() ? "" : " " + m.valueUnit) << ", z-factor "
            << formatNumber(m.zFactor)
            << (terrain.nodata ? ", nodata " + formatNumber(*terrain.nodata) : std::string())
            << " (sampled; exact once read)";
    } else {
        out << "values " << formatNumber(m.minValue) << " to " << formatNumber(m.maxValue)
            << (m.valueUnit.empty() ? "" : " " + m.valueUnit) << ", z-factor "
            << formatNumber(m.zFactor) << "; ";
        const std::size_t total = std::size_t(terrain.elevation.width) * terrain.elevation.height;
        if (terrain.nodata) out << "nodata " << formatNumber(*terrain.nodata) << ", ";
        out << (total - terrain.validCount) << " of " << total << " pixels without data";
    }
    for (const std::string& w : terrain.warnings) out << "\nwarning: " << w;
    return out.str();
}

const std::vector<std::string>& terrainFileExtensions() {
    static const std::vector<std::string> extensions = {
        "tif", "tiff", "dem", "hgt", "asc", "bil", "flt", "img", "vrt", "dt0", "dt1", "dt2", "nc"};
    return extensions;
}

}  // namespace gratin::readers
