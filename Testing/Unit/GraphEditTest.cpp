#include <gtest/gtest.h>

#include <functional>
#include <map>

#include "BuiltinRegistry.h"
#include "TestNodes.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/GroupNode.h"
#include "gratin/engine/edit/GraphEdit.h"
#include "gratin/engine/io/PipelineFile.h"
#include "gratin/nodes/ImageLoaderNode.h"

using namespace gratin;
using namespace gratin::testing;

namespace {

/** a -> b -> c, d -> c's second input; e alone. */
struct Pipeline {
    Graph graph;
    NodeId a, b, c, d, e;
    Pipeline() {
        a = addCounting(graph, 0, "a");
        b = addCounting(graph, 1, "b");
        c = addCounting(graph, 2, "c");
        d = addCounting(graph, 0, "d");
        e = addCounting(graph, 1, "e");
        graph.connect(a, 0, b, 0);
        graph.connect(b, 0, c, 0);
        graph.connect(d, 0, c, 1);
    }
};

/** Applies @p edit, reverts it, applies it again: revert gives back the text and the ids of
 *  before, redo the text of the first apply. */
void expectExactInverse(Graph& graph, GraphEdit& edit) {
    const std::string before = serializePipeline(graph);
    const std::vector<NodeId> idsBefore = graph.nodeIds();
    edit.apply(graph);
    const std::string after = serializePipeline(graph);
    const std::vector<NodeId> idsAfter = graph.nodeIds();
    EXPECT_NE(after, before) << "the edit changed something";
    edit.revert(graph);
    EXPECT_EQ(serializePipeline(graph), before);
    EXPECT_EQ(graph.nodeIds(), idsBefore);
    edit.apply(graph);
    EXPECT_EQ(serializePipeline(graph), after);
    EXPECT_EQ(graph.nodeIds(), idsAfter);
    edit.revert(graph);
    EXPECT_EQ(serializePipeline(graph), before);
}

}  // namespace

TEST(GraphEdit, EveryEditHasAnExactInverseOnStableIds) {
    using Make = std::function<std::unique_ptr<GraphEdit>(Pipeline&)>;
    const std::map<std::string, Make> edits = {
        {"add",
         [](Pipeline&) {
             return std::make_unique<AddNodesEdit>(countingHandle(1).createInstance());
         }},
        {"remove",
         [](Pipeline& p) {
             return std::make_unique<RemoveNodesEdit>(std::vector<NodeId>{p.b, p.d});
         }},
        {"connect",
         [](Pipeline& p) {
             return std::make_unique<ConnectEdit>(Endpoint{p.d, 0}, Endpoint{p.e, 0});
         }},
        {"connect replacing an edge",
         [](Pipeline& p) {
             return std::make_unique<ConnectEdit>(Endpoint{p.a, 0}, Endpoint{p.c, 1});
         }},
        {"disconnect",
         [](Pipeline& p) {
             return std::make_unique<DisconnectEdit>(
                 std::vector<Endpoint>{{p.c, 0}, {p.c, 1}, {p.e, 0}});
         }},
        {"size",
         [](Pipeline& p) {
             return std::make_unique<SetSizeEdit>(p.b, Size{64, 32});
         }},
        {"timeline",
         [](Pipeline&) {
             return std::make_unique<SetTimelineEdit>(Timeline{5, 50, 12.0});
         }},
        {"change one node",
         [](Pipeline& p) {
             return std::make_unique<ChangeNodeEdit>(
                 p.b, [](Node& n) { n.parameters().setValue("k", {4.0}); }, countingRegistry());
         }},
        {"group",
         [](Pipeline& p) {
             return std::make_unique<GroupEdit>(std::vector<NodeId>{p.a, p.b});
         }},
        {"rename", [](Pipeline& p) { return std::make_unique<RenameEdit>(p.c, "lighting"); }},
    };
    for (const auto& [what, make] : edits) {
        SCOPED_TRACE(what);
        Pipeline p;
        auto edit = make(p);
        expectExactInverse(p.graph, *edit);
    }
}

TEST(GraphEdit, UngroupAndPasteAreExactInversesToo) {
    Pipeline p;
    GroupEdit group({p.a, p.b}, "ab");
    group.apply(p.graph);
    UngroupEdit ungroup(group.group(), countingRegistry());
    expectExactInverse(p.graph, ungroup);

    // A paste: the nodes and edges of another graph, renamed where their names are taken.
    Graph clipboard;
    const NodeId x = addCounting(clipboard, 0, "c");
    const NodeId y = addCounting(clipboard, 1, "y");
    clipboard.connect(x, 0, y, 0);
    AddNodesEdit paste(clipboard);
    EXPECT_EQ(clipboard.nodeCount(), 0u) << "the edit took the nodes";
    expectExactInverse(p.graph, paste);
    paste.apply(p.graph);
    ASSERT_EQ(paste.ids().size(), 2u);
    EXPECT_EQ(p.graph.node(paste.ids()[0]).name(), "c 2");
    EXPECT_EQ(p.graph.source(paste.ids()[1], 0), (Endpoint{paste.ids()[0], 0}));
}

TEST(GraphEdit, AHistoryOfEditsUndoesAndRedoesOnTheSameIds) {
    // Later edits name nodes made by earlier ones: redo must give them back their ids.
    Pipeline p;
    const std::string start = serializePipeline(p.graph);
    std::vector<std::unique_ptr<GraphEdit>> history;
    auto group = std::make_unique<GroupEdit>(std::vector<NodeId>{p.a, p.b});
    group->apply(p.graph);
    const NodeId g = group->group();
    history.push_back(std::move(group));
    history.push_back(std::make_unique<ConnectEdit>(Endpoint{g, 0}, Endpoint{p.e, 0}));
    history.back()->apply(p.graph);
    history.push_back(std::make_unique<RemoveNodesEdit>(std::vector<NodeId>{p.d}));
    history.back()->apply(p.graph);
    const std::string end = serializePipeline(p.graph);
    for (auto it = history.rbegin(); it != history.rend(); ++it) (*it)->revert(p.graph);
    EXPECT_EQ(serializePipeline(p.graph), start);
    for (auto& edit : history) edit->apply(p.graph);
    EXPECT_EQ(serializePipeline(p.graph), end);
    EXPECT_TRUE(dynamic_cast<GroupNode*>(&p.graph.node(g))) << "the group is back under its id";
}

TEST(GraphEdit, ARefusedEditLeavesTheGraphAsItWas) {
    Pipeline p;
    const std::string before = serializePipeline(p.graph);
    ConnectEdit cycle({p.c, 0}, {p.b, 0});  // b feeds c: c -> b would close a cycle
    EXPECT_THROW(cycle.apply(p.graph), Error);
    EXPECT_EQ(serializePipeline(p.graph), before) << "the replaced edge a -> b is back";
    ChangeNodeEdit bad(
        p.b,
        [](Node& n) {
            n.parameters().setValue("k", {9.0});
            throw Error("refused half-way");
        },
        countingRegistry());
    EXPECT_THROW(bad.apply(p.graph), Error);
    EXPECT_EQ(serializePipeline(p.graph), before) << "the half-made change is undone";
    GroupEdit nothing({});
    EXPECT_THROW(nothing.apply(p.graph), Error);
    EXPECT_THROW(RemoveNodesEdit({NodeId{99}}).apply(p.graph), LogicError) << "a stale id is a bug";
    EXPECT_EQ(serializePipeline(p.graph), before);
}

TEST(GraphEdit, UndoRunsOnlyWhatTheEditReaches) {
    Pipeline p;
    p.graph.evaluate();
    std::map<NodeId, int> runs;
    for (NodeId id : p.graph.nodeIds()) runs[id] = counting(p.graph, id).runs;
    ConnectEdit edit({p.d, 0}, {p.e, 0});
    edit.apply(p.graph);
    p.graph.evaluate();
    edit.revert(p.graph);
    p.graph.evaluate();
    EXPECT_EQ(counting(p.graph, p.e).runs, runs[p.e] + 2) << "the node whose input changed";
    for (NodeId id : {p.a, p.b, p.c, p.d})
        EXPECT_EQ(counting(p.graph, id).runs, runs[id]) << p.graph.node(id).name();
}

TEST(GraphEdit, SettingEditsGoThroughTheDeclaration) {
    Graph graph;
    const NodeId loader =
        graph.addNode(builtinRegistry().create(nodes::ImageLoaderNode::kTypeId, 1), "photo");
    SetSettingEdit edit(loader, "file", "photo.png");
    expectExactInverse(graph, edit);
    EXPECT_THROW(SetSettingEdit(loader, "colour", "red").apply(graph), Error);
}
