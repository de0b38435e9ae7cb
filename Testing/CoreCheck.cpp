// Linked with the engine's core objects alone, without OpenGL: the link proves that core/
// (graph, nodes, parameters, settings, groups, edits of values) calls no GL function.
#include <iostream>

#include "gratin/engine/core/Graph.h"
#include "gratin/engine/core/GroupNode.h"
#include "gratin/engine/core/Grouping.h"

namespace {

class Pass final : public gratin::Node {
public:
    using Node::Node;
    void apply() override {}
};

}  // namespace

int main() {
    gratin::NodeTypeInfo info;
    info.id = "check.pass";
    info.name = "Pass";
    info.inputs = {"in"};
    info.outputs = {"out"};
    const auto handle = gratin::makeNodeHandle<Pass>(info);
    gratin::Graph graph;
    const gratin::NodeId a = graph.addNode(handle->createInstance(), "a");
    const gratin::NodeId b = graph.addNode(handle->createInstance(), "b");
    graph.connect(a, 0, b, 0);
    const gratin::NodeId group = gratin::groupNodes(graph, {a, b});
    const gratin::EvaluationStats stats = graph.evaluate();
    gratin::ungroupNode(graph, group);
    std::cout << "core ran " << stats.executed << " node(s) without GL\n";
    return stats.executed == 1 && graph.nodeCount() == 2 ? 0 : 1;
}
