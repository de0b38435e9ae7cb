// Relief shading: Gratin's hillshade, slope and multidirectional hillshade nodes against gdaldem
// (GDALDEMProcessing, the code of the gdaldem program, in this process) on the same DEM, in the
// same run: Sainte Helens as it is (327x468) and upsampled to 8192x8192. Gratin's time is split
// into what the issue asks about: GDAL I/O (reading the file), the upload, the three passes and
// the readback of the three results; gdaldem's into its compute alone (the DEM already in memory)
// and its whole run (reading the file each time, as the program does); GDAL's read of the band
// alone shows how much of Gratin's read is GDAL I/O.
#include <benchmark/benchmark.h>
#include <gdal.h>
#include <gdal_utils.h>

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "BenchmarkContext.h"
#include "BuiltinRegistry.h"
#include "TestRasters.h"
#include "gratin/engine/core/Graph.h"
#include "gratin/engine/gl/GpuTransfer.h"
#include "gratin/readers/TerrainReader.h"

namespace fs = std::filesystem;
using namespace gratin;

namespace {

const char* const kNodes[] = {"gratin.terrain.hillshade", "gratin.terrain.slope",
                              "gratin.terrain.multidirectional"};

/** The DEM at @p side pixels across (0: the file as it is), made once per size. */
const std::string& demFile(int side) {
    static std::map<int, std::string> files;
    GDALAllRegister();
    auto found = files.find(side);
    if (found != files.end()) return found->second;
    const std::string original = GRATIN_TEST_DATA_DIR "/SainteHelens.tif";
    if (side == 0) return files[side] = original;
    const std::string path =
        (fs::temp_directory_path() / ("gratin-bench-dem-" + std::to_string(side) + ".tif"))
            .string();
    if (!fs::exists(path)) {
        GDALDatasetH source = GDALOpen(original.c_str(), GA_ReadOnly);
        std::string size = std::to_string(side);
        std::vector<std::string> args = {"-outsize", size,  size,     "-r",
                                         "bilinear", "-ot", "Float32"};
        std::vector<char*> argv;
        for (std::string& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        GDALTranslateOptions* options = GDALTranslateOptionsNew(argv.data(), nullptr);
        GDALClose(GDALTranslate(path.c_str(), source, options, nullptr));
        GDALTranslateOptionsFree(options);
        GDALClose(source);
    }
    return files[side] = path;
}

/** gdaldem's three products from @p source (a file or a MEM copy), kept in memory. */
bool runThreeProducts(GDALDatasetH source) {
    struct Run {
        const char* mode;
        std::vector<std::string> args;
    };
    for (const Run& run :
         {Run{"hillshade", {}}, Run{"slope", {}}, Run{"hillshade", {"-multidirectional"}}}) {
        GDALDatasetH out = gratin::testing::runGdaldem(source, run.mode, run.args);
        if (!out) return false;
        GDALClose(out);
    }
    return true;
}

void BM_GdaldemWholeRun(benchmark::State& state) {
    const std::string& path = demFile(int(state.range(0)));
    for (auto _ : state) {
        GDALDatasetH source = GDALOpen(path.c_str(), GA_ReadOnly);
        const bool ok = source && runThreeProducts(source);
        if (source) GDALClose(source);
        if (!ok) return state.SkipWithError("gdaldem failed");
    }
}

void BM_GdaldemCompute(benchmark::State& state) {
    const std::string& path = demFile(int(state.range(0)));
    GDALDatasetH file = GDALOpen(path.c_str(), GA_ReadOnly);
    if (!file) return state.SkipWithError("cannot open the DEM");
    GDALDatasetH memory =
        GDALCreateCopy(GDALGetDriverByName("MEM"), "", file, FALSE, nullptr, nullptr, nullptr);
    GDALClose(file);
    bool ok = true;
    for (auto _ : state)
        if (!(ok = runThreeProducts(memory))) break;
    GDALClose(memory);
    if (!ok) state.SkipWithError("gdaldem failed");
}

/** The pipeline: a terrain file node feeding the three nodes. */
struct TerrainPipeline {
    Graph graph;
    NodeId loader;
    std::vector<NodeId> shaders;

    explicit TerrainPipeline(const std::string& path) {
        const NodeRegistry& registry = gratin::testing::builtinRegistry();
        auto node = registry.create("gratin.terrain.load", 1);
        node->setSetting("file", path);
        loader = graph.addNode(std::move(node), "dem");
        for (const char* type : kNodes) {
            shaders.push_back(graph.addNode(registry.create(type, 1), type));
            graph.connect(loader, 0, shaders.back(), 0);
        }
    }
    bool evaluate() { return graph.evaluate().failed == 0; }
    void readBack() {
        for (NodeId id : shaders)
            benchmark::DoNotOptimize(gl::readbackImage(*graph.node(id).outputTexture(0)).width);
    }
};

/** GDAL's part of the read alone: the band as floats, nothing else. */
void BM_GdalRead(benchmark::State& state) {
    const std::string& path = demFile(int(state.range(0)));
    for (auto _ : state) {
        GDALDatasetH file = GDALOpen(path.c_str(), GA_ReadOnly);
        if (!file) return state.SkipWithError("cannot open the DEM");
        const int w = GDALGetRasterXSize(file), h = GDALGetRasterYSize(file);
        std::vector<float> values(std::size_t(w) * std::size_t(h));
        const CPLErr read = GDALRasterIO(GDALGetRasterBand(file, 1), GF_Read, 0, 0, w, h,
                                         values.data(), w, h, GDT_Float32, 0, 0);
        GDALClose(file);
        if (read != CE_None) return state.SkipWithError("GDAL cannot read the DEM");
        benchmark::DoNotOptimize(values.data());
    }
}

void BM_GratinRead(benchmark::State& state) {
    const std::string& path = demFile(int(state.range(0)));
    for (auto _ : state) benchmark::DoNotOptimize(readers::readTerrainFile(path).validCount);
}

void BM_GratinUpload(benchmark::State& state) {
    gratin::testing::benchmarkContext();
    const readers::Terrain terrain = readers::readTerrainFile(demFile(int(state.range(0))));
    for (auto _ : state) {
        gl::Texture2D texture = gl::uploadImage(terrain.elevation);
        glFinish();
    }
}

void BM_GratinPasses(benchmark::State& state) {
    gratin::testing::benchmarkContext();
    TerrainPipeline pipeline(demFile(int(state.range(0))));
    if (!pipeline.evaluate()) return state.SkipWithError("the pipeline failed");
    float azimuth = 315.f;
    for (auto _ : state) {
        // A new light re-runs the hillshade; the other two are marked dirty the same way.
        azimuth = azimuth == 315.f ? 300.f : 315.f;
        pipeline.graph.node(pipeline.shaders[0])
            .parameters()
            .setValue("azimuth", {double(azimuth)});
        for (NodeId id : pipeline.shaders) pipeline.graph.markDirty(id);
        const EvaluationStats stats = pipeline.graph.evaluate();
        glFinish();
        if (stats.executed != 3 || stats.failed) return state.SkipWithError("not every pass ran");
    }
}

void BM_GratinReadback(benchmark::State& state) {
    gratin::testing::benchmarkContext();
    TerrainPipeline pipeline(demFile(int(state.range(0))));
    if (!pipeline.evaluate()) return state.SkipWithError("the pipeline failed");
    for (auto _ : state) pipeline.readBack();
}

void BM_GratinWholeRun(benchmark::State& state) {
    gratin::testing::benchmarkContext();
    const std::string& path = demFile(int(state.range(0)));
    for (auto _ : state) {
        TerrainPipeline pipeline(path);
        if (!pipeline.evaluate()) return state.SkipWithError("the pipeline failed");
        pipeline.readBack();
    }
}

void sizes(benchmark::internal::Benchmark* b) {
    b->Arg(0)->Arg(8192)->Unit(benchmark::kMillisecond)->UseRealTime();
}

}  // namespace

BENCHMARK(BM_GdaldemWholeRun)->Apply(sizes);
BENCHMARK(BM_GratinWholeRun)->Apply(sizes);
BENCHMARK(BM_GdaldemCompute)->Apply(sizes);
BENCHMARK(BM_GdalRead)->Apply(sizes);
BENCHMARK(BM_GratinRead)->Apply(sizes);
BENCHMARK(BM_GratinUpload)->Apply(sizes);
BENCHMARK(BM_GratinPasses)->Apply(sizes);
BENCHMARK(BM_GratinReadback)->Apply(sizes);
