#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "TestNodes.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/NodeRegistry.h"

using namespace gratin;
using namespace gratin::testing;

namespace {

/** True when every edge goes from an earlier to a later node of @p order. */
bool isTopological(Graph& graph, const std::vector<NodeId>& order) {
    std::map<NodeId, std::size_t> position;
    for (std::size_t i = 0; i < order.size(); ++i) position[order[i]] = i;
    for (const Connection& c : graph.connections()) {
        if (!position.count(c.from.node) || !position.count(c.to.node)) continue;
        if (position[c.from.node] >= position[c.to.node]) return false;
    }
    return true;
}

/** Nodes reachable from @p from (itself included), by a search over targets() only. */
std::set<NodeId> reachableFrom(const Graph& graph, NodeId from) {
    std::set<NodeId> seen;
    std::vector<NodeId> stack{from};
    while (!stack.empty()) {
        const NodeId id = stack.back();
        stack.pop_back();
        if (!seen.insert(id).second) continue;
        for (int port = 0; port < graph.node(id).outputCount(); ++port)
            for (const Endpoint& t : graph.targets(id, port)) stack.push_back(t.node);
    }
    return seen;
}

std::map<NodeId, int> runsOf(Graph& graph) {
    std::map<NodeId, int> runs;
    for (NodeId id : graph.nodeIds()) runs[id] = counting(graph, id).runs;
    return runs;
}

/** Runs evaluate() after @p change and returns which nodes ran, checking each ran once. */
std::set<NodeId> executedBy(Graph& graph, const std::function<void()>& change) {
    graph.evaluate();
    const auto before = runsOf(graph);
    change();
    graph.evaluate();
    std::set<NodeId> ran;
    for (const auto& [id, runs] : runsOf(graph)) {
        const int delta = runs - (before.count(id) ? before.at(id) : 0);
        EXPECT_LE(delta, 1) << "node " << graph.node(id).name() << " ran more than once";
        if (delta > 0) ran.insert(id);
    }
    return ran;
}

}  // namespace

TEST(Graph, FirstEvaluationRunsEveryNodeOnceInTopologicalOrder) {
    Graph graph;
    const auto ids = makeRandomDag(graph, 200, 7);
    const EvaluationStats stats = graph.evaluate();
    EXPECT_EQ(stats.executed, 200);
    std::vector<NodeId> byRun = ids;
    std::sort(byRun.begin(), byRun.end(), [&](NodeId a, NodeId b) {
        return counting(graph, a).lastRunSequence < counting(graph, b).lastRunSequence;
    });
    EXPECT_TRUE(isTopological(graph, byRun));
    EXPECT_EQ(graph.evaluate().executed, 0) << "nothing changed, nothing runs";
}

TEST(Graph, TopologicalListsAreValid) {
    Graph graph;
    const auto ids = makeRandomDag(graph, 300, 11);
    EXPECT_EQ(graph.topologicalOrder().size(), 300u);
    EXPECT_TRUE(isTopological(graph, graph.topologicalOrder()));
    for (NodeId id : {ids[0], ids[17], ids[150], ids[299]}) {
        const auto& down = graph.downstreamOrder(id);
        ASSERT_FALSE(down.empty());
        EXPECT_EQ(down.front(), id);
        EXPECT_TRUE(isTopological(graph, down));
        // Exactly the reachable nodes, each once.
        const std::set<NodeId> listed(down.begin(), down.end());
        EXPECT_EQ(listed.size(), down.size());
        EXPECT_EQ(listed, reachableFrom(graph, id));
    }
}

TEST(Graph, ParameterChangeOnChainRunsTheNodeAndWhatFollows) {
    Graph graph;
    const auto ids = makeChain(graph, 10);
    const auto ran =
        executedBy(graph, [&] { graph.node(ids[6]).parameters().setValue("k", {2.0}); });
    EXPECT_EQ(ran, std::set<NodeId>(ids.begin() + 6, ids.end()));
}

TEST(Graph, ParameterChangeOnDiamondRunsTheJoinOnce) {
    //      b
    //    /   \          e (independent)
    //  a       d
    //    \   /
    //      c
    Graph graph;
    const NodeId a = addCounting(graph, 0, "a");
    const NodeId b = addCounting(graph, 1, "b");
    const NodeId c = addCounting(graph, 1, "c");
    const NodeId d = addCounting(graph, 2, "d");
    const NodeId e = addCounting(graph, 0, "e");
    graph.connect(a, 0, b, 0);
    graph.connect(a, 0, c, 0);
    graph.connect(b, 0, d, 0);
    graph.connect(c, 0, d, 1);
    EXPECT_EQ(executedBy(graph, [&] { graph.node(a).parameters().setValue("k", {1}); }),
              (std::set<NodeId>{a, b, c, d}));
    EXPECT_EQ(executedBy(graph, [&] { graph.node(c).parameters().setValue("k", {1}); }),
              (std::set<NodeId>{c, d}));
    EXPECT_EQ(executedBy(graph, [&] { graph.node(e).parameters().setValue("k", {1}); }),
              (std::set<NodeId>{e}));
    // Two changes at once: the union, each node once, in order.
    EXPECT_EQ(executedBy(graph,
                         [&] {
                             graph.node(b).parameters().setValue("k", {3});
                             graph.node(e).parameters().setValue("k", {3});
                         }),
              (std::set<NodeId>{b, d, e}));
    EXPECT_LT(counting(graph, b).lastRunSequence, counting(graph, d).lastRunSequence);
}

TEST(Graph, ChangesOnRandomDagRunExactlyTheReachableNodes) {
    Graph graph;
    const auto ids = makeRandomDag(graph, 120, 3);
    for (std::size_t pick : {0u, 5u, 60u, 119u}) {
        EXPECT_EQ(
            executedBy(graph,
                       [&] { graph.node(ids[pick]).parameters().setValue("k", {double(pick)}); }),
            reachableFrom(graph, ids[pick]));
    }
}

TEST(Graph, FanOutFeedsManyInputs) {
    Graph graph;
    const NodeId source = addCounting(graph, 0, "source");
    std::vector<NodeId> sinks;
    for (int i = 0; i < 5; ++i) {
        sinks.push_back(addCounting(graph, 1));
        graph.connect(source, 0, sinks.back(), 0);
    }
    EXPECT_EQ(graph.targets(source, 0).size(), 5u);
    EXPECT_EQ(graph.source(sinks[3], 0)->node, source);
    EXPECT_EQ(graph.sinks().size(), 5u);
}

TEST(Graph, RefusesCycles) {
    Graph graph;
    const auto ids = makeChain(graph, 4);
    const NodeId join = addCounting(graph, 2, "join");
    graph.connect(ids[3], 0, join, 0);
    const NodeId loop = addCounting(graph, 1, "loop");
    graph.connect(join, 0, loop, 0);
    // loop -> ... would reach itself through join; and a node into itself.
    const NodeId first = addCounting(graph, 1, "first");
    graph.connect(loop, 0, first, 0);
    EXPECT_THROW(graph.connect(first, 0, join, 1), Error);
    try {
        graph.connect(loop, 0, join, 1);
        FAIL() << "a cycle was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("cycle"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("'loop'"), std::string::npos) << e.what();
    }
    const NodeId self = addCounting(graph, 1, "self");
    EXPECT_THROW(graph.connect(self, 0, self, 0), Error);
    EXPECT_TRUE(isTopological(graph, graph.topologicalOrder()));
}

TEST(Graph, OneSourcePerInput) {
    Graph graph;
    const NodeId a = addCounting(graph, 0, "a");
    const NodeId b = addCounting(graph, 0, "b");
    const NodeId c = addCounting(graph, 1, "c");
    graph.connect(a, 0, c, 0);
    EXPECT_NO_THROW(graph.connect(a, 0, c, 0)) << "the same edge again is harmless";
    EXPECT_THROW(graph.connect(b, 0, c, 0), Error);
    graph.disconnect({c, 0});
    EXPECT_FALSE(graph.source(c, 0));
    EXPECT_TRUE(graph.targets(a, 0).empty());
    graph.connect(b, 0, c, 0);
    EXPECT_EQ(graph.source(c, 0)->node, b);
    EXPECT_THROW(graph.connect(a, 1, c, 0), Error) << "no output 1";
    EXPECT_THROW(graph.connect(a, 0, c, 1), Error) << "no input 1";
}

TEST(Graph, RemovingANodeDropsItsEdgesAndDirtiesWhatItFed) {
    Graph graph;
    const auto ids = makeChain(graph, 3);
    graph.evaluate();
    graph.removeNode(ids[1]);
    EXPECT_EQ(graph.nodeCount(), 2u);
    EXPECT_FALSE(graph.contains(ids[1]));
    EXPECT_FALSE(graph.source(ids[2], 0));
    EXPECT_TRUE(graph.targets(ids[0], 0).empty());
    EXPECT_TRUE(graph.isDirty(ids[2]));
    EXPECT_FALSE(graph.isDirty(ids[0]));
    EXPECT_EQ(graph.evaluate().executed, 1);
    EXPECT_THROW(graph.node(ids[1]), LogicError) << "a stale id is a bug of the caller";
}

TEST(Graph, ListsAreRebuiltOnlyOnStructuralChange) {
    Graph graph;
    const auto ids = makeChain(graph, 20);
    graph.evaluate();
    const auto rebuilds = graph.rebuildCount();
    for (int i = 0; i < 5; ++i) {
        graph.node(ids[3]).parameters().setValue("k", {double(i)});
        graph.evaluate();
    }
    EXPECT_EQ(graph.rebuildCount(), rebuilds);
    graph.disconnect({ids[10], 0});
    graph.evaluate();
    EXPECT_EQ(graph.rebuildCount(), rebuilds + 1);
}

TEST(Graph, NamesAreUnique) {
    Graph graph;
    const NodeId a = addCounting(graph, 0);
    const NodeId b = addCounting(graph, 0);
    EXPECT_EQ(graph.node(a).name(), "Count");
    EXPECT_EQ(graph.node(b).name(), "Count 2");
    EXPECT_THROW(graph.renameNode(b, "Count"), Error);
    graph.renameNode(b, "other");
    EXPECT_EQ(graph.findNode("other"), &graph.node(b));
    // Names that paths and --set could not name are refused; the node keeps its name.
    for (const char* bad : {"", "a/b", "a:b", " lead", "trail "})
        EXPECT_THROW(graph.renameNode(b, bad), Error) << bad;
    EXPECT_EQ(graph.node(b).name(), "other");
    // A copy of "lighting 2" is "lighting 3", not "lighting 2 2".
    graph.renameNode(a, "lighting");
    graph.renameNode(b, "lighting 2");
    EXPECT_EQ(graph.node(graph.addNode(countingHandle(0).createInstance(), "lighting 2")).name(),
              "lighting 3");
}

TEST(Graph, ExceptionInApplyIsRecordedAndTheRestRuns) {
    struct Failing final : Node {
        using Node::Node;
        void apply() override { throw Error("boom"); }
    };
    BasicNodeHandle handle({"test.fail", 1, "Fail", "", "", "", {}, {"out"}, ""},
                           [](const NodeHandle& h) { return std::make_unique<Failing>(h); });
    Graph graph;
    const NodeId bad = graph.addNode(handle.createInstance(), "bad");
    const NodeId good = addCounting(graph, 0, "good");
    const EvaluationStats stats = graph.evaluate();
    EXPECT_EQ(stats.executed, 2);
    EXPECT_EQ(stats.failed, 1);
    EXPECT_EQ(graph.node(bad).error(), "boom");
    EXPECT_EQ(counting(graph, good).runs, 1);
}

namespace {

/** A CPU node with changeable ports, GPU-less lifecycle counters and an optional failing init. */
class PortNode final : public Node {
public:
    using Node::Node;
    void rename(std::vector<std::string> inputs, std::vector<std::string> outputs) {
        setPorts(std::move(inputs), std::move(outputs));
    }
    void init() override {
        ++inits;
        if (failInit) throw Error("no GPU for you");
    }
    void clean() override { ++cleans; }
    void apply() override {
        ++runs;
        if (dirtyOnApply) dirtyOnApply->markDirty();
    }
    int inits = 0, cleans = 0, runs = 0;
    bool failInit = false;
    Node* dirtyOnApply = nullptr;
};

const NodeHandle& portHandle() {
    static BasicNodeHandle handle(
        {"test.ports", 1, "Ports", "", "", "", {"a", "b"}, {"x", "y"}, ""},
        [](const NodeHandle& h) { return std::make_unique<PortNode>(h); });
    return handle;
}

PortNode& addPortNode(Graph& graph, const std::string& name) {
    return dynamic_cast<PortNode&>(graph.node(graph.addNode(portHandle().createInstance(), name)));
}

}  // namespace

TEST(Graph, RenamingPortsKeepsTheEdgesOfSurvivingNames) {
    Graph graph;
    PortNode& source = addPortNode(graph, "source");
    PortNode& node = addPortNode(graph, "node");
    PortNode& sink = addPortNode(graph, "sink");
    // One output feeding both inputs, and both outputs feeding the sink.
    graph.connect(source.id(), 0, node.id(), 0);
    graph.connect(source.id(), 0, node.id(), 1);
    graph.connect(node.id(), 0, sink.id(), 0);
    graph.connect(node.id(), 1, sink.id(), 1);
    node.rename({"b", "c", "a"}, {"y", "z"});
    EXPECT_EQ(graph.source(node.id(), 0)->node, source.id()) << "'b' kept, now port 0";
    EXPECT_FALSE(graph.source(node.id(), 1)) << "'c' is new";
    EXPECT_EQ(graph.source(node.id(), 2)->node, source.id()) << "'a' kept, now port 2";
    EXPECT_EQ(graph.targets(source.id(), 0).size(), 2u) << "one entry per edge";
    EXPECT_EQ(graph.targets(node.id(), 0).size(), 1u) << "'y' kept, now output 0";
    EXPECT_EQ(graph.targets(node.id(), 1).size(), 0u);
    EXPECT_EQ(graph.source(sink.id(), 1)->port, 0);
    EXPECT_FALSE(graph.source(sink.id(), 0)) << "'x' is gone";
    EXPECT_EQ(graph.connections().size(), 3u);
    EXPECT_EQ(reachableFrom(graph, source.id()).size(), 3u);
}

TEST(Graph, LifecycleInitOnFirstRunCleanOnRemoveAndRelease) {
    Graph graph;
    PortNode& a = addPortNode(graph, "a");
    PortNode& b = addPortNode(graph, "b");
    graph.evaluate();
    EXPECT_EQ(a.inits, 1);
    graph.evaluate();
    EXPECT_EQ(a.inits, 1) << "once";
    graph.releaseGpuResources();
    EXPECT_EQ(a.cleans, 1);
    EXPECT_EQ(graph.evaluate().executed, 2) << "released nodes run again, re-initialised";
    EXPECT_EQ(b.inits, 2);
    auto removed = graph.removeNode(b.id());
    EXPECT_EQ(dynamic_cast<PortNode&>(*removed).cleans, 2);
}

TEST(Graph, AFailedInitIsReportedAndRetried) {
    Graph graph;
    PortNode& a = addPortNode(graph, "a");
    a.failInit = true;
    EXPECT_EQ(graph.evaluate().failed, 1);
    EXPECT_EQ(a.error(), "no GPU for you");
    EXPECT_EQ(a.runs, 0) << "no apply() without resources";
    a.failInit = false;
    a.markDirty();
    EXPECT_EQ(graph.evaluate().failed, 0);
    EXPECT_EQ(a.inits, 2);
    EXPECT_EQ(a.runs, 1);
}

TEST(Graph, DirtyMarksMadeWhileEvaluatingWaitForTheNextEvaluation) {
    Graph graph;
    PortNode& a = addPortNode(graph, "a");
    PortNode& b = addPortNode(graph, "b");
    graph.evaluate();
    a.dirtyOnApply = &b;
    a.markDirty();
    graph.evaluate();
    EXPECT_TRUE(graph.isDirty(b.id()));
    a.dirtyOnApply = nullptr;
    graph.evaluate();
    EXPECT_EQ(b.runs, 2);
}

TEST(NodeHandle, ANodeKeepsItsTypeAliveAfterTheHandleAndTheRegistryAreGone) {
    // makeHandle()->createInstance() in one expression: the handle is a temporary.
    NodeTypeInfo info;
    info.id = "test.shared";
    info.name = "Shared";
    info.outputs = {"out"};
    std::weak_ptr<NodeHandle> type;
    std::unique_ptr<Node> node;
    {
        NodeRegistry registry;
        std::shared_ptr<NodeHandle> handle = makeNodeHandle<CountingNode>(info);
        type = handle;
        registry.add(std::move(handle));
        node = registry.create("test.shared", 1);
    }
    ASSERT_FALSE(type.expired()) << "the node shares its type";
    EXPECT_EQ(node->typeInfo().id, "test.shared");
    EXPECT_EQ(node->outputNames(), std::vector<std::string>{"out"});
    node.reset();
    EXPECT_TRUE(type.expired()) << "and lets it go with the last node";
}
