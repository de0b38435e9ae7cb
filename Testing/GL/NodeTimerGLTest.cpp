#include <gtest/gtest.h>

#include <algorithm>

#include "BuiltinRegistry.h"
#include "GlTestContext.h"
#include "gratin/engine/gl/NodeTimer.h"
#include "gratin/engine/io/PipelineFile.h"

using namespace gratin;

namespace {

std::unique_ptr<Graph> figure6() {
    return loadPipeline(std::string(GRATIN_EXAMPLES_DIR) + "/pipelines/figure6-max.gratin",
                        gratin::testing::builtinRegistry());
}

}  // namespace

TEST(NodeTimer, TimesEveryNodeThatRanOnceResultsAreAvailable) {
    GRATIN_REQUIRE_CONTEXT();
    auto graph = figure6();
    gl::NodeTimer timer;
    graph->setApplyObserver(&timer);
    const EvaluationStats stats = graph->evaluate();
    EXPECT_EQ(timer.pending(), std::size_t(stats.executed));
    glFinish();  // only so that every result is available now; the workbench never waits
    EXPECT_EQ(timer.collect(), stats.executed);
    EXPECT_EQ(timer.pending(), 0u);
    for (NodeId id : graph->nodeIds()) {
        const auto timing = timer.timing(id);
        ASSERT_TRUE(timing) << graph->node(id).name();
        EXPECT_EQ(timing->samples, 1u);
        EXPECT_GT(timing->gpuMilliseconds, 0.0) << graph->node(id).name();
        // Not a performance bound: a garbage result (a timestamp, not an interval) is hours.
        EXPECT_LT(timing->gpuMilliseconds, 60'000.0) << graph->node(id).name();
        EXPECT_GE(timing->cpuMilliseconds, 0.0);
    }
}

TEST(NodeTimer, OnlyNodesThatRanAgainGetNewSamples) {
    GRATIN_REQUIRE_CONTEXT();
    auto graph = figure6();
    gl::NodeTimer timer;
    graph->setApplyObserver(&timer);
    graph->evaluate();
    const std::vector<NodeId> order = graph->topologicalOrder();
    const NodeId last = order.back();
    graph->markDirty(last);
    EXPECT_EQ(graph->evaluate().executed, 1);
    glFinish();
    timer.collect();
    EXPECT_EQ(timer.timing(last)->samples, 2u);
    EXPECT_EQ(timer.timing(order.front())->samples, 1u);
    timer.reset();
    EXPECT_FALSE(timer.timing(last));
}

/** The medians are of the last kRecent runs: a node run 20 times has the median of its last
 *  16 measurements, GPU and CPU, whatever its first runs cost. */
TEST(NodeTimer, MediansAreOfTheLastRuns) {
    GRATIN_REQUIRE_CONTEXT();
    auto graph = figure6();
    gl::NodeTimer timer;
    graph->setApplyObserver(&timer);
    const NodeId last = graph->topologicalOrder().back();
    std::vector<double> gpu, cpu;
    for (int run = 0; run < 20; ++run) {
        graph->markDirty(last);
        graph->evaluate();
        glFinish();
        timer.collect();
        gpu.push_back(timer.timing(last)->gpuMilliseconds);
        cpu.push_back(timer.timing(last)->cpuMilliseconds);
    }
    auto median = [](std::vector<double> values) {
        values.erase(values.begin(), values.end() - std::ptrdiff_t(gl::NodeTimer::kRecent));
        std::sort(values.begin(), values.end());
        return 0.5 * (values[values.size() / 2 - 1] + values[values.size() / 2]);
    };
    EXPECT_EQ(timer.timing(last)->gpuMedianMilliseconds, median(gpu));
    EXPECT_EQ(timer.timing(last)->cpuMedianMilliseconds, median(cpu));
    EXPECT_EQ(timer.timing(last)->samples, 20u);
}

TEST(NodeTimer, NothingIsTimedWithoutObserver) {
    GRATIN_REQUIRE_CONTEXT();
    auto graph = figure6();
    gl::NodeTimer timer;
    graph->setApplyObserver(&timer);
    graph->setApplyObserver(nullptr);
    graph->evaluate();
    EXPECT_EQ(timer.pending(), 0u);
}
