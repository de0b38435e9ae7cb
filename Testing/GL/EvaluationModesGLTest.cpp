// Two ways of evaluating that must give the same pixels as the plain one:
// - transient outputs (Graph::setTransientOutputs): a batch render releases what no node left to
//   run reads and holds no more than the widest set of live edges;
// - an evaluation paused between nodes, which goes on at the next evaluate(), with the edits
//   made meanwhile.
#include <gtest/gtest.h>

#include "BuiltinRegistry.h"
#include "GlTestContext.h"
#include "gratin/engine/core/Graph.h"
#include "gratin/engine/generic/GenericImageNode.h"
#include "gratin/engine/gl/GlObject.h"
#include "gratin/engine/gl/GpuTransfer.h"
#include "gratin/engine/gl/TextureMemory.h"

using namespace gratin;

namespace {

constexpr int kSide = 32;
constexpr std::size_t kOutputBytes = kSide * kSide * 16;  // one RGBA32F output

/** An image node of @p inputs whose colour is their sum times 0.5 plus its 'gain'. */
NodeId addStep(Graph& graph, const std::string& name, std::vector<std::string> inputs) {
    auto node = gratin::testing::builtinRegistry().create(GenericImageNode::kTypeId,
                                                          GenericImageNode::kVersion);
    auto& image = dynamic_cast<GenericImageNode&>(*node);
    std::string sum = "vec4(texcoord, 0.25, 1.0)";
    for (const std::string& input : inputs) sum += " + texture(" + input + ", texcoord)";
    image.setPortNames(std::move(inputs), {"o"});
    Parameter gain("gain", ParameterType::Float);
    gain.setDefault({0.1});
    image.addUserParameter(gain);
    image.setSource(gl::ShaderStage::Fragment,
                    "void main() { o = (" + sum + ") * 0.5 + vec4(gain); }\n");
    return graph.addNode(std::move(node), name);
}

/** A chain of @p length steps; returns their ids in order. */
std::vector<NodeId> makeChain(Graph& graph, int length) {
    graph.setDefaultOutputSize({kSide, kSide});
    std::vector<NodeId> ids{addStep(graph, "step0", {})};
    for (int i = 1; i < length; ++i) {
        ids.push_back(addStep(graph, "step" + std::to_string(i), {"src"}));
        graph.connect(ids[std::size_t(i - 1)], 0, ids.back(), 0);
    }
    return ids;
}

Image result(const Graph& graph, NodeId id) {
    const gl::Texture2D* texture = graph.node(id).outputTexture(0);
    EXPECT_NE(texture, nullptr) << graph.node(id).name();
    return texture ? gl::readbackImage(*texture) : Image();
}

class EvaluationModesTest : public ::testing::Test {
protected:
    void SetUp() override { GRATIN_REQUIRE_CONTEXT(); }
};

}  // namespace

TEST_F(EvaluationModesTest, AChainHoldsTwoOutputsAtOnceAndGivesTheSamePixels) {
    Graph kept, transient;
    const std::vector<NodeId> all = makeChain(kept, 8), ids = makeChain(transient, 8);
    kept.evaluate();
    const std::size_t before = gl::liveTextureBytes();
    transient.setTransientOutputs(true, {ids.back()});
    gl::resetPeakTextureBytes();
    EXPECT_EQ(transient.evaluate().executed, 8);
    // A reader and what it reads: two outputs at the most; the one asked for is all that stays.
    EXPECT_EQ(gl::peakTextureBytes(), before + 2 * kOutputBytes);
    EXPECT_EQ(gl::liveTextureBytes(), before + kOutputBytes);
    for (std::size_t i = 0; i + 1 < ids.size(); ++i)
        EXPECT_EQ(transient.node(ids[i]).outputTexture(0), nullptr) << i;
    EXPECT_EQ(result(transient, ids.back()).pixels, result(kept, all.back()).pixels);
}

TEST_F(EvaluationModesTest, AnEditRunsAgainTheReleasedNodesItReads) {
    Graph kept, transient;
    const std::vector<NodeId> all = makeChain(kept, 6), ids = makeChain(transient, 6);
    transient.setTransientOutputs(true, {ids.back()});
    kept.evaluate();
    transient.evaluate();
    for (Graph* g : {&kept, &transient})
        g->node((g == &kept ? all : ids)[3]).parameters().setValue("gain", {0.3});
    EXPECT_EQ(kept.evaluate().executed, 3);
    // Step 3 reads step 2, which reads step 1 and so on: all released, all run again.
    EXPECT_EQ(transient.evaluate().executed, 6);
    EXPECT_EQ(result(transient, ids.back()).pixels, result(kept, all.back()).pixels);
    for (std::size_t i = 0; i + 1 < ids.size(); ++i)
        EXPECT_EQ(transient.node(ids[i]).outputTexture(0), nullptr) << i;
    // Turned off, every node holds its outputs again after the next evaluation.
    transient.setTransientOutputs(false);
    transient.evaluate();
    for (NodeId id : ids) EXPECT_NE(transient.node(id).outputTexture(0), nullptr);
}

TEST_F(EvaluationModesTest, ADiamondKeepsWhatIsAskedForAndWhatIsStillToBeRead) {
    // a feeds b and c, which both feed d; e reads a too and is asked for, as is b.
    Graph graphs[2];
    NodeId a{}, b{}, d{}, e{};
    for (Graph& graph : graphs) {
        graph.setDefaultOutputSize({kSide, kSide});
        a = addStep(graph, "a", {});
        b = addStep(graph, "b", {"x"});
        const NodeId c = addStep(graph, "c", {"x"});
        d = addStep(graph, "d", {"x", "y"});
        e = addStep(graph, "e", {"x"});
        graph.connect(a, 0, b, 0);
        graph.connect(a, 0, c, 0);
        graph.connect(b, 0, d, 0);
        graph.connect(c, 0, d, 1);
        graph.connect(a, 0, e, 0);
    }
    Graph &kept = graphs[0], &transient = graphs[1];
    transient.setTransientOutputs(true, {b, e});
    kept.evaluate();
    transient.evaluate();
    EXPECT_EQ(transient.node(a).outputTexture(0), nullptr);
    EXPECT_EQ(transient.node(d).outputTexture(0), nullptr) << "not asked for, read by none";
    for (NodeId id : {b, e}) EXPECT_EQ(result(transient, id).pixels, result(kept, id).pixels);
}

TEST_F(EvaluationModesTest, APausedEvaluationGoesOnWhereItStoppedWithTheLatestEdits) {
    Graph whole, sliced;
    const std::vector<NodeId> all = makeChain(whole, 6), ids = makeChain(sliced, 6);
    whole.evaluate();
    sliced.evaluate();
    // One node a call: the edit of the first node takes six calls.
    const auto everyNode = [] { return true; };
    whole.node(all[0]).parameters().setValue("gain", {0.2});
    sliced.node(ids[0]).parameters().setValue("gain", {0.2});
    for (int call = 0; call < 2; ++call) {
        const EvaluationStats stats = sliced.evaluate(everyNode);
        EXPECT_EQ(stats.executed, 1);
        EXPECT_FALSE(stats.complete);
    }
    // An edit meanwhile, of a node already run and of one still to run: both take effect.
    for (Graph* g : {&whole, &sliced}) {
        const std::vector<NodeId>& chain = g == &whole ? all : ids;
        g->node(chain[1]).parameters().setValue("gain", {0.3});
        g->node(chain[4]).parameters().setValue("gain", {0.4});
    }
    whole.evaluate();
    int calls = 0;
    while (!sliced.evaluate(everyNode).complete) ++calls;
    EXPECT_EQ(calls, 4) << "steps 1 to 5, one a call (the last call runs step 5 and ends)";
    EXPECT_EQ(result(sliced, ids.back()).pixels, result(whole, all.back()).pixels);
    EXPECT_TRUE(sliced.evaluate(everyNode).complete);
    EXPECT_EQ(sliced.evaluate(everyNode).executed, 0) << "nothing left";
}

TEST_F(EvaluationModesTest, APausedEvaluationOfSeveralEditsRunsEachNodeOnce) {
    // a -> b -> d and c -> d: a and c edited; one graph paused after each node, one not.
    const long objects = gl::liveGlObjects();
    {
        Graph graphs[2];
        NodeId a{}, c{}, d{};
        for (Graph& graph : graphs) {
            graph.setDefaultOutputSize({kSide, kSide});
            a = addStep(graph, "a", {});
            const NodeId b = addStep(graph, "b", {"x"});
            c = addStep(graph, "c", {});
            d = addStep(graph, "d", {"x", "y"});
            graph.connect(a, 0, b, 0);
            graph.connect(b, 0, d, 0);
            graph.connect(c, 0, d, 1);
            graph.evaluate();
            graph.node(a).parameters().setValue("gain", {0.5});
            graph.node(c).parameters().setValue("gain", {0.6});
        }
        Graph &whole = graphs[0], &sliced = graphs[1];
        whole.evaluate();
        int executed = 0;
        EvaluationStats stats;
        do {
            stats = sliced.evaluate([] { return true; });
            executed += stats.executed;
        } while (!stats.complete);
        EXPECT_EQ(executed, 4);
        EXPECT_FALSE(sliced.isDirty(d));
        EXPECT_EQ(result(sliced, d).pixels, result(whole, d).pixels);
    }
    // Every GL object the graphs made is deleted (under ASan, LeakSanitizer still reports
    // llvmpipe's own allocations at exit for this test: Testing/Sanitizers/lsan.supp).
    EXPECT_EQ(gl::liveGlObjects(), objects);
}
