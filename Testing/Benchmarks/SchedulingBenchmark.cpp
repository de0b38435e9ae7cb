// CPU-side cost of the graph: scheduling after one parameter change, and rebuilding the
// topological lists. Nodes are CPU-only counters, so no GPU work is included. Baseline: a bare
// loop making the same virtual apply() calls over a precomputed order (the least any scheduler
// must do).
#include <benchmark/benchmark.h>

#include "TestNodes.h"

using namespace gratin;
using namespace gratin::testing;

namespace {

constexpr int kNodes = 1000;

enum class Shape { Chain, RandomDag };

std::vector<NodeId> build(Graph& graph, Shape shape) {
    return shape == Shape::Chain ? makeChain(graph, kNodes) : makeRandomDag(graph, kNodes, 42);
}

/** Change one parameter of node @p which, evaluate: reports time per re-executed node. Near
 *  the end of a chain few nodes re-run, so fixed costs per evaluation show there. */
void BM_ParameterChange(benchmark::State& state, Shape shape, int which) {
    Graph graph;
    const auto ids = build(graph, shape);
    graph.evaluate();
    Node& first = graph.node(ids[std::size_t(which)]);
    double value = 0;
    std::int64_t executed = 0;
    for (auto _ : state) {
        first.parameters().setValue("k", {value += 1});
        executed += graph.evaluate().executed;
    }
    state.counters["nodes_per_change"] = double(executed) / double(state.iterations());
    state.counters["time_per_node"] = benchmark::Counter(
        double(executed), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

/** Baseline: the same apply() calls over the same order, without any graph bookkeeping. */
void BM_BareApplyLoop(benchmark::State& state, Shape shape) {
    Graph graph;
    const auto ids = build(graph, shape);
    std::vector<Node*> order;
    for (NodeId id : graph.downstreamOrder(ids.front())) order.push_back(&graph.node(id));
    for (auto _ : state) {
        for (Node* node : order) node->apply();
        benchmark::ClobberMemory();
    }
    state.counters["time_per_node"] =
        benchmark::Counter(double(order.size()) * double(state.iterations()),
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

/** Rebuild of the whole-graph topological list (what a structural change costs). */
void BM_TopologicalRebuild(benchmark::State& state, Shape shape) {
    Graph graph;
    build(graph, shape);
    for (auto _ : state) {
        graph.rebuild();
        benchmark::DoNotOptimize(graph.topologicalOrder().data());
    }
}

/** Rebuild plus every per-node list (normally built lazily, only for nodes that get edited). */
void BM_AllPerNodeListsRebuild(benchmark::State& state, Shape shape) {
    Graph graph;
    const auto ids = build(graph, shape);
    const NodeId victim = ids[1];
    const Endpoint source = *graph.source(victim, 0);
    for (auto _ : state) {
        // A structural change that restores the same graph invalidates every cached list.
        graph.disconnect({victim, 0});
        graph.connect(source, {victim, 0});
        std::size_t total = 0;
        for (NodeId id : ids) total += graph.downstreamOrder(id).size();
        benchmark::DoNotOptimize(total);
    }
}

}  // namespace

BENCHMARK_CAPTURE(BM_ParameterChange, chain1000_first, Shape::Chain, 0);
BENCHMARK_CAPTURE(BM_ParameterChange, chain1000_middle, Shape::Chain, kNodes / 2);
BENCHMARK_CAPTURE(BM_ParameterChange, chain1000_last, Shape::Chain, kNodes - 1);
BENCHMARK_CAPTURE(BM_BareApplyLoop, chain1000, Shape::Chain);
BENCHMARK_CAPTURE(BM_ParameterChange, randomDag1000_first, Shape::RandomDag, 0);
BENCHMARK_CAPTURE(BM_ParameterChange, randomDag1000_middle, Shape::RandomDag, kNodes / 2);
BENCHMARK_CAPTURE(BM_BareApplyLoop, randomDag1000, Shape::RandomDag);
BENCHMARK_CAPTURE(BM_TopologicalRebuild, chain1000, Shape::Chain)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_TopologicalRebuild, randomDag1000, Shape::RandomDag)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_AllPerNodeListsRebuild, chain1000, Shape::Chain)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_AllPerNodeListsRebuild, randomDag1000, Shape::RandomDag)
    ->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
