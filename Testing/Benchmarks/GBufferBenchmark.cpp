// The generic object node's g-buffer pass against VTK's own vtkPolyDataMapper drawing the same
// mesh (same points, normals and triangles) at the same size through the same camera, in the
// same run. Gratin draws in its EGL context, VTK in its GLX one (an X display is needed: Xvfb);
// both frames end with glFinish() in their own context.
//
//   gratin-bench-gbuffer [--mesh=FILE] [--size=WxH] [Google Benchmark options]
//
// The default mesh is the largest of the shared data (horse.ply, 96,966 triangles) at 1920x1080.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "BenchmarkContext.h"
#include "BuiltinRegistry.h"
#include "MeshBenchmarkSupport.h"
#include "VtkMeshWindow.h"
#include "gratin/engine/core/Graph.h"
#include "gratin/engine/gl/GpuTransfer.h"
#include "gratin/nodes/GenericObjectNode.h"
#include "gratin/readers/MeshReader.h"

using namespace gratin;

namespace {

using testing::coveredPixels;
using testing::EngineContextBack;
using testing::kGBufferFragment;
using testing::kGBufferVertex;
using testing::median;

struct Options {
    std::string mesh = (std::filesystem::path(GRATIN_SHARED_DATA_DIR) / "meshes" / "horse.ply")
                           .lexically_normal()
                           .string();
    Size size{1920, 1080};
};

/** @brief One object node in a graph, drawing @p options' mesh with one or two outputs. */
struct ObjectScene {
    Graph graph;
    nodes::GenericObjectNode* object = nullptr;

    ObjectScene(const Options& options, bool gbuffer) {
        graph.setDefaultOutputSize(options.size);
        auto node = testing::builtinRegistry().create(nodes::GenericObjectNode::kTypeId, 1);
        object = &dynamic_cast<nodes::GenericObjectNode&>(*node);
        object->setMeshFile(options.mesh);
        if (gbuffer) {
            object->setPortNames({}, {"normal", "position"});
            object->setSource(gl::ShaderStage::Vertex, kGBufferVertex);
            object->setSource(gl::ShaderStage::Fragment, kGBufferFragment);
        }
        graph.addNode(std::move(node), "object");
        if (graph.evaluate().failed) throw std::runtime_error(object->error());
    }
};

void BM_GratinObjectNode(benchmark::State& state, const Options& options, bool gbuffer) try {
    testing::benchmarkContext().makeCurrent();  // VTK's context may be current
    ObjectScene scene(options, gbuffer);
    glFinish();
    for (auto _ : state) {
        scene.graph.markDirty(scene.object->id());
        if (scene.graph.evaluate().executed != 1) state.SkipWithError("the node did not run");
        glFinish();
    }
    state.counters["triangles"] = double(scene.object->triangleCount());
    state.counters["covered"] = coveredPixels(*scene.object->outputTexture(0));
    state.counters["targets"] = scene.object->outputCount();
} catch (const std::exception& e) {
    state.SkipWithError(e.what());
}

/** @brief VTK drawing the same triangles and normals Gratin draws, through the camera its node
 *         framed them with; with @p meshVisible false, what a Render() costs besides the mesh. */
void runVtk(benchmark::State& state, const Options& options, bool meshVisible) try {
    testing::benchmarkContext().makeCurrent();
    const ObjectScene framing(options, false);
    const int gratinCovered = coveredPixels(*framing.object->outputTexture(0));
    const MeshData mesh = readers::readMesh(options.mesh);
    const EngineContextBack back;
    testing::benchmarkContext().releaseCurrent();  // libglvnd: GLX cannot go current over EGL
    testing::VtkMeshWindow window(mesh, options.size, framing.object->camera());
    window.setMeshVisible(meshVisible);
    window.renderAndFinish();
    for (auto _ : state) window.renderAndFinish();
    state.SetLabel(window.renderer());
    const int covered = window.coveredPixels();
    state.counters["covered"] = covered;
    if (!meshVisible) return;
    state.counters["triangles"] = double(mesh.indices.size() / 3);
    state.counters["targets"] = 1;
    // Only a comparison if both drew the same picture (rasterization rules may differ a little).
    if (std::abs(covered - gratinCovered) > options.size.width * options.size.height / 100)
        state.SkipWithError(("VTK covers " + std::to_string(covered) + " pixels, Gratin " +
                             std::to_string(gratinCovered) + ": not the same view")
                                .c_str());
} catch (const std::exception& e) {
    state.SkipWithError(e.what());
}

/**
 * @brief Frames of both Gratin variants and of VTK taken in turns, each timed alone (draw and
 *        glFinish(), context switches left out), so that all three see the same load when the
 *        machine is shared: the medians of their frame times, and the ratios to VTK's. The
 *        order rotates at every iteration, so none always comes first after a switch.
 */
void BM_GratinAndVtkInTurns(benchmark::State& state, const Options& options) try {
    using Clock = std::chrono::steady_clock;
    testing::benchmarkContext().makeCurrent();
    ObjectScene colour(options, false), gbuffer(options, true);
    const MeshData mesh = readers::readMesh(options.mesh);
    const EngineContextBack back;
    testing::benchmarkContext().releaseCurrent();
    testing::VtkMeshWindow window(mesh, options.size, colour.object->camera());
    enum { kColour, kGBuffer, kVtk };
    std::vector<double> times[3];
    bool engineCurrent = false;
    auto frame = [&](int which) {
        if ((which != kVtk) != engineCurrent) {  // switch contexts, outside the timing
            if (engineCurrent) {
                testing::benchmarkContext().releaseCurrent();
            } else {
                window.releaseCurrent();
                testing::benchmarkContext().makeCurrent();
            }
            engineCurrent = !engineCurrent;
        }
        const auto start = Clock::now();
        if (which == kVtk) {
            window.renderAndFinish();
        } else {
            ObjectScene& scene = which == kColour ? colour : gbuffer;
            scene.graph.markDirty(scene.object->id());
            if (scene.graph.evaluate().executed != 1) state.SkipWithError("the node did not run");
            glFinish();
        }
        const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
        times[which].push_back(seconds);
        return seconds;
    };
    int iteration = 0;
    for (auto _ : state) {
        double total = 0.0;
        for (int k = 0; k < 3; ++k) total += frame((k + iteration) % 3);
        ++iteration;
        state.SetIterationTime(total);
    }
    // VTK's window deletes its resources in its own context: leave the thread to it.
    if (engineCurrent) testing::benchmarkContext().releaseCurrent();
    const std::vector<double>& colourTimes = times[kColour];
    const std::vector<double>& gbufferTimes = times[kGBuffer];
    const std::vector<double>& vtkTimes = times[kVtk];
    const double vtk = median(vtkTimes);
    state.counters["vtk_ms"] = 1e3 * vtk;
    state.counters["gratin_1_target_ms"] = 1e3 * median(colourTimes);
    state.counters["gratin_gbuffer_ms"] = 1e3 * median(gbufferTimes);
    state.counters["gbuffer_to_vtk"] = median(gbufferTimes) / vtk;
    state.counters["1_target_to_vtk"] = median(colourTimes) / vtk;
} catch (const std::exception& e) {
    state.SkipWithError(e.what());
}

void BM_VtkPolyDataMapper(benchmark::State& state, const Options& options) {
    runVtk(state, options, true);
}

void BM_VtkFrameWithoutMesh(benchmark::State& state, const Options& options) {
    runVtk(state, options, false);
}

/** @brief Takes --mesh=FILE and --size=WxH out of argv; false (with a message) when invalid. */
bool parseOptions(int& argc, char** argv, Options& options) {
    std::vector<char*> rest{argv[0]};
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg.rfind("--mesh=", 0) == 0) {
            options.mesh = arg.substr(7);
        } else if (arg.rfind("--size=", 0) == 0) {
            if (std::sscanf(arg.c_str() + 7, "%dx%d", &options.size.width, &options.size.height) !=
                    2 ||
                !options.size.valid()) {
                std::fprintf(stderr, "gratin-bench-gbuffer: --size expects WxH, got '%s'\n",
                             arg.c_str() + 7);
                return false;
            }
        } else {
            rest.push_back(argv[i]);
        }
    }
    argc = int(rest.size());
    std::copy(rest.begin(), rest.end(), argv);
    if (!std::filesystem::exists(options.mesh)) {
        std::fprintf(stderr, "gratin-bench-gbuffer: no mesh file %s (give one with --mesh=FILE)\n",
                     options.mesh.c_str());
        return false;
    }
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    static Options options;
    if (!parseOptions(argc, argv, options)) return 2;
    benchmark::Initialize(&argc, argv);
    try {
        benchmark::AddCustomContext("gratin renderer", testing::benchmarkContext().description());
        benchmark::AddCustomContext("mesh", options.mesh);
        benchmark::AddCustomContext("size", options.size.toString());
        const std::string name = std::filesystem::path(options.mesh).filename().string();
        const std::string size = options.size.toString();
        benchmark::RegisterBenchmark(
            ("BM_GratinObjectNode/" + name + "/" + size + "/1_target").c_str(), BM_GratinObjectNode,
            options, false)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
        benchmark::RegisterBenchmark(
            ("BM_GratinObjectNode/" + name + "/" + size + "/gbuffer_2_targets").c_str(),
            BM_GratinObjectNode, options, true)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
        benchmark::RegisterBenchmark(("BM_VtkPolyDataMapper/" + name + "/" + size).c_str(),
                                     BM_VtkPolyDataMapper, options)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
        benchmark::RegisterBenchmark(("BM_GratinAndVtkInTurns/" + name + "/" + size).c_str(),
                                     BM_GratinAndVtkInTurns, options)
            ->Unit(benchmark::kMillisecond)
            ->UseManualTime();
        benchmark::RegisterBenchmark(("BM_VtkFrameWithoutMesh/" + name + "/" + size).c_str(),
                                     BM_VtkFrameWithoutMesh, options)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "gratin-bench-gbuffer: %s\n", e.what());
        return 1;
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
