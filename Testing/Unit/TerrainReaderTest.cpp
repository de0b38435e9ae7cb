#include <cpl_conv.h>
#include <gdal.h>
#include <gtest/gtest.h>
#include <ogr_srs_api.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <vector>

#include "SharedData.h"
#include "TempDir.h"
#include "TestRasters.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Log.h"
#include "gratin/engine/io/ImageFile.h"
#include "gratin/readers/GeoTiffWriter.h"
#include "gratin/readers/TerrainReader.h"

using namespace gratin;
using namespace gratin::readers;
namespace fs = std::filesystem;

namespace {

const std::string kVinschgau = std::string(GRATIN_TEST_DATA_DIR) + "/elev_vinschgau.tif";

fs::path sharedDem(const char* name) {
    return gratin::testing::sharedDataDir() / "terrain" / name;
}

/** A GeoTIFF of @p values (w x h, rows north first) written with GDAL, as a user's tool would. */
void writeTestTiff(const std::string& path, int w, int h, const std::vector<float>& values,
                   const double* transform, int epsg, const char* unit = nullptr,
                   const double* nodata = nullptr) {
    ASSERT_TRUE(
        gratin::testing::writeTestRaster(path, {w, h, values, transform, epsg, unit, nodata}));
}

std::string errorOf(const std::string& path, const TerrainOptions& options = {}) {
    try {
        readTerrainFile(path, options);
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

}  // namespace

TEST(TerrainReader, ReadsTheGeoTiffWithItsGeoreferencingAndNodata) {
    const Terrain t = readTerrainFile(kVinschgau);
    EXPECT_EQ(t.driver, "GTiff/GeoTIFF");
    EXPECT_EQ(t.fileSize, (Size{252, 194}));
    EXPECT_EQ(t.elevation.width, 252);
    const auto& g = t.metadata.geoTransform;
    EXPECT_DOUBLE_EQ(g[0], 598250.0);
    EXPECT_DOUBLE_EQ(g[1], 250.0);
    EXPECT_DOUBLE_EQ(g[3], 5193000.0);
    EXPECT_DOUBLE_EQ(g[5], -250.0);
    EXPECT_NE(t.metadata.crsWkt.find("WGS 84 / UTM zone 32N"), std::string::npos);
    EXPECT_DOUBLE_EQ(t.metadata.cellSizeMetres.x, 250.0);
    EXPECT_DOUBLE_EQ(t.metadata.cellSizeMetres.y, 250.0);
    // SOURCES.md: elevations 388 to 3863 m, nodata -3.4e38 outside the valley.
    EXPECT_NEAR(t.metadata.minValue, 388.0, 1.0);
    EXPECT_NEAR(t.metadata.maxValue, 3863.0, 1.0);
    ASSERT_TRUE(t.nodata.has_value());
    EXPECT_LT(*t.nodata, -1e38);
    EXPECT_EQ(t.validCount, 48888u - 445u);
    // Nodata pixels are transparent black; valid ones carry the elevation in R, G, B.
    std::size_t transparent = 0;
    for (int y = 0; y < t.elevation.height; ++y)
        for (int x = 0; x < t.elevation.width; ++x) {
            const float* p = t.elevation.pixel(x, y);
            if (p[3] == 0.f) {
                ++transparent;
                EXPECT_EQ(p[0], 0.f);
            } else {
                EXPECT_GE(p[0], 388.f - 1.f);
                EXPECT_EQ(p[0], p[1]);
            }
        }
    EXPECT_EQ(transparent, 445u);
    EXPECT_TRUE(t.warnings.empty());
    const std::string text = describeTerrain(t);
    EXPECT_NE(text.find("WGS 84 / UTM zone 32N"), std::string::npos) << text;
    EXPECT_NE(text.find("cell 250 x 250 m"), std::string::npos) << text;
}

TEST(TerrainReader, ReadsBothUsgsAsciiDems) {
    struct Case {
        const char* file;
        Size size;
        double originX, minValue, maxValue;
    };
    // Sizes and origins as gdalinfo reports them; ranges as SOURCES.md gives them.
    for (const Case& c : {Case{"SainteHelens.dem", {327, 468}, 557805.0, 682.0, 2543.0},
                          Case{"crater_canyon_az.dem", {387, 472}, 307545.0, 1666.0, 2089.0}}) {
        const fs::path path = sharedDem(c.file);
        GRATIN_REQUIRE_SHARED_DATA(path);
        const Terrain t = readTerrainFile(path.string());
        EXPECT_EQ(t.driver.substr(0, 8), "USGSDEM/") << c.file;
        EXPECT_EQ(t.fileSize, c.size) << c.file;
        EXPECT_DOUBLE_EQ(t.metadata.geoTransform[0], c.originX) << c.file;
        EXPECT_DOUBLE_EQ(t.metadata.cellSizeMetres.x, 30.0) << c.file;
        EXPECT_DOUBLE_EQ(t.metadata.minValue, c.minValue) << c.file;
        EXPECT_DOUBLE_EQ(t.metadata.maxValue, c.maxValue) << c.file;
        EXPECT_EQ(t.metadata.valueUnit, "m") << c.file;
        EXPECT_TRUE(t.metadata.georeferenced()) << c.file;
        // The 7.5-minute quads are not rectangles in UTM: their corners are nodata.
        EXPECT_LT(t.validCount, std::size_t(c.size.width) * c.size.height) << c.file;
    }
}

TEST(TerrainReader, GeographicCellsAreMetresAtTheRastersLatitude) {
    gratin::testing::TempDir dir("terrain-geographic");
    const std::string path = (dir.path / "geo.tif").string();
    // One arc-second cells centred on 45 degrees north (WGS 84).
    const double arcsec = 1.0 / 3600.0;
    const double transform[6] = {6.0, arcsec, 0.0, 45.0 + 5 * arcsec, 0.0, -arcsec};
    writeTestTiff(path, 10, 10, std::vector<float>(100, 500.f), transform, 4326);
    const Terrain t = readTerrainFile(path);
    // At 45 degrees on WGS 84: a degree of longitude is 78 847 m, of latitude 111 132 m.
    EXPECT_NEAR(t.metadata.cellSizeMetres.x, 78847.0 / 3600.0, 0.01);
    EXPECT_NEAR(t.metadata.cellSizeMetres.y, 111132.0 / 3600.0, 0.01);
    EXPECT_NE(describeTerrain(t).find("(geographic)"), std::string::npos);
}

TEST(TerrainReader, FeetGiveAZFactorAndTheScaleIsApplied) {
    gratin::testing::TempDir dir("terrain-feet");
    const std::string path = (dir.path / "feet.tif").string();
    const double transform[6] = {0, 10, 0, 0, 0, -10};
    writeTestTiff(path, 4, 4, std::vector<float>(16, 1000.f), transform, 32632, "ft");
    const Terrain t = readTerrainFile(path);
    EXPECT_EQ(t.metadata.valueUnit, "ft");
    EXPECT_DOUBLE_EQ(t.metadata.zFactor, 0.3048);
    EXPECT_EQ(t.elevation.pixel(0, 0)[0], 1000.f);  // values stay in the file's unit
}

TEST(TerrainReader, ASouthUpRasterIsMadeNorthUp) {
    gratin::testing::TempDir dir("terrain-south-up");
    const std::string path = (dir.path / "south-up.tif").string();
    // Row 0 of the file is the southern row (y grows downwards in the file: t[5] > 0).
    const double transform[6] = {1000.0, 10.0, 0.0, 2000.0, 0.0, 10.0};
    writeTestTiff(path, 2, 3, {1, 2, 3, 4, 5, 6}, transform, 32632);
    const Terrain t = readTerrainFile(path);
    EXPECT_EQ(t.elevation.pixel(0, 0)[0], 5.f);  // the northern row, now first
    EXPECT_EQ(t.elevation.pixel(1, 2)[0], 2.f);
    const auto& g = t.metadata.geoTransform;
    EXPECT_DOUBLE_EQ(g[3], 2030.0);  // the north edge
    EXPECT_DOUBLE_EQ(g[5], -10.0);
    EXPECT_DOUBLE_EQ(g[0], 1000.0);
    EXPECT_TRUE(t.warnings.empty());
}

TEST(TerrainReader, ElevationsWithoutAUnitTakeTheUnitOfAFeetCrs) {
    gratin::testing::TempDir dir("terrain-us-feet");
    const std::string path = (dir.path / "ftus.tif").string();
    const double transform[6] = {2000000.0, 3.0, 0.0, 500000.0, 0.0, -3.0};
    // NAD83 / California zone 5 (ftUS): x, y and, by gdaldem's assumption, z in US feet.
    writeTestTiff(path, 4, 4, std::vector<float>(16, 100.f), transform, 2229);
    const Terrain t = readTerrainFile(path);
    EXPECT_NEAR(t.metadata.cellSizeMetres.x, 3.0 * 1200.0 / 3937.0, 1e-9);
    EXPECT_NEAR(t.metadata.zFactor, 1200.0 / 3937.0, 1e-9);
    ASSERT_EQ(t.warnings.size(), 1u) << describeTerrain(t);
    EXPECT_NE(t.warnings[0].find("no elevation unit"), std::string::npos) << t.warnings[0];
}

TEST(TerrainReader, AGeographicRasterSpanningManyLatitudesSaysItsCellsVary) {
    gratin::testing::TempDir dir("terrain-wide");
    const std::string path = (dir.path / "wide.tif").string();
    const double transform[6] = {0.0, 1.0, 0.0, 60.0, 0.0, -1.0};  // 60 N to 20 N, 1-degree cells
    writeTestTiff(path, 4, 40, std::vector<float>(160, 1.f), transform, 4326);
    const Terrain t = readTerrainFile(path);
    ASSERT_EQ(t.warnings.size(), 1u);
    EXPECT_NE(t.warnings[0].find("spans 40 degrees of latitude"), std::string::npos)
        << t.warnings[0];
}

TEST(TerrainReader, ARasterWithoutGeoreferencingReadsWithUnitCellsAndAWarning) {
    gratin::testing::TempDir dir("terrain-plain");
    const std::string path = (dir.path / "plain.tif").string();
    writeTestTiff(path, 3, 2, {1, 2, 3, 4, 5, 6}, nullptr, 0);
    const Terrain t = readTerrainFile(path);
    EXPECT_FALSE(t.metadata.georeferenced());
    EXPECT_EQ(t.metadata.cellSizeMetres, glm::dvec2(1.0, 1.0));
    ASSERT_EQ(t.warnings.size(), 1u);
    EXPECT_NE(t.warnings[0].find("no georeferencing"), std::string::npos);
    EXPECT_EQ(t.elevation.pixel(2, 0)[0], 3.f);  // row 0 is the file's first (northern) row
    EXPECT_EQ(t.elevation.pixel(0, 1)[0], 4.f);
}

TEST(TerrainReader, ReadsAnEsriAsciiGridAndAnSrtmTile) {
    gratin::testing::TempDir dir("terrain-formats");
    const std::string asc = (dir.path / "grid.asc").string();
    std::ofstream(asc) << "ncols 3\nnrows 2\nxllcorner 1000\nyllcorner 2000\ncellsize 5\n"
                          "NODATA_value -9999\n10 20 30\n40 -9999 60\n";
    const Terrain grid = readTerrainFile(asc);
    EXPECT_EQ(grid.driver.substr(0, 4), "AAIG");
    EXPECT_DOUBLE_EQ(grid.metadata.geoTransform[3], 2010.0);  // top edge = yll + 2 rows
    EXPECT_EQ(grid.validCount, 5u);
    EXPECT_EQ(grid.elevation.pixel(1, 1)[3], 0.f);
    EXPECT_DOUBLE_EQ(grid.metadata.maxValue, 60.0);
    ASSERT_EQ(grid.warnings.size(), 1u);  // a transform but no CRS: metres assumed, said so
    EXPECT_NE(grid.warnings[0].find("no coordinate reference system"), std::string::npos);

    // SRTM 3 arc-second tile: 1201 x 1201 big-endian int16, the name gives the location.
    const std::string hgt = (dir.path / "N46E010.hgt").string();
    {
        std::ofstream out(hgt, std::ios::binary);
        for (int i = 0; i < 1201 * 1201; ++i) {
            const int v = 1000 + (i % 1201);  // rising eastward
            const char bytes[2] = {char(v >> 8), char(v & 0xff)};
            out.write(bytes, 2);
        }
    }
    const Terrain srtm = readTerrainFile(hgt);
    EXPECT_EQ(srtm.driver.substr(0, 8), "SRTMHGT/");
    EXPECT_EQ(srtm.fileSize, (Size{1201, 1201}));
    EXPECT_NEAR(srtm.metadata.geoTransform[3], 47.0, 1e-3);  // the tile spans 46 to 47 N
    EXPECT_EQ(srtm.elevation.pixel(5, 0)[0], 1005.f);
    // 3 arc-seconds at 46.5 N: about 64 m east-west, 93 m north-south.
    EXPECT_NEAR(srtm.metadata.cellSizeMetres.x, 64.0, 1.0);
    EXPECT_NEAR(srtm.metadata.cellSizeMetres.y, 92.6, 1.0);
}

TEST(TerrainReader, DecimationAveragesAndScalesTheGeotransform) {
    const Terrain full = readTerrainFile(kVinschgau);
    const Terrain half = readTerrainFile(kVinschgau, {.decimation = 2});
    EXPECT_EQ(half.elevation.width, 126);
    EXPECT_EQ(half.elevation.height, 97);
    EXPECT_DOUBLE_EQ(half.metadata.geoTransform[1], 500.0);
    EXPECT_DOUBLE_EQ(half.metadata.geoTransform[5], -500.0);
    EXPECT_DOUBLE_EQ(half.metadata.cellSizeMetres.x, 500.0);
    EXPECT_DOUBLE_EQ(half.metadata.geoTransform[0], full.metadata.geoTransform[0]);
    // Within the range of the full raster's values (an average, not garbage from nodata).
    EXPECT_GE(half.metadata.minValue, full.metadata.minValue - 1e-3);
    EXPECT_LE(half.metadata.maxValue, full.metadata.maxValue + 1e-3);
}

TEST(TerrainReader, ARasterLargerThanTheTextureLimitSaysTheLimitAndTheDecimation) {
    const std::string message = errorOf(kVinschgau, {.maxTextureSize = 100});
    EXPECT_NE(message.find("elev_vinschgau.tif"), std::string::npos) << message;
    EXPECT_NE(message.find("252x194"), std::string::npos) << message;
    EXPECT_NE(message.find("limit of 100"), std::string::npos) << message;
    EXPECT_NE(message.find("'decimation' to 3"), std::string::npos) << message;
    EXPECT_EQ(readTerrainFile(kVinschgau, {.decimation = 3, .maxTextureSize = 100}).elevation.width,
              84);
}

/** Bands interleaved by pixel are decoded together: a sparse GeoTIFF of 2,048 such bands
 *  (a few KB) would make GDAL decode 512 MiB to read band 1 (found by fuzzing). */
TEST(TerrainReader, ManyBandsInterleavedByPixelAreRefusedBeforeDecoding) {
    gratin::testing::TempDir dir("terrain-bands");
    const std::string path = (dir.path / "bands.tif").string();
    GDALAllRegister();
    char interleave[] = "INTERLEAVE=PIXEL", sparse[] = "SPARSE_OK=TRUE", tiled[] = "TILED=YES",
         across[] = "BLOCKXSIZE=256", down[] = "BLOCKYSIZE=256";
    char* options[] = {interleave, sparse, tiled, across, down, nullptr};
    GDALDatasetH created = GDALCreate(GDALGetDriverByName("GTiff"), path.c_str(), 256, 256, 2048,
                                      GDT_Float32, options);
    ASSERT_NE(created, nullptr);
    GDALClose(created);
    const std::string message = errorOf(path);
    EXPECT_NE(message.find("bands.tif"), std::string::npos) << message;
    EXPECT_NE(message.find("2048 bands interleaved by pixel"), std::string::npos) << message;
    EXPECT_NE(message.find("would decode 512 MiB a block"), std::string::npos) << message;
}

/** Past 1,024 bands interleaved by pixel, GDAL decodes so many samples for each value of band 1
 *  that even small blocks are slow: a fuzzed 813-byte TIFF of 65,535 Int16 bands in one row of
 *  327 pixels (kept in Bad/Fuzz/terrain-reader) had it allocate and clear 42 MB for each read,
 *  0.8 s natively and timeouts under ASan (found by fuzzing). 1,024 such bands still read. */
TEST(TerrainReader, MoreThan1024BandsInterleavedByPixelAreRefusedInBlocksOfAnySize) {
    const std::string fuzzed = std::string(GRATIN_TEST_DATA_DIR) +
                               "/Bad/Fuzz/terrain-reader/tiff-65535-bands-by-pixel.tif";
    for (const bool headerOnly : {true, false}) {
        const std::string message = errorOf(fuzzed, {.headerOnly = headerOnly});
        EXPECT_NE(message.find("tiff-65535-bands-by-pixel.tif"), std::string::npos) << message;
        EXPECT_NE(message.find("65535 bands interleaved by pixel: reading band 1 would decode "
                               "65535 samples for each of its values (at most 1024 bands "
                               "interleaved by pixel)"),
                  std::string::npos)
            << message;
    }

    gratin::testing::TempDir dir("terrain-bands-by-pixel");
    GDALAllRegister();
    char interleave[] = "INTERLEAVE=PIXEL", sparse[] = "SPARSE_OK=TRUE";
    char* options[] = {interleave, sparse, nullptr};
    for (const int bands : {1024, 1025}) {
        const std::string path = (dir.path / (std::to_string(bands) + ".tif")).string();
        GDALDatasetH created =
            GDALCreate(GDALGetDriverByName("GTiff"), path.c_str(), 8, 2, bands, GDT_Byte, options);
        ASSERT_NE(created, nullptr);
        GDALClose(created);
        if (bands == 1024) {
            const Terrain terrain = readTerrainFile(path);
            EXPECT_EQ(terrain.validCount, 16u);
        } else {
            EXPECT_NE(errorOf(path).find("1025 bands interleaved by pixel"), std::string::npos)
                << errorOf(path);
        }
    }
}

TEST(TerrainReader, BadFilesGetErrorsNamingTheFile) {
    gratin::testing::TempDir dir("terrain-bad");
    EXPECT_NE(errorOf((dir.path / "missing.tif").string()).find("no such file"), std::string::npos);
    const std::string text = (dir.path / "notes.tif").string();
    std::ofstream(text) << "not a raster at all\n";
    EXPECT_NE(errorOf(text).find("notes.tif"), std::string::npos);
    EXPECT_NE(errorOf(text).find("cannot read this file as a raster"), std::string::npos);

    const std::string empty = (dir.path / "nodata.tif").string();
    const double nodata = -9999;
    const double transform[6] = {0, 1, 0, 0, 0, -1};
    writeTestTiff(empty, 4, 4, std::vector<float>(16, -9999.f), transform, 32632, nullptr, &nodata);
    EXPECT_NE(errorOf(empty).find("every pixel is nodata (nodata value -9999)"), std::string::npos)
        << errorOf(empty);
}

/**
 * Reads @p count damaged copies of @p original, copy k made by @p damage(bytes, k): each read
 * either succeeds or throws an Error naming the file (no crash, no other exception). Returns how
 * many failed.
 */
int readDamagedCopies(const fs::path& original, int count,
                      const std::function<std::string(std::string, int)>& damage) {
    std::ifstream in(original, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    gratin::testing::TempDir dir("terrain-damaged");
    const std::string path = (dir.path / original.filename()).string();
    int failed = 0;
    for (int k = 0; k < count; ++k) {
        const std::string damaged = damage(bytes, k);
        std::ofstream(path, std::ios::binary | std::ios::trunc)
            .write(damaged.data(), std::streamsize(damaged.size()));
        try {
            readTerrainFile(path);
        } catch (const Error& e) {
            ++failed;
            EXPECT_NE(std::string(e.what()).find(original.filename().string()), std::string::npos)
                << e.what();
        }
    }
    return failed;
}

/** Every prefix of a file cut at @p cuts offsets fails: never a crash, never a silently short
 *  raster. */
void expectTruncationsFailCleanly(const fs::path& original, int cuts) {
    const int failed = readDamagedCopies(original, cuts, [cuts](std::string bytes, int k) {
        bytes.resize(bytes.size() * std::size_t(k) / std::size_t(cuts));
        return bytes;
    });
    EXPECT_EQ(failed, cuts) << original.filename() << ": some cut copies read without an error";
}

/** 16 bytes overwritten with garbage at @p count offsets, one copy each. */
int corruptAndRead(const fs::path& original, int count) {
    return readDamagedCopies(original, count, [count](std::string bytes, int k) {
        const std::size_t at = bytes.size() * std::size_t(k) / std::size_t(count);
        for (std::size_t i = at; i < std::min(bytes.size(), at + 16); ++i)
            bytes[i] = char(0xA5 ^ (i * 31));
        return bytes;
    });
}

TEST(TerrainReader, TruncatedFilesFailCleanlyAtManyOffsets) {
    expectTruncationsFailCleanly(kVinschgau, 60);
    for (const char* name : {"SainteHelens.dem", "crater_canyon_az.dem"}) {
        const fs::path path = sharedDem(name);
        GRATIN_REQUIRE_SHARED_DATA(path);
        expectTruncationsFailCleanly(path, 40);
    }
}

TEST(TerrainReader, CorruptedFilesReadOrFailCleanlyAtManyOffsets) {
    // Compressed tiles: most damage is detected (a corrupt deflate stream, a broken header);
    // damage inside raw samples cannot be and reads as other values.
    const int failed = corruptAndRead(std::string(GRATIN_TEST_DATA_DIR) + "/SainteHelens.tif", 80);
    EXPECT_GT(failed, 0);
    corruptAndRead(kVinschgau, 60);
    const fs::path dem = sharedDem("SainteHelens.dem");
    GRATIN_REQUIRE_SHARED_DATA(dem);
    corruptAndRead(dem, 40);
}

TEST(GeoTiffWriter, Float32RoundTripsValuesGeotransformCrsAndNodata) {
    const Terrain source = readTerrainFile(kVinschgau);
    gratin::testing::TempDir dir("geotiff-float");
    const std::string path = (dir.path / "copy.tif").string();
    writeGeoTiff(path, source.elevation, &source.metadata, TiffSamples::Float32);
    const Terrain back = readTerrainFile(path);
    EXPECT_EQ(back.metadata.geoTransform, source.metadata.geoTransform);
    OGRSpatialReferenceH a = OSRNewSpatialReference(source.metadata.crsWkt.c_str());
    OGRSpatialReferenceH b = OSRNewSpatialReference(back.metadata.crsWkt.c_str());
    EXPECT_TRUE(OSRIsSame(a, b));
    OSRDestroySpatialReference(a);
    OSRDestroySpatialReference(b);
    EXPECT_EQ(back.nodata, kTiffNodata);
    EXPECT_EQ(back.validCount, source.validCount);
    EXPECT_EQ(back.elevation.pixels, source.elevation.pixels);
    // Written to a temporary and renamed: nothing else is left in the folder.
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator()), 1);
}

TEST(GeoTiffWriter, Uint8IsSrgbRgbaWithATransparentAlphaBand) {
    Image image(2, 1);
    const float pixels[] = {0.5f, 0.f, 1.f, 1.f, 0.f, 0.f, 0.f, 0.f};
    image.pixels.assign(pixels, pixels + 8);
    gratin::testing::TempDir dir("geotiff-byte");
    const std::string path = (dir.path / "colour.tif").string();
    writeGeoTiff(path, image, nullptr, TiffSamples::UInt8);
    GDALDatasetH ds = GDALOpen(path.c_str(), GA_ReadOnly);
    ASSERT_NE(ds, nullptr);
    ASSERT_EQ(GDALGetRasterCount(ds), 4);
    EXPECT_EQ(GDALGetRasterColorInterpretation(GDALGetRasterBand(ds, 4)), GCI_AlphaBand);
    unsigned char bytes[2][4];
    for (int band = 1; band <= 4; ++band)
        for (int x = 0; x < 2; ++x)
            ASSERT_EQ(GDALRasterIO(GDALGetRasterBand(ds, band), GF_Read, x, 0, 1, 1,
                                   &bytes[x][band - 1], 1, 1, GDT_Byte, 0, 0),
                      CE_None);
    GDALClose(ds);
    EXPECT_EQ(bytes[0][0], std::lround(linearToSrgb(0.5f) * 255.f));  // 188: sRGB, as PNG
    EXPECT_EQ(bytes[0][2], 255);
    EXPECT_EQ(bytes[0][3], 255);
    EXPECT_EQ(bytes[1][3], 0);
}

TEST(GeoTiffWriter, Uint8GrayIsOneByteBandWithNodataZero) {
    Image image(3, 1);
    const float pixels[] = {0.5f, 0.5f, 0.5f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.7f, 0.7f, 0.7f, 0.f};
    image.pixels.assign(pixels, pixels + 12);
    gratin::testing::TempDir dir("geotiff-gray");
    const std::string path = (dir.path / "shade.tif").string();
    writeGeoTiff(path, image, nullptr, TiffSamples::UInt8Gray);
    GDALDatasetH ds = GDALOpen(path.c_str(), GA_ReadOnly);
    ASSERT_NE(ds, nullptr);
    ASSERT_EQ(GDALGetRasterCount(ds), 1);
    GDALRasterBandH band = GDALGetRasterBand(ds, 1);
    int hasNodata = 0;
    EXPECT_EQ(GDALGetRasterNoDataValue(band, &hasNodata), 0.0);
    EXPECT_TRUE(hasNodata);
    unsigned char bytes[3];
    ASSERT_EQ(GDALRasterIO(band, GF_Read, 0, 0, 3, 1, bytes, 3, 1, GDT_Byte, 0, 0), CE_None);
    GDALClose(ds);
    EXPECT_EQ(bytes[0], std::lround(linearToSrgb(0.5f) * 255.f));
    EXPECT_EQ(bytes[1], 1);  // valid black stays apart from nodata
    EXPECT_EQ(bytes[2], 0);  // transparent: nodata
}

TEST(GeoTiffWriter, AColourImageInOneBandIsWrittenWithAWarning) {
    Image image(1, 1);
    const float pixels[] = {1.f, 0.f, 0.f, 1.f};
    image.pixels.assign(pixels, pixels + 4);
    gratin::testing::TempDir dir("geotiff-colour-warning");
    std::vector<std::string> warnings;
    const LogSink previous = setLogSink([&](LogLevel level, const std::string& message) {
        if (level == LogLevel::Warning) warnings.push_back(message);
    });
    writeGeoTiff((dir.path / "red.tif").string(), image, nullptr, TiffSamples::Float32);
    setLogSink(previous);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("--tiff uint8"), std::string::npos) << warnings[0];
}

TEST(TerrainReader, HeaderOnlyGivesThePlaceWithoutThePixels) {
    const Terrain full = readTerrainFile(kVinschgau);
    const Terrain header = readTerrainFile(kVinschgau, {.headerOnly = true});
    EXPECT_TRUE(header.elevation.empty());
    EXPECT_EQ(header.metadata.geoTransform, full.metadata.geoTransform);
    EXPECT_EQ(header.metadata.crsWkt, full.metadata.crsWkt);
    EXPECT_EQ(header.metadata.cellSizeMetres, full.metadata.cellSizeMetres);
    EXPECT_GE(header.metadata.minValue, full.metadata.minValue);  // a sample of the values
    EXPECT_LE(header.metadata.maxValue, full.metadata.maxValue);
    EXPECT_NE(describeTerrain(header).find("values about"), std::string::npos);
}

/** GDAL samples a text grid's range by reading every row up to each sampled one, again after
 *  each bad row (a fuzzed 108 KB grid took 50 s, kept in Bad/Fuzz/terrain-reader): its header
 *  gives no range, the full read gives it. */
TEST(TerrainReader, ATextGridsHeaderLeavesItsRangeToTheFullRead) {
    gratin::testing::TempDir dir("text-grid-header");
    const std::string path = (dir.path / "rows.asc").string();
    {
        std::ofstream out(path);
        out << "ncols 8\nnrows 600\nxllcorner 0\nyllcorner 0\ncellsize 30\n";
        for (int row = 0; row < 600; ++row) out << "1 2 3 4 5 6 7 8\n";
    }
    const Terrain header = readTerrainFile(path, {.headerOnly = true});
    EXPECT_FALSE(header.rangeSampled);
    EXPECT_NE(describeTerrain(header).find("values not read yet"), std::string::npos)
        << describeTerrain(header);
    const Terrain full = readTerrainFile(path);
    EXPECT_EQ(full.metadata.minValue, 1.0);
    EXPECT_EQ(full.metadata.maxValue, 8.0);
}

TEST(GeoTiffWriter, AFailedWriteSaysWhereAndLeavesNothing) {
    gratin::testing::TempDir dir("geotiff-bad");
    const std::string path = (dir.path / "no-such-folder" / "out.tif").string();
    try {
        writeGeoTiff(path, Image(2, 2), nullptr, TiffSamples::Float32);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("out.tif"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(fs::is_empty(dir.path));
}

TEST(ExrMetadata, GeoreferencingRoundTripsThroughTheHeader) {
    const Terrain source = readTerrainFile(kVinschgau);
    gratin::testing::TempDir dir("exr-geo");
    const std::string path = (dir.path / "dem.exr").string();
    writeExr(path, {{"", source.elevation}}, &source.metadata);
    const auto back = readExrMetadata(path);
    ASSERT_TRUE(back.has_value());
    EXPECT_EQ(*back, source.metadata);
    const std::string plain = (dir.path / "plain.exr").string();
    writeExr(plain, {{"", source.elevation}});
    EXPECT_FALSE(readExrMetadata(plain).has_value());
}
