#include <gtest/gtest.h>

#include <set>

#include "TestNodes.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/GroupNode.h"
#include "gratin/engine/core/Grouping.h"
#include "gratin/engine/io/PipelineFile.h"

using namespace gratin;
using namespace gratin::testing;

namespace {

/** Edges as "from.output->to.input" by names, to compare graphs whose ids differ. */
std::set<std::string> edgesByName(const Graph& graph) {
    std::set<std::string> out;
    for (const Connection& c : graph.connections()) {
        const Node& from = graph.node(c.from.node);
        const Node& to = graph.node(c.to.node);
        out.insert(from.name() + "." + from.outputNames()[std::size_t(c.from.port)] + "->" +
                   to.name() + "." + to.inputNames()[std::size_t(c.to.port)]);
    }
    return out;
}

/** a -> b -> c -> d, and a -> c (second input of c). */
struct Chain {
    Graph graph;
    NodeId a, b, c, d;
    Chain() {
        a = addCounting(graph, 0, "a");
        b = addCounting(graph, 1, "b");
        c = addCounting(graph, 2, "c");
        d = addCounting(graph, 1, "d");
        graph.connect(a, 0, b, 0);
        graph.connect(b, 0, c, 0);
        graph.connect(a, 0, c, 1);
        graph.connect(c, 0, d, 0);
    }
};

}  // namespace

TEST(Group, BoundaryEdgesBecomePorts) {
    Chain chain;
    const NodeId g = groupNodes(chain.graph, {chain.b, chain.c}, "middle");
    auto& group = dynamic_cast<GroupNode&>(chain.graph.node(g));
    EXPECT_EQ(chain.graph.nodeCount(), 3u);
    // a feeds b and c inside: one input. c feeds d outside: one output.
    EXPECT_EQ(group.inputNames(), std::vector<std::string>{"in0"});
    EXPECT_EQ(group.outputNames(), std::vector<std::string>{"out"});
    EXPECT_EQ(chain.graph.source(g, 0)->node, chain.a);
    EXPECT_EQ(chain.graph.targets(g, 0).front().node, chain.d);
    EXPECT_EQ(edgesByName(group.inner()),
              (std::set<std::string>{"in in0.image->b.in0", "in in0.image->c.in1", "b.out->c.in0",
                                     "c.out->out out.image"}));
}

TEST(Group, UngroupRestoresTheGraph) {
    Chain chain;
    const auto before = edgesByName(chain.graph);
    const NodeId g = groupNodes(chain.graph, {chain.b, chain.c});
    ungroupNode(chain.graph, g);
    EXPECT_EQ(chain.graph.nodeCount(), 4u);
    EXPECT_EQ(edgesByName(chain.graph), before);
}

TEST(Group, RefusesASelectionWithAnOutsideNodeBetween) {
    Chain chain;
    try {
        groupNodes(chain.graph, {chain.a, chain.c});
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("'b' is outside the selection but between"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_EQ(chain.graph.nodeCount(), 4u) << "unchanged";
    EXPECT_THROW(groupNodes(chain.graph, {}), Error);
}

TEST(Group, InnerEditsRunOnlyWhatTheyReachInside) {
    Chain chain;
    const NodeId g = groupNodes(chain.graph, {chain.b, chain.c});
    auto& group = dynamic_cast<GroupNode&>(chain.graph.node(g));
    chain.graph.evaluate();
    auto& b = dynamic_cast<CountingNode&>(*group.inner().findNode("b"));
    auto& c = dynamic_cast<CountingNode&>(*group.inner().findNode("c"));
    auto& d = counting(chain.graph, chain.d);
    const int bRuns = b.runs, cRuns = c.runs, dRuns = d.runs;
    // c's parameter: c and what follows (d outside) re-run, b does not.
    c.parameters().setValue("k", {5});
    EXPECT_TRUE(chain.graph.isDirty(g)) << "an edit inside dirties the group outside";
    EXPECT_EQ(chain.graph.evaluate().executed, 2);  // the group and d
    EXPECT_EQ(b.runs, bRuns);
    EXPECT_EQ(c.runs, cRuns + 1);
    EXPECT_EQ(d.runs, dRuns + 1);
    // a's parameter outside: everything inside that the input reaches re-runs.
    chain.graph.node(chain.a).parameters().setValue("k", {1});
    chain.graph.evaluate();
    EXPECT_EQ(b.runs, bRuns + 1);
    EXPECT_EQ(c.runs, cRuns + 2);
}

TEST(Group, GroupsNestAndFindNodeByPathGoesInside) {
    Chain chain;
    const NodeId inner = groupNodes(chain.graph, {chain.b, chain.c}, "inner");
    const NodeId outer = groupNodes(chain.graph, {inner, chain.d}, "outer");
    EXPECT_EQ(chain.graph.nodeCount(), 2u);
    Node* c = findNodeByPath(chain.graph, "outer/inner/c");
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->name(), "c");
    EXPECT_EQ(findNodeByPath(chain.graph, "outer/nothing"), nullptr);
    EXPECT_EQ(findNodeByPath(chain.graph, "a/b"), nullptr) << "a is not a group";
    chain.graph.evaluate();
    const int runs = dynamic_cast<CountingNode&>(*c).runs;
    c->parameters().setValue("k", {2});
    EXPECT_TRUE(chain.graph.isDirty(outer));
    chain.graph.evaluate();
    EXPECT_EQ(dynamic_cast<CountingNode&>(*c).runs, runs + 1);
}

TEST(Group, SavedInsidePipelinesByteIdentically) {
    Chain chain;
    groupNodes(chain.graph, {chain.b, chain.c}, "middle");
    const std::string text = serializePipeline(chain.graph);
    EXPECT_NE(text.find("<node type=\"gratin.group\" version=\"1\" name=\"middle\""),
              std::string::npos);
    auto reloaded = parsePipeline(text, countingRegistry(), "grouped.gratin");
    EXPECT_EQ(serializePipeline(*reloaded), text);
    auto& group = dynamic_cast<GroupNode&>(*reloaded->findNode("middle"));
    EXPECT_EQ(group.inputNames(), std::vector<std::string>{"in0"});
    EXPECT_EQ(edgesByName(*reloaded), edgesByName(chain.graph));
}

TEST(Group, BadGroupsInFilesNameTheLine) {
    const std::string text = R"(<gratin format="1">
  <node type="gratin.group" version="1" name="g">
    <settings>
      <graph>
        <node type="gratin.group.input" version="1" name="i">
          <settings port="not valid" />
        </node>
      </graph>
    </settings>
  </node>
</gratin>
)";
    try {
        parsePipeline(text, countingRegistry(), "group.gratin");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(
            std::string(e.what()).find("group.gratin:6: <settings>: node 'i': attribute 'port'"),
            std::string::npos)
            << e.what();
    }
}

namespace {

/** Fails while 'broken' is set; records the frame its graph was at when it ran. */
class FrameNode final : public Node {
public:
    using Node::Node;
    bool readsTime() const override { return true; }
    void apply() override {
        seenFrame = graph()->frame();
        if (broken) throw Error("broken on purpose");
    }
    int seenFrame = -1;
    bool broken = false;
};

const NodeHandle& frameHandle() {
    static BasicNodeHandle h(
        {"test.frame", 1, "Frame", "", "", "", {"in0"}, {"out"}, ""},
        [](const NodeHandle& handle) { return std::make_unique<FrameNode>(handle); });
    return h;
}

}  // namespace

TEST(Group, AnInnerErrorStaysOnTheGroupUntilFixed) {
    Chain chain;
    const NodeId f = chain.graph.addNode(frameHandle().createInstance(), "f");
    chain.graph.connect(chain.a, 0, f, 0);
    const NodeId g = groupNodes(chain.graph, {chain.b, f}, "g");
    auto& group = dynamic_cast<GroupNode&>(chain.graph.node(g));
    auto& failing = dynamic_cast<FrameNode&>(*group.inner().findNode("f"));
    failing.broken = true;
    failing.markDirty();
    EXPECT_EQ(chain.graph.evaluate().failed, 1);
    EXPECT_NE(group.error().find("node 'f': broken on purpose"), std::string::npos)
        << group.error();
    // An edit of another inner node re-runs only that one: the group still reports f.
    group.inner().findNode("b")->parameters().setValue("k", {4});
    EXPECT_EQ(chain.graph.evaluate().failed, 1);
    EXPECT_NE(group.error().find("broken on purpose"), std::string::npos);
    failing.broken = false;
    failing.markDirty();
    EXPECT_EQ(chain.graph.evaluate().failed, 0);
    EXPECT_EQ(group.error(), "");
}

TEST(Group, InnerNodesSeeTheOuterFrameAndTimeReadersInsideFollowIt) {
    Graph graph;
    const NodeId source = addCounting(graph, 0, "source");
    const NodeId f = graph.addNode(frameHandle().createInstance(), "f");
    graph.connect(source, 0, f, 0);
    graph.setFrame(10);
    const NodeId g = groupNodes(graph, {f}, "g");
    graph.evaluate();
    auto& inner =
        dynamic_cast<FrameNode&>(*dynamic_cast<GroupNode&>(graph.node(g)).inner().findNode("f"));
    EXPECT_EQ(inner.seenFrame, 10);
    graph.setFrame(42);
    EXPECT_TRUE(graph.isDirty(g)) << "a time reader inside makes the group re-run";
    graph.evaluate();
    EXPECT_EQ(inner.seenFrame, 42);
}

TEST(Group, SelectedResultsStayVisibleAndPortsCannotBeRegrouped) {
    // a -> b (b feeds nothing), a -> c -> d: grouping {b, c} keeps b's result as an output.
    Graph graph;
    const NodeId a = addCounting(graph, 0, "a");
    const NodeId b = addCounting(graph, 1, "b");
    const NodeId c = addCounting(graph, 1, "c");
    const NodeId d = addCounting(graph, 1, "d");
    graph.connect(a, 0, b, 0);
    graph.connect(a, 0, c, 0);
    graph.connect(c, 0, d, 0);
    auto& group = dynamic_cast<GroupNode&>(graph.node(groupNodes(graph, {b, c}, "g")));
    EXPECT_EQ(group.outputCount(), 2) << "c's output (feeds d) and b's (the result)";
    const NodeId proxy = group.inputProxy(0);
    EXPECT_THROW(groupNodes(group.inner(), {proxy}), Error);
}
