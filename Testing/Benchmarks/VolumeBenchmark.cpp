// The generic volume node's default composite ray marcher against VTK's own
// vtkGPUVolumeRayCastMapper drawing the same voxels through the same transfer function, camera,
// size, sample distance and opacity unit, in the same run. Gratin draws in its EGL context, VTK
// in its GLX one (an X display is needed: Xvfb); each frame ends with glFinish().
//
//   gratin-bench-volume [--volume=FILE] [--size=WxH] [--preset=NAME] [--samples=N]
//                       [--images=DIR] [Google Benchmark options]
//
// The default volume is the shared CT head (headsq, 64x64x93 int16) at 512x512 with the
// ct-skin-bone preset. --images writes both pictures and their difference (x4) as PNGs.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "BenchmarkContext.h"
#include "BuiltinRegistry.h"
#include "VtkVolumeWindow.h"
#include "gratin/engine/core/Graph.h"
#include "gratin/engine/gl/GpuTransfer.h"
#include "gratin/engine/io/ImageFile.h"
#include "gratin/nodes/TransferFunctionNode.h"
#include "gratin/nodes/VolumeNode.h"
#include "gratin/readers/VolumeReader.h"

using namespace gratin;

namespace {

struct Options {
    std::string volume =
        (std::filesystem::path(GRATIN_SHARED_DATA_DIR) / "volumes" / "headsq" / "quarter.nhdr")
            .lexically_normal()
            .string();
    Size size{512, 512};
    std::string preset = "ct-skin-bone";
    int samples = 2;
    std::string images;
};

/** @brief A transfer-function node feeding a volume node with the default (composite) shader. */
struct VolumeScene {
    Graph graph;
    nodes::VolumeNode* volume = nullptr;
    VolumeData data;
    testing::VolumeLook look;

    explicit VolumeScene(const Options& options) : data(readers::readVolume(options.volume)) {
        graph.setDefaultOutputSize(options.size);
        auto ramp = testing::builtinRegistry().create(nodes::TransferFunctionNode::kTypeId, 1);
        auto& tf = dynamic_cast<nodes::TransferFunctionNode&>(*ramp);
        tf.setPreset(options.preset);
        look.points = tf.points();
        auto node = testing::builtinRegistry().create(nodes::VolumeNode::kTypeId, 1);
        volume = &dynamic_cast<nodes::VolumeNode&>(*node);
        volume->setVolumeData(data);
        volume->setSamplesPerVoxel(options.samples);
        const float voxel = std::min({data.spacing.x, data.spacing.y, data.spacing.z});
        look.opacityUnit = voxel;
        look.stepSize = voxel / float(options.samples);
        graph.addNode(std::move(ramp), "ramp");
        graph.addNode(std::move(node), "volume");
        graph.connect(graph.findNode("ramp")->id(), 0, volume->id(), 0);
        if (graph.evaluate().failed) throw std::runtime_error(volume->error());
    }

    void frame(benchmark::State& state) {
        graph.markDirty(volume->id());
        if (graph.evaluate().executed != 1) state.SkipWithError("the volume node did not run");
        glFinish();
    }
};

/** @brief Makes the engine's context current again when it goes out of scope. */
struct EngineContextBack {
    ~EngineContextBack() { testing::benchmarkContext().makeCurrent(); }
};

double median(std::vector<double> values) {
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    return values[values.size() / 2];
}

void BM_GratinVolumeNode(benchmark::State& state, const Options& options) try {
    testing::benchmarkContext().makeCurrent();
    VolumeScene scene(options);
    for (auto _ : state) scene.frame(state);
} catch (const std::exception& e) {
    state.SkipWithError(e.what());
}

void BM_VtkGPUVolumeRayCastMapper(benchmark::State& state, const Options& options) try {
    testing::benchmarkContext().makeCurrent();
    const VolumeScene scene(options);
    const EngineContextBack back;
    testing::benchmarkContext().releaseCurrent();  // libglvnd: GLX cannot go current over EGL
    testing::VtkVolumeWindow window(scene.data, scene.look, options.size, scene.volume->camera());
    for (auto _ : state) window.renderAndFinish();
    state.SetLabel(window.renderer());
} catch (const std::exception& e) {
    state.SkipWithError(e.what());
}

/** @brief Per-channel RMSE of RGB between two pictures of the same size, and the fraction of
 *         pixels where either drew something. */
void compare(const Image& a, const Image& b, benchmark::State& state) {
    double sum = 0.0, worst = 0.0;
    std::size_t drawn = 0;
    for (std::size_t i = 0; i < a.pixels.size(); i += 4) {
        bool any = false;
        for (int c = 0; c < 3; ++c) {
            const double d = double(a.pixels[i + std::size_t(c)]) - b.pixels[i + std::size_t(c)];
            sum += d * d;
            worst = std::max(worst, std::abs(d));
            any = any || a.pixels[i + std::size_t(c)] > 0.004f ||
                  b.pixels[i + std::size_t(c)] > 0.004f;
        }
        drawn += any;
    }
    const double pixels = double(a.pixels.size() / 4);
    state.counters["rmse_rgb"] = std::sqrt(sum / (3.0 * pixels));
    state.counters["rmse_rgb_drawn"] = drawn ? std::sqrt(sum / (3.0 * double(drawn))) : 0.0;
    state.counters["max_diff"] = worst;
    state.counters["drawn"] = double(drawn) / pixels;
}

void writeImages(const Options& options, const Image& gratin, const Image& vtk) {
    if (options.images.empty()) return;
    std::filesystem::create_directories(options.images);
    Image difference(gratin.width, gratin.height), opaqueGratin = gratin, opaqueVtk = vtk;
    for (std::size_t i = 0; i < gratin.pixels.size(); i += 4) {
        for (std::size_t c = 0; c < 3; ++c)
            difference.pixels[i + c] =
                std::min(1.f, 4.f * std::abs(gratin.pixels[i + c] - vtk.pixels[i + c]));
        difference.pixels[i + 3] = opaqueGratin.pixels[i + 3] = opaqueVtk.pixels[i + 3] = 1.f;
    }
    // Both composite premultiplied colour over black: shown as they are, opaque.
    writePng(options.images + "/gratin.png", opaqueGratin);
    writePng(options.images + "/vtk.png", opaqueVtk);
    writePng(options.images + "/difference-x4.png", difference);
}

/**
 * @brief Frames of Gratin and VTK in turns, each timed alone (draw and glFinish(), context
 *        switches left out), the medians and their ratio; then both pictures compared.
 */
void BM_GratinAndVtkInTurns(benchmark::State& state, const Options& options) try {
    using Clock = std::chrono::steady_clock;
    testing::benchmarkContext().makeCurrent();
    VolumeScene scene(options);
    const Image gratin = gl::readbackImage(*scene.volume->outputTexture(0));
    const EngineContextBack back;
    testing::benchmarkContext().releaseCurrent();
    testing::VtkVolumeWindow window(scene.data, scene.look, options.size, scene.volume->camera());
    std::vector<double> times[2];
    bool engineCurrent = false;
    int iteration = 0;
    for (auto _ : state) {
        double total = 0.0;
        for (int k = 0; k < 2; ++k) {
            const bool vtk = (k + iteration) % 2 == 1;
            if (vtk == engineCurrent) {  // switch contexts, outside the timing
                if (engineCurrent) {
                    testing::benchmarkContext().releaseCurrent();
                } else {
                    window.releaseCurrent();
                    testing::benchmarkContext().makeCurrent();
                }
                engineCurrent = !engineCurrent;
            }
            const auto start = Clock::now();
            if (vtk)
                window.renderAndFinish();
            else
                scene.frame(state);
            const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
            times[vtk ? 1 : 0].push_back(seconds);
            total += seconds;
        }
        ++iteration;
        state.SetIterationTime(total);
    }
    if (engineCurrent) testing::benchmarkContext().releaseCurrent();
    const Image vtk = window.pixels();
    state.counters["gratin_ms"] = 1e3 * median(times[0]);
    state.counters["vtk_ms"] = 1e3 * median(times[1]);
    state.counters["gratin_to_vtk"] = median(times[0]) / median(times[1]);
    compare(gratin, vtk, state);
    writeImages(options, gratin, vtk);
    state.SetLabel(window.renderer());
} catch (const std::exception& e) {
    state.SkipWithError(e.what());
}

/** @brief Takes this benchmark's options out of argv; false (with a message) when invalid. */
bool parseOptions(int& argc, char** argv, Options& options) {
    std::vector<char*> rest{argv[0]};
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&](const char* key) {
            return arg.rfind(key, 0) == 0 ? std::optional(arg.substr(std::strlen(key)))
                                          : std::nullopt;
        };
        if (auto v = value("--volume=")) {
            options.volume = *v;
        } else if (auto s = value("--size=")) {
            if (std::sscanf(s->c_str(), "%dx%d", &options.size.width, &options.size.height) != 2 ||
                !options.size.valid()) {
                std::fprintf(stderr, "gratin-bench-volume: --size expects WxH, got '%s'\n",
                             s->c_str());
                return false;
            }
        } else if (auto p = value("--preset=")) {
            options.preset = *p;
        } else if (auto n = value("--samples=")) {
            options.samples = std::atoi(n->c_str());
        } else if (auto d = value("--images=")) {
            options.images = *d;
        } else {
            rest.push_back(argv[i]);
        }
    }
    argc = int(rest.size());
    std::copy(rest.begin(), rest.end(), argv);
    if (!std::filesystem::exists(options.volume)) {
        std::fprintf(stderr, "gratin-bench-volume: no volume %s (give one with --volume=FILE)\n",
                     options.volume.c_str());
        return false;
    }
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    static Options options;
    if (!parseOptions(argc, argv, options)) return 2;
    benchmark::Initialize(&argc, argv);
    benchmark::AddCustomContext("gratin renderer", testing::benchmarkContext().description());
    benchmark::AddCustomContext("volume", options.volume);
    benchmark::AddCustomContext("size", options.size.toString());
    benchmark::AddCustomContext("preset", options.preset);
    const std::string name =
        std::filesystem::path(options.volume).filename().string() + "/" + options.size.toString();
    benchmark::RegisterBenchmark(("BM_GratinVolumeNode/" + name).c_str(), BM_GratinVolumeNode,
                                 options)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("BM_VtkGPUVolumeRayCastMapper/" + name).c_str(),
                                 BM_VtkGPUVolumeRayCastMapper, options)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("BM_GratinAndVtkInTurns/" + name).c_str(), BM_GratinAndVtkInTurns,
                                 options)
        ->Unit(benchmark::kMillisecond)
        ->UseManualTime();
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
