// The terrain nodes on the shared DEMs: gdaldem's hillshade, slope and aspect computed by GDAL in
// this process (GDALDEMProcessing, the code behind the gdaldem program) and compared pixel by
// pixel with Gratin's node files; the other nodes checked for what they promise.
#include <gdal.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <vector>

#include "BuiltinRegistry.h"
#include "GlTestContext.h"
#include "SharedData.h"
#include "TempDir.h"
#include "TestRasters.h"
#include "gratin/engine/core/Graph.h"
#include "gratin/engine/core/Grouping.h"
#include "gratin/engine/generic/GenericNode.h"
#include "gratin/engine/gl/GpuTransfer.h"
#include "gratin/engine/io/ImageFile.h"
#include "gratin/nodes/TerrainLoaderNode.h"
#include "gratin/readers/TerrainReader.h"

using namespace gratin;
namespace fs = std::filesystem;

namespace {

/** The three DEMs of ../shared/data/terrain; the GeoTIFF also lives in Testing/Data. */
std::vector<fs::path> dems() {
    const fs::path shared = gratin::testing::sharedDataDir() / "terrain";
    return {shared / "SainteHelens.dem", shared / "crater_canyon_az.dem",
            fs::path(GRATIN_TEST_DATA_DIR) / "elev_vinschgau.tif"};
}

/** A band computed by gdaldem, and its nodata value. */
struct GdalRaster {
    int width = 0, height = 0;
    std::vector<float> values;
    double nodata = 0;
    float at(int x, int y) const { return values[std::size_t(y) * std::size_t(width) + x]; }
};

GdalRaster gdaldem(const fs::path& dem, const char* mode, std::vector<std::string> args) {
    GDALAllRegister();
    GdalRaster out;
    GDALDatasetH source = GDALOpen(dem.c_str(), GA_ReadOnly);
    if (!source) return out;
    if (GDALDatasetH result = gratin::testing::runGdaldem(source, mode, std::move(args))) {
        out.width = GDALGetRasterXSize(result);
        out.height = GDALGetRasterYSize(result);
        out.values.resize(std::size_t(out.width) * std::size_t(out.height));
        GDALRasterBandH band = GDALGetRasterBand(result, 1);
        out.nodata = GDALGetRasterNoDataValue(band, nullptr);
        if (GDALRasterIO(band, GF_Read, 0, 0, out.width, out.height, out.values.data(), out.width,
                         out.height, GDT_Float32, 0, 0) != CE_None)
            out.values.clear();
        GDALClose(result);
    }
    GDALClose(source);
    return out;
}

/** A terrain file node reading @p dem, added to @p graph as "dem". */
NodeId addDem(Graph& graph, const fs::path& dem) {
    auto loader = gratin::testing::builtinRegistry().create(nodes::TerrainLoaderNode::kTypeId, 1);
    loader->setSetting("file", dem.string());
    return graph.addNode(std::move(loader), "dem");
}

class TerrainTest : public ::testing::Test {
protected:
    void SetUp() override { GRATIN_REQUIRE_CONTEXT(); }

    /** Output @p port of a node of @p type fed by @p dem, after setting @p parameters. */
    Image shade(const fs::path& dem, const std::string& type,
                const std::vector<std::pair<std::string, std::string>>& parameters = {},
                int port = 0) {
        Graph graph;
        const NodeRegistry& registry = gratin::testing::builtinRegistry();
        const NodeId source = addDem(graph, dem);
        const NodeId node = graph.addNode(registry.create(type, 1), "shade");
        for (const auto& [name, value] : parameters)
            graph.node(node).parameters().setValueFromText(name, value);
        graph.connect(source, 0, node, 0);
        const EvaluationStats stats = graph.evaluate();
        EXPECT_EQ(stats.failed, 0) << graph.node(node).error() << graph.node(source).error();
        const gl::Texture2D* texture = graph.node(node).outputTexture(port);
        return texture ? gl::readbackImage(*texture) : Image();
    }
};

/** How far Gratin's output is from gdaldem's on the pixels both call valid. */
struct Agreement {
    std::size_t compared = 0;
    std::size_t maskMismatches = 0;  ///< valid in one, nodata in the other
    double maxDifference = 0;
};

/** @p skip(x, y) leaves pixels out of the comparison (none by default). */
template <class Difference>
Agreement compare(const Image& gratin, const GdalRaster& gdal, Difference difference,
                  const std::function<bool(int, int)>& skip = {}) {
    Agreement a;
    for (int y = 0; y < gdal.height; ++y)
        for (int x = 0; x < gdal.width; ++x) {
            if (skip && skip(x, y)) continue;
            const bool gdalValid = gdal.at(x, y) != float(gdal.nodata);
            const float* p = gratin.pixel(x, y);
            if (gdalValid != (p[3] != 0.f)) {
                ++a.maskMismatches;
                continue;
            }
            if (!gdalValid) continue;
            ++a.compared;
            a.maxDifference = std::max(a.maxDifference, difference(p[0], gdal.at(x, y)));
        }
    return a;
}

void report(const fs::path& dem, const char* what, const Agreement& a) {
    std::cout << dem.filename().string() << " " << what << ": " << a.compared
              << " pixels, max difference " << a.maxDifference << ", " << a.maskMismatches
              << " nodata mismatches\n";
}

}  // namespace

TEST_F(TerrainTest, HillshadeMatchesGdaldemWithinOneGreyLevel) {
    struct Light {
        const char* azimuth;
        const char* altitude;
        const char* z;
    };
    for (const fs::path& dem : dems()) {
        GRATIN_REQUIRE_SHARED_DATA(dem);
        for (const Light& light : {Light{"315", "45", "1"}, Light{"120", "30", "2.5"}}) {
            const GdalRaster gdal = gdaldem(
                dem, "hillshade", {"-az", light.azimuth, "-alt", light.altitude, "-z", light.z});
            ASSERT_FALSE(gdal.values.empty()) << dem;
            const Image ours = shade(
                dem, "gratin.terrain.hillshade",
                {{"azimuth", light.azimuth}, {"altitude", light.altitude}, {"zFactor", light.z}});
            ASSERT_EQ(ours.width, gdal.width);
            // Gratin's grey is gdaldem's byte as a colour: encoded to sRGB it is the byte.
            const Agreement a = compare(ours, gdal, [](float linear, float byte) {
                return std::abs(linearToSrgb(linear) * 255.0 - byte);
            });
            report(dem, "hillshade", a);
            EXPECT_GT(a.compared, std::size_t(gdal.width) * gdal.height / 2) << dem;
            EXPECT_EQ(a.maskMismatches, 0u) << dem;
            // The issue asks for 1 grey level; gdaldem's rounding to a byte is all there is.
            EXPECT_LE(a.maxDifference, 0.51) << dem << " azimuth " << light.azimuth;
        }
    }
}

TEST_F(TerrainTest, MultidirectionalHillshadeMatchesGdaldemWithinOneGreyLevel) {
    for (const fs::path& dem : dems()) {
        GRATIN_REQUIRE_SHARED_DATA(dem);
        const GdalRaster gdal = gdaldem(dem, "hillshade", {"-multidirectional", "-alt", "40"});
        ASSERT_FALSE(gdal.values.empty()) << dem;
        const Image ours = shade(dem, "gratin.terrain.multidirectional", {{"altitude", "40"}});
        const Agreement a = compare(ours, gdal, [](float linear, float byte) {
            return std::abs(linearToSrgb(linear) * 255.0 - byte);
        });
        report(dem, "multidirectional", a);
        ASSERT_EQ(ours.width, gdal.width);
        EXPECT_GT(a.compared, std::size_t(gdal.width) * gdal.height / 2) << dem;
        EXPECT_EQ(a.maskMismatches, 0u) << dem;
        EXPECT_LE(a.maxDifference, 0.51) << dem;
    }
}

TEST_F(TerrainTest, SlopeMatchesGdaldemWithinAHundredthOfADegree) {
    for (const fs::path& dem : dems()) {
        GRATIN_REQUIRE_SHARED_DATA(dem);
        const GdalRaster gdal = gdaldem(dem, "slope", {});
        ASSERT_FALSE(gdal.values.empty()) << dem;
        const Image ours = shade(dem, "gratin.terrain.slope");
        const Agreement a =
            compare(ours, gdal, [](float a, float b) { return std::abs(double(a) - b); });
        report(dem, "slope", a);
        EXPECT_EQ(a.maskMismatches, 0u) << dem;
        EXPECT_LE(a.maxDifference, 0.01) << dem;
        // Percent: 100 tan(slope).
        const GdalRaster percent = gdaldem(dem, "slope", {"-p"});
        const Image oursPercent = shade(dem, "gratin.terrain.slope", {{"percent", "true"}});
        const Agreement p =
            compare(oursPercent, percent, [](float a, float b) { return std::abs(double(a) - b); });
        EXPECT_LE(p.maxDifference, 0.01) << dem;
    }
}

TEST_F(TerrainTest, AspectMatchesGdaldemWithinAHundredthOfADegree) {
    for (const fs::path& dem : dems()) {
        GRATIN_REQUIRE_SHARED_DATA(dem);
        const GdalRaster gdal = gdaldem(dem, "aspect", {});
        ASSERT_FALSE(gdal.values.empty()) << dem;
        const Image ours = shade(dem, "gratin.terrain.aspect");
        // Flats have no aspect: nodata in both. Nearly flat pixels (slope under 0.1 degree) are
        // left out: there a float rounding of the elevations turns the aspect by more than
        // 0.01 degree. Only the Float32 DEM needs it (0.034 degree at worst on 132 such
        // pixels); on the Int16 ones the sums are exact and all pixels agree within 0.0002.
        const GdalRaster slope = gdaldem(dem, "slope", {});
        std::size_t nearlyFlat = 0;
        auto flat = [&](int x, int y) {
            const bool skip = slope.at(x, y) != float(slope.nodata) && slope.at(x, y) < 0.1f;
            nearlyFlat += skip;
            return skip;
        };
        // Angles: 359.999 and 0.001 are 0.002 apart.
        const Agreement a = compare(
            ours, gdal,
            [](float a, float b) {
                const double d = std::fmod(std::abs(double(a) - b), 360.0);
                return std::min(d, 360.0 - d);
            },
            flat);
        report(dem, "aspect", a);
        std::cout << "  " << nearlyFlat << " nearly flat pixels left out\n";
        EXPECT_EQ(a.maskMismatches, 0u) << dem;
        EXPECT_LE(a.maxDifference, 0.01) << dem;
    }
}

TEST_F(TerrainTest, EveryTerrainNodeShadesEveryDemAndKeepsNodataTransparent) {
    const char* types[] = {"gratin.terrain.hillshade", "gratin.terrain.multidirectional",
                           "gratin.terrain.slope",     "gratin.terrain.aspect",
                           "gratin.terrain.curvature", "gratin.terrain.skyview",
                           "gratin.terrain.tint",      "gratin.terrain.contours"};
    for (const fs::path& dem : dems()) {
        GRATIN_REQUIRE_SHARED_DATA(dem);
        const readers::Terrain terrain = readers::readTerrainFile(dem.string());
        for (const char* type : types) {
            const Image out = shade(dem, type);
            ASSERT_EQ(out.width, terrain.elevation.width) << type;
            std::size_t drawn = 0, leaks = 0;
            for (int y = 0; y < out.height; ++y)
                for (int x = 0; x < out.width; ++x) {
                    const float alpha = out.pixel(x, y)[3];
                    if (terrain.elevation.pixel(x, y)[3] == 0.f && alpha != 0.f) ++leaks;
                    if (alpha > 0.f) ++drawn;
                }
            EXPECT_EQ(leaks, 0u) << type << " on " << dem.filename();
            // Contour lines cover a part of the map; the others nearly all of it.
            const std::size_t expected = std::string(type).ends_with("contours")
                                             ? terrain.validCount / 50
                                             : terrain.validCount * 9 / 10;
            EXPECT_GT(drawn, expected) << type << " on " << dem.filename();
        }
    }
}

/** A DEM of @p f (x east, y north, metres) on @p cellX x @p cellY cells; south-up when asked. */
std::string writeField(const fs::path& dir, const std::string& name, int w, int h, double cellX,
                       double cellY, const std::function<double(double, double)>& f,
                       bool southUp = false, const char* unit = nullptr) {
    std::vector<float> values = gratin::testing::sampleField(w, h, cellX, cellY, f);
    double transform[6] = {0.0, cellX, 0.0, h * cellY, 0.0, -cellY};
    if (southUp) {
        for (int row = 0; row < h / 2; ++row)
            std::swap_ranges(values.begin() + row * w, values.begin() + (row + 1) * w,
                             values.begin() + (h - 1 - row) * w);
        transform[3] = 0.0, transform[5] = cellY;
    }
    const std::string path = (dir / name).string();
    EXPECT_TRUE(gratin::testing::writeTestRaster(path, {w, h, values, transform, 32632, unit}));
    return path;
}

TEST_F(TerrainTest, CurvatureOfQuadraticSurfacesIsTheirAnalyticValue) {
    // On quadratic surfaces the 3x3 differences are exact: a dome z = -(x^2 + y^2) / 200 has
    // profile curvature -2D = +0.01 /m (convex) and plan curvature 2E = -0.01 /m (contours
    // around a peak); a trough z = x^2 / 200, profile -0.01 (concave) and plan 0; a saddle
    // z = x y / 100 exercises the cross term F = 0.01: profile = plan = -2 F G H / (G^2 + H^2).
    gratin::testing::TempDir dir("terrain-curvature");
    struct Case {
        const char* name;
        std::function<double(double, double)> f;
        std::function<double(double, double)> profile, plan;
    };
    const double cx = 300, cy = 200;  // the surfaces' centre, off the sampled points
    auto saddle = [&](double x, double y) {
        const double G = (y - cy) / 100, H = (x - cx) / 100;
        return -2 * 0.01 * G * H / (G * G + H * H);
    };
    const Case cases[] = {
        {"dome.tif",
         [&](double x, double y) { return -((x - cx) * (x - cx) + (y - cy) * (y - cy)) / 200; },
         [](double, double) { return 0.01; }, [](double, double) { return -0.01; }},
        {"trough.tif", [&](double x, double) { return (x - cx) * (x - cx) / 200; },
         [](double, double) { return -0.01; }, [](double, double) { return 0.0; }},
        {"saddle.tif", [&](double x, double y) { return (x - cx) * (y - cy) / 100; }, saddle,
         saddle},
    };
    for (const Case& c : cases) {
        const std::string path = writeField(dir.path, c.name, 40, 30, 10, 10, c.f);
        const Image profile = shade(path, "gratin.terrain.curvature", {{"exaggerate", "1"}}, 0);
        const Image plan = shade(path, "gratin.terrain.curvature", {{"exaggerate", "1"}}, 1);
        for (int row = 2; row < 28; row += 5)
            for (int col = 2; col < 38; col += 5) {
                const double x = (col + 0.5) * 10, y = (30 - 1 - row + 0.5) * 10;
                if (std::abs(x - cx) < 1 || std::abs(y - cy) < 1) continue;  // flat there
                EXPECT_NEAR(profile.pixel(col, row)[0], c.profile(x, y), 2e-5) << c.name;
                EXPECT_NEAR(plan.pixel(col, row)[0], c.plan(x, y), 2e-5) << c.name;
            }
    }
}

TEST_F(TerrainTest, APlaneOnOblongCellsHasItsSlopeAndAspectNorthUpSouthUpAndInFeet) {
    // z = 0.1 x + 0.05 y rises to the east-north-east: slope atan(|(0.1, 0.05)|), downhill
    // towards azimuth 180 + atan2(0.1, 0.05) = 243.43 degrees; cells of 10 x 20 m.
    gratin::testing::TempDir dir("terrain-plane");
    const double slope = std::atan(std::hypot(0.1, 0.05)) * 180.0 / M_PI;
    const double aspect = 180.0 + std::atan2(0.1, 0.05) * 180.0 / M_PI;
    auto plane = [](double x, double y) { return 0.1 * x + 0.05 * y; };
    struct Case {
        const char* name;
        bool southUp;
        const char* unit;
        double metresPerUnit;
    };
    for (const Case& c :
         {Case{"north-up.tif", false, nullptr, 1.0}, Case{"south-up.tif", true, nullptr, 1.0},
          Case{"feet.tif", false, "ft", 0.3048}}) {
        // In feet the same ground is 1/0.3048 times higher in numbers.
        const std::string path = writeField(
            dir.path, c.name, 12, 9, 10, 20,
            [&](double x, double y) { return plane(x, y) / c.metresPerUnit; }, c.southUp, c.unit);
        const Image s = shade(path, "gratin.terrain.slope");
        const Image a = shade(path, "gratin.terrain.aspect");
        for (int row = 1; row < 8; ++row)
            for (int col = 1; col < 11; ++col) {
                EXPECT_NEAR(s.pixel(col, row)[0], slope, 1e-3) << c.name;
                EXPECT_NEAR(a.pixel(col, row)[0], aspect, 1e-3) << c.name;
            }
    }
}

TEST_F(TerrainTest, SkyViewFactorIsOneOnAPlaneAndLowInATrench) {
    gratin::testing::TempDir dir("terrain-skyview");
    const std::string path = (dir.path / "trench.asc").string();
    {
        // A trench 3 cells wide and 100 m deep in a plain, on 10 m cells.
        std::ofstream out(path);
        out << "ncols 41\nnrows 41\nxllcorner 0\nyllcorner 0\ncellsize 10\n";
        for (int row = 0; row < 41; ++row)
            for (int col = 0; col < 41; ++col)
                out << (std::abs(col - 20) <= 1 ? 0 : 100) << (col < 40 ? " " : "\n");
    }
    const Image svf = shade(path, "gratin.terrain.skyview", {{"directions", "32"}});
    EXPECT_NEAR(svf.pixel(5, 20)[0], 1.0, 1e-6);  // the plain sees the whole sky
    // The trench floor: walls 15 m away either side, 100 m high, seen across; along the
    // trench the sky is open. A narrow slot: well under half the sky.
    EXPECT_LT(svf.pixel(20, 20)[0], 0.45f);
    EXPECT_GT(svf.pixel(20, 20)[0], 0.05f);
}

TEST_F(TerrainTest, GeoreferencingTravelsThroughGroupsSaversAndExrFiles) {
    const fs::path dem = fs::path(GRATIN_TEST_DATA_DIR) / "elev_vinschgau.tif";
    const NodeRegistry& registry = gratin::testing::builtinRegistry();
    gratin::testing::TempDir dir("terrain-travel");
    const std::string exr = (dir.path / "dem.exr").string();
    const RasterMetadata original = readers::readTerrainFile(dem.string()).metadata;

    // DEM -> hillshade, grouped -> saver (EXR): the group's output and the saver keep the place;
    // the hillshade's values are its own (no unit, no elevation range).
    Graph graph;
    const NodeId source = addDem(graph, dem);
    const NodeId hillshade =
        graph.addNode(registry.create("gratin.terrain.hillshade", 1), "hillshade");
    graph.connect(source, 0, hillshade, 0);
    const NodeId group = groupNodes(graph, {hillshade}, "relief");
    auto saver = registry.create("gratin.image.save", 1);
    saver->setSetting("file", exr);
    const NodeId save = graph.addNode(std::move(saver), "save");
    graph.connect(group, 0, save, 0);
    ASSERT_EQ(graph.evaluate().failed, 0);
    const RasterMetadata place = derivedRaster(original, {252, 194}, {252, 194});
    EXPECT_EQ(place.geoTransform, original.geoTransform);
    EXPECT_EQ(place.valueUnit, "");
    EXPECT_EQ(place.maxValue, 1.0);
    ASSERT_NE(graph.node(group).outputMetadata(0), nullptr);
    EXPECT_EQ(*graph.node(group).outputMetadata(0), place);
    ASSERT_NE(graph.node(save).outputMetadata(0), nullptr);
    EXPECT_EQ(*graph.node(save).outputMetadata(0), place);
    const auto written = readExrMetadata(exr);
    ASSERT_TRUE(written.has_value());
    EXPECT_EQ(*written, place);

    // The elevation saved as EXR and read back by the image file node is georeferenced again: a
    // slope computed from it is the slope computed from the DEM (its cell size reached the
    // shader).
    const std::string elevation = (dir.path / "elevation.exr").string();
    auto saveElevation = registry.create("gratin.image.save", 1);
    saveElevation->setSetting("file", elevation);
    graph.connect(source, 0, graph.addNode(std::move(saveElevation), "save elevation"), 0);
    ASSERT_EQ(graph.evaluate().failed, 0);
    Graph again;
    auto image = registry.create("gratin.image.load", 1);
    image->setSetting("file", elevation);
    const NodeId reloaded = again.addNode(std::move(image), "dem");
    const NodeId slope = again.addNode(registry.create("gratin.terrain.slope", 1), "slope");
    again.connect(reloaded, 0, slope, 0);
    ASSERT_EQ(again.evaluate().failed, 0);
    ASSERT_NE(again.node(reloaded).outputMetadata(0), nullptr);
    EXPECT_EQ(again.node(reloaded).outputMetadata(0)->cellSizeMetres, original.cellSizeMetres);
    const Image fromExr = gl::readbackImage(*again.node(slope).outputTexture(0));
    const Image fromDem = shade(dem, "gratin.terrain.slope");
    EXPECT_EQ(fromExr.pixels, fromDem.pixels);
}

TEST_F(TerrainTest, AMapAtAnotherSizeIsRescaledAndA3dRenderIsNoMap) {
    const fs::path dem = fs::path(GRATIN_TEST_DATA_DIR) / "elev_vinschgau.tif";
    const NodeRegistry& registry = gratin::testing::builtinRegistry();
    Graph graph;
    const NodeId source = addDem(graph, dem);
    auto half = registry.create("gratin.terrain.hillshade", 1);
    half->setSizeOverride(Size{126, 97});
    const NodeId shade = graph.addNode(std::move(half), "half");
    graph.connect(source, 0, shade, 0);
    auto grid = registry.create("gratin.generic.grid", 1);
    auto& generic = dynamic_cast<GenericNode&>(*grid);
    generic.setPortNames({"dem"}, {"color"});
    const NodeId view = graph.addNode(std::move(grid), "3d");
    graph.connect(source, 0, view, 0);
    ASSERT_EQ(graph.evaluate().failed, 0);
    const RasterMetadata* m = graph.node(shade).outputMetadata(0);
    ASSERT_NE(m, nullptr);
    EXPECT_DOUBLE_EQ(m->geoTransform[1], 500.0);  // 250 m pixels, half as many
    EXPECT_DOUBLE_EQ(m->geoTransform[5], -500.0);
    EXPECT_DOUBLE_EQ(m->cellSizeMetres.y, 500.0);
    EXPECT_EQ(graph.node(view).outputMetadata(0), nullptr);
}
