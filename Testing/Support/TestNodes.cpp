#include "TestNodes.h"

#include <random>
#include <string>

#include "gratin/engine/library/EngineNodes.h"

namespace gratin::testing {

long CountingNode::sequence = 0;

CountingNode::CountingNode(const NodeHandle& handle) : Node(handle) {
    parameters().add(Parameter("k", ParameterType::Float));
}

void CountingNode::apply() {
    ++runs;
    lastRunSequence = sequence++;
}

void registerCountingNodes(NodeRegistry& registry) {
    for (int inputs = 0; inputs <= 3; ++inputs) {
        NodeTypeInfo info;
        info.id = "test.count" + std::to_string(inputs);
        info.name = "Count";
        for (int i = 0; i < inputs; ++i) info.inputs.push_back("in" + std::to_string(i));
        info.outputs = {"out"};
        registry.add(makeNodeHandle<CountingNode>(info));
    }
}

NodeRegistry& countingRegistry() {
    static NodeRegistry registry = [] {
        NodeRegistry r;
        registerEngineNodes(r);  // groups of counting nodes, in files too
        registerCountingNodes(r);
        return r;
    }();
    return registry;
}

const NodeHandle& countingHandle(int inputs) {
    return *countingRegistry().find("test.count" + std::to_string(inputs), 1);
}

NodeId addCounting(Graph& graph, int inputs, const std::string& name) {
    return graph.addNode(countingHandle(inputs).createInstance(), name);
}

CountingNode& counting(Graph& graph, NodeId id) {
    return dynamic_cast<CountingNode&>(graph.node(id));
}

std::vector<NodeId> makeChain(Graph& graph, int n) {
    std::vector<NodeId> ids;
    for (int i = 0; i < n; ++i) {
        ids.push_back(addCounting(graph, i == 0 ? 0 : 1));
        if (i > 0) graph.connect(ids[std::size_t(i - 1)], 0, ids.back(), 0);
    }
    return ids;
}

std::vector<NodeId> makeRandomDag(Graph& graph, int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::vector<NodeId> ids;
    for (int i = 0; i < n; ++i) {
        const int inputs = i == 0 ? 0 : 1 + int(rng() % 3);
        ids.push_back(addCounting(graph, inputs));
        // Sources only from earlier nodes, so no cycle can appear.
        for (int port = 0; port < inputs; ++port) {
            std::uniform_int_distribution<int> pick(std::max(0, i - 50), i - 1);
            graph.connect(ids[std::size_t(pick(rng))], 0, ids.back(), port);
        }
    }
    return ids;
}

}  // namespace gratin::testing
