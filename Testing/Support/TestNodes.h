#pragma once

// CPU-only node types for graph tests and benchmarks: no GL, apply() only counts.
#include <memory>
#include <vector>

#include "gratin/engine/core/Graph.h"
#include "gratin/engine/core/NodeRegistry.h"

namespace gratin::testing {

/** @brief A node with @p inputs inputs and one output that records when it ran. */
class CountingNode final : public Node {
public:
    explicit CountingNode(const NodeHandle& handle);
    void apply() override;

    int runs = 0;
    /** Global sequence number of the last run, to check the order of runs. */
    long lastRunSequence = -1;
    static long sequence;
};

/** @brief Handles of counting nodes with 0, 1, 2 and 3 inputs ("test.count0" ...). */
const NodeHandle& countingHandle(int inputs);
/** @brief A registry holding the counting handles and the engine's own types (groups). */
NodeRegistry& countingRegistry();
/** @brief Adds the counting types ("test.count0" ... "test.count3") to @p registry. */
void registerCountingNodes(NodeRegistry& registry);

/** @brief Adds a counting node with @p inputs inputs and a float parameter "k". */
NodeId addCounting(Graph& graph, int inputs, const std::string& name = "");
CountingNode& counting(Graph& graph, NodeId id);

/** @brief A chain of @p n nodes, each feeding the next. */
std::vector<NodeId> makeChain(Graph& graph, int n);
/** @brief A random DAG of @p n nodes; each but the first takes 1 to 3 inputs from the 50 before it.
 */
std::vector<NodeId> makeRandomDag(Graph& graph, int n, unsigned seed);

}  // namespace gratin::testing
