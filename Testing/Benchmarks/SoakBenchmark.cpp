// Soak: the animated example (flame.gratin) rendered frame after frame, as a long batch or a
// workbench left playing does. Reports the resident memory and the live GL objects after the
// first frame and after the last: a leak shows as growth (Documentation/reliability.md).
#include <benchmark/benchmark.h>

#include <chrono>

#include "BenchmarkContext.h"
#include "BuiltinRegistry.h"
#include "ProcessMemory.h"
#include "gratin/engine/core/Graph.h"
#include "gratin/engine/gl/GlObject.h"
#include "gratin/engine/io/PipelineFile.h"

using namespace gratin;
using gratin::testing::residentMiB;

namespace {

void BM_AnimatedExampleSoak(benchmark::State& state) {
    testing::benchmarkContext();
    const int frames = int(state.range(0));
    auto graph = loadPipeline(GRATIN_FLAME, testing::builtinRegistry());
    graph->setDefaultOutputSize({128, 128});
    double residentStart = 0.0, residentEnd = 0.0;
    long objectsStart = 0, objectsEnd = 0;
    double milliseconds = 0.0;
    for (auto _ : state) {
        const auto start = std::chrono::steady_clock::now();
        for (int frame = 0; frame < frames; ++frame) {
            graph->setFrame(frame % 100);
            if (graph->evaluate().failed != 0) {
                state.SkipWithError("a node failed");
                return;
            }
            glFinish();
            if (frame == 0) {
                residentStart = residentMiB();
                objectsStart = gl::liveGlObjects();
            }
        }
        milliseconds =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
        residentEnd = residentMiB();
        objectsEnd = gl::liveGlObjects();
    }
    state.counters["frames"] = frames;
    state.counters["rss_first_MiB"] = residentStart;
    state.counters["rss_last_MiB"] = residentEnd;
    state.counters["gl_objects_first"] = double(objectsStart);
    state.counters["gl_objects_last"] = double(objectsEnd);
    state.counters["ms_per_frame"] = milliseconds / frames;
}
BENCHMARK(BM_AnimatedExampleSoak)->Arg(100)->Arg(10000)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
