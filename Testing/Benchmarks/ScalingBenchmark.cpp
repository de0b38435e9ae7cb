// How Gratin's costs grow with the graph (plot_scaling.py draws them in performance.md):
// - evaluation time and peak texture memory against the node count, for chains and random DAGs,
//   with every output kept (the workbench) and with transient outputs (batch renders);
// - re-evaluation after one edit against the graph's size: the edited node's own list.
// Each node is one full-screen pass (a generic image node); the counters are per evaluation.
#include <benchmark/benchmark.h>

#include <random>

#include "BenchmarkContext.h"
#include "BuiltinRegistry.h"
#include "gratin/engine/core/Graph.h"
#include "gratin/engine/generic/GenericImageNode.h"
#include "gratin/engine/gl/TextureMemory.h"

using namespace gratin;

namespace {

/** A pass reading @p inputs (0 to 2): their mean, darkened, plus its 'gain'. */
NodeId addPass(Graph& graph, int inputs) {
    auto node = gratin::testing::builtinRegistry().create(GenericImageNode::kTypeId,
                                                          GenericImageNode::kVersion);
    auto& image = dynamic_cast<GenericImageNode&>(*node);
    std::vector<std::string> names;
    std::string body = "void main() { o = vec4(texcoord, 0.5, 1.0)";
    for (int i = 0; i < inputs; ++i) {
        names.push_back("in" + std::to_string(i));
        body += " + texture(" + names.back() + ", texcoord)";
    }
    body += "; o = o * (0.9 / float(" + std::to_string(inputs + 1) + ")) + vec4(gain); }\n";
    image.setPortNames(std::move(names), {"o"});
    Parameter gain("gain", ParameterType::Float);
    gain.setDefault({0.01});
    image.addUserParameter(gain);
    image.setSource(gl::ShaderStage::Fragment, body);
    return graph.addNode(std::move(node));
}

enum class Shape { Chain, RandomDag };

/** @p count passes: a chain, or a DAG where each node reads one or two of the 8 nodes before
 *  it (a fixed seed), so that several outputs are alive at once. Returns the ids in order. */
std::vector<NodeId> build(Graph& graph, Shape shape, int count) {
    std::mt19937 random(7);
    std::vector<NodeId> ids;
    for (int i = 0; i < count; ++i) {
        const int inputs = i == 0 ? 0 : shape == Shape::Chain ? 1 : 1 + int(random() % 2);
        ids.push_back(addPass(graph, inputs));
        for (int port = 0; port < inputs; ++port) {
            const int back = port == 0 || shape == Shape::Chain ? 1 : 1 + int(random() % 8);
            graph.connect(ids[std::size_t(std::max(0, i - back))], 0, ids.back(), port);
        }
    }
    return ids;
}

/** range(0) nodes of range(1)^2 pixels (range(2) x range(1) when given), range(3): transient. */
void BM_Evaluate(benchmark::State& state, Shape shape) {
    gratin::testing::benchmarkContext();
    const int count = int(state.range(0));
    const Size size{int(state.range(1)), int(state.range(2))};
    const bool transient = state.range(3) != 0;
    const std::size_t before = gl::liveTextureBytes();
    std::size_t peak = 0;
    {
        Graph graph;
        graph.setDefaultOutputSize(size);
        const std::vector<NodeId> ids = build(graph, shape, count);
        graph.setTransientOutputs(transient, {ids.back()});
        gl::resetPeakTextureBytes();
        graph.evaluate();  // compiles every pass: not timed
        glFinish();
        for (auto _ : state) {
            graph.markDirty(ids.front());
            if (graph.evaluate().executed != count) state.SkipWithError("not every node ran");
            glFinish();
        }
        peak = gl::peakTextureBytes() - before;
        graph.releaseGpuResources();
    }
    state.counters["nodes"] = count;
    state.counters["pixels"] = double(size.width) * size.height;
    state.counters["peak_MB"] = double(peak) / (1 << 20);
    state.counters["transient"] = transient;
}

/** Re-evaluation after an edit of the last node (its list: itself) or of the first (all), in a
 *  chain of range(0) nodes at 64^2. */
void BM_EditOne(benchmark::State& state, bool last) {
    gratin::testing::benchmarkContext();
    const int count = int(state.range(0));
    Graph graph;
    graph.setDefaultOutputSize({64, 64});
    const std::vector<NodeId> ids = build(graph, Shape::Chain, count);
    graph.evaluate();
    glFinish();
    Node& edited = graph.node(last ? ids.back() : ids.front());
    double gain = 0.0;
    for (auto _ : state) {
        gain = gain == 0.0 ? 0.02 : 0.0;
        edited.parameters().setValue("gain", {gain});
        if (graph.evaluate().executed != (last ? 1 : count)) state.SkipWithError("wrong runs");
        glFinish();
    }
    state.counters["nodes"] = count;
    graph.releaseGpuResources();
}

void evaluateArgs(benchmark::internal::Benchmark* b) {
    for (int count : {10, 30, 100, 300, 1000})
        for (int transient : {0, 1}) b->Args({count, 256, 256, transient});
    // The goal of transient outputs: 1,000 nodes at 1080p in well under 1 GB (kept: 33 GB).
    b->Args({1000, 1920, 1080, 1});
    b->Args({30, 1920, 1080, 0});
    b->Args({30, 1920, 1080, 1});
}

}  // namespace

BENCHMARK_CAPTURE(BM_Evaluate, chain, Shape::Chain)
    ->Apply(evaluateArgs)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Evaluate, randomDag, Shape::RandomDag)
    ->Apply(evaluateArgs)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_EditOne, last, true)
    ->RangeMultiplier(10)
    ->Range(10, 1000)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_EditOne, first, false)
    ->RangeMultiplier(10)
    ->Range(10, 1000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
