#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "gratin/engine/core/Node.h"
#include "gratin/engine/core/Size.h"

namespace gratin {

/** @brief One end of an edge: a node and the index of one of its ports. */
struct Endpoint {
    NodeId node = kNoNode;
    int port = -1;
    auto operator<=>(const Endpoint&) const = default;
};

/** @brief An edge from an output port to an input port. */
struct Connection {
    Endpoint from;  ///< output port of the producing node
    Endpoint to;    ///< input port of the consuming node
    bool operator==(const Connection&) const = default;
};

/** @brief The frame range and rate of a pipeline's animation. */
struct Timeline {
    int firstFrame = 0;
    int lastFrame = 100;
    double fps = 25.0;
    bool operator==(const Timeline&) const = default;
};

/** @brief Hears each node's apply() (per-node timings in the workbench and benchmarks). */
class ApplyObserver {
public:
    virtual ~ApplyObserver() = default;
    virtual void beforeApply(const Node& node) = 0;
    virtual void afterApply(const Node& node) = 0;
};

/** @brief Several observers in one slot, told in order (after: in reverse). Not owned. */
class ApplyObservers final : public ApplyObserver {
public:
    explicit ApplyObservers(std::vector<ApplyObserver*> observers)
        : m_observers(std::move(observers)) {}
    void beforeApply(const Node& node) override {
        for (ApplyObserver* o : m_observers) o->beforeApply(node);
    }
    void afterApply(const Node& node) override {
        for (auto o = m_observers.rbegin(); o != m_observers.rend(); ++o) (*o)->afterApply(node);
    }

private:
    std::vector<ApplyObserver*> m_observers;
};

/** @brief What one evaluation did. */
struct EvaluationStats {
    int executed = 0;  ///< nodes whose apply() ran
    int failed = 0;    ///< of those, nodes that reported an error
    /** False when evaluate()'s pause stopped it between two nodes: what is left is marked for
     *  the next evaluate(). */
    bool complete = true;
};

/**
 * @brief A directed acyclic multigraph of nodes whose edges carry textures (paper section 3).
 *
 * Adjacency is kept per port: a node's input sources and output targets are reached in O(1)
 * (the paper's adjacency matrix, without its O(n^2) memory). Two kinds of topological lists:
 * one of the whole graph (depth-first, for animation) and one per node (the node and what it
 * reaches, for edits of that node). Both are rebuilt after a structural change, which is also
 * when nodes added since get their GPU resources (Node::init).
 *
 * A change marks nodes dirty; evaluate() runs the dirty nodes and everything downstream of them,
 * each once, in topological order, and nothing else.
 */
class Graph {
public:
    Graph();
    ~Graph();
    Graph(const Graph&) = delete;
    Graph& operator=(const Graph&) = delete;

    /**
     * @brief Takes ownership of @p node. An empty or taken @p name gets a unique one made from
     *        the type name ("Image", "Image 2", ...).
     */
    NodeId addNode(std::unique_ptr<Node> node, const std::string& name = "");
    /** @brief Removes the node and its edges; nodes it fed become dirty. Returns the node. */
    std::unique_ptr<Node> removeNode(NodeId id);
    /**
     * @brief Puts a removed node back under its old id (the undo of a removal): ids stay stable
     *        across undo and redo, and the node is listed where it was.
     * @throws LogicError when @p id is not a free slot of this graph; Error when @p name is
     *         taken or empty.
     */
    void restoreNode(NodeId id, std::unique_ptr<Node> node, const std::string& name);
    /**
     * @brief Gives node @p from the free id @p to, its edges kept (the redo of an edit that made
     *        nodes, so that they get the ids they had the first time).
     * @throws LogicError when @p from names no node or @p to is not free.
     */
    void reassignId(NodeId from, NodeId to);
    /** @brief Renames; throws Error if another node has that name, or the name is empty, holds
     *         '/' or ':', or begins or ends with a space. */
    void renameNode(NodeId id, const std::string& name);

    /**
     * @brief Connects an output to an input.
     * @throws Error when a port does not exist, the input already has a source, or the edge
     *         would make a cycle (the message names the nodes of the cycle).
     */
    void connect(Endpoint from, Endpoint to);
    void connect(NodeId from, int output, NodeId to, int input) {
        connect({from, output}, {to, input});
    }
    /** @brief Removes the edge into @p to, if any. */
    void disconnect(Endpoint to);

    std::size_t nodeCount() const { return m_liveCount; }
    bool contains(NodeId id) const;
    Node& node(NodeId id);
    const Node& node(NodeId id) const;
    /** @brief The node of that instance name, nullptr when none. */
    Node* findNode(const std::string& name);
    const Node* findNode(const std::string& name) const;
    /** @brief Ids of all nodes, in the order they were added. */
    std::vector<NodeId> nodeIds() const;
    /** @brief All edges, ordered by consumer (in the order nodes were added) then input port. */
    std::vector<Connection> connections() const;

    /** @brief Source of input @p port of @p id, or nullopt when unconnected. O(1). */
    std::optional<Endpoint> source(NodeId id, int port) const;
    /** @brief Inputs fed by output @p port of @p id. O(1). */
    const std::vector<Endpoint>& targets(NodeId id, int port) const;
    /** @brief Nodes with no edge leaving them (the results of the pipeline), in added order. */
    std::vector<NodeId> sinks() const;
    /**
     * @brief The pipeline's result when it has one: its only final node.
     * @throws Error "the pipeline has no nodes", or naming the final nodes and ending with
     *         @p howToChoose ("choose one with --node") when there are several.
     */
    NodeId onlySink(const std::string& howToChoose) const;

    /** @brief Topological list of the whole graph. */
    const std::vector<NodeId>& topologicalOrder();
    /** @brief @p id and every node it reaches, in topological order. */
    const std::vector<NodeId>& downstreamOrder(NodeId id);

    void markDirty(NodeId id);
    void markAllDirty();
    /** @brief Whether node errors go to the log (a group's inner graph leaves it to the group). */
    void setLogErrors(bool log) { m_logErrors = log; }
    /** @brief Called whenever a node becomes dirty (a group hears about edits of its inner graph).
     */
    void setDirtyCallback(std::function<void()> callback) { m_onDirty = std::move(callback); }
    bool isDirty(NodeId id) const;
    /** @brief Told around every apply() of this graph's nodes (not of a group's inner nodes,
     *         which run inside their group's apply); nullptr for none. Not owned. */
    void setApplyObserver(ApplyObserver* observer) { m_observer = observer; }

    /**
     * @brief Rebuilds lists and initialises new nodes if the structure changed, then runs dirty
     *        nodes and their downstream. A node that throws gets the error recorded (see
     *        Node::error()) and logged; the others still run.
     * @param pause asked after each node that ran (none: never): true stops the evaluation
     *        there, and what is left to run is marked dirty — as having new inputs where a
     *        source ran — so that the next evaluate() goes on: for a caller that must stop
     *        between nodes (time slices, or a newer edit arriving); an edit made meanwhile joins
     *        in, the latest value winning.
     */
    EvaluationStats evaluate(const std::function<bool()>& pause = {});

    /**
     * @brief Transient outputs, for batch renders (the CLI, scripts, sweeps), in the manner of a
     *        frame graph's transient resources: during evaluate(), a node's outputs are released
     *        (Node::releaseOutputs) once the last node that reads them in the whole-graph order
     *        has been passed, unless the node is in @p kept (what was asked for). Texture memory
     *        then grows with the widest set of live edges, not with the node count. A released
     *        node runs again, before its reader, when a reader runs in a later evaluation. Off
     *        by default: the workbench shows and thumbnails any node. Turning it off re-runs
     *        the released nodes at the next evaluate().
     */
    void setTransientOutputs(bool on, std::vector<NodeId> kept = {});
    bool transientOutputs() const { return m_transient; }

    /** @brief Output size of nodes without input and without override (default 512x512). */
    Size defaultOutputSize() const { return m_defaultSize; }
    void setDefaultOutputSize(Size size);

    /** @name Time: every node sees the current frame and time (frame / fps, in seconds).
     *  @{ */
    const Timeline& timeline() const { return m_timeline; }
    /** @brief Sets range and rate; throws Error for an empty range or a rate <= 0. */
    void setTimeline(const Timeline& timeline);
    int frame() const { return m_frame; }
    double time() const { return double(m_frame) / m_timeline.fps; }
    /**
     * @brief Goes to @p frame (any integer, inside the range or not). Animated parameters take
     *        their values at the new time (a node whose value changed becomes dirty), and nodes
     *        that read the time (Node::readsTime) become dirty. The next evaluate() runs them
     *        and what is downstream, in the order of the whole-graph topological list.
     */
    void setFrame(int frame);
    /** @} */

    /** @brief Directory against which nodes resolve relative file paths. */
    const std::string& baseDirectory() const { return m_baseDirectory; }
    void setBaseDirectory(std::string directory) { m_baseDirectory = std::move(directory); }
    /** @brief The pipeline file this graph was read from or saved to, absolute ("" for one
     *         built in code and not saved): what the provenance of an image names. */
    const std::string& pipelineFile() const { return m_pipelineFile; }
    void setPipelineFile(std::string file) { m_pipelineFile = std::move(file); }
    /** @brief The group node whose inner graph this is; nullptr for a pipeline's own graph. */
    const Node* group() const { return m_group; }

    /** @brief Calls clean() on every initialised node (needs the GL context current). */
    void releaseGpuResources();

    /** @brief Number of times the lists were rebuilt (for tests and benchmarks). */
    std::uint64_t rebuildCount() const { return m_rebuildCount; }
    /** @brief Rebuilds the lists now (normally done lazily). */
    void rebuild();

private:
    friend class Node;
    friend class GroupNode;  // sets m_group
    struct Entry;
    Entry& entry(NodeId id);
    const Entry& entry(NodeId id) const;
    void insert(NodeId id, std::unique_ptr<Node> node, const std::string& name);
    void structureChanged();
    void ensureStructure();
    bool reaches(NodeId from, NodeId to);
    void onPortsChanged(NodeId id, const std::vector<std::string>& oldInputs,
                        const std::vector<std::string>& oldOutputs);
    void run(NodeId id, EvaluationStats& stats, bool inputsRan);
    /** Transient outputs: runs again the released sources of @p id (theirs first). */
    void restoreReleasedSources(NodeId id, EvaluationStats& stats, std::vector<NodeId>& restored);
    void releaseOutputs(NodeId id);
    /** Whether one of @p e's sources ran in the current pass. */
    bool sourceRan(const Entry& e) const;
    /** A paused evaluation: marks what is left from whole-list position @p from on. */
    void markRemaining(std::size_t from);
    /** The whole-graph position of the last node reading @p id's outputs (its own if none). */
    std::size_t lastReaderIndex(NodeId id) const;
    /** Asked for, or shown by a node asked for as its own output. */
    bool isKept(NodeId id) const;
    /** Dirty, and its inputs changed (an edge, or the size its inputs default to). */
    void markInputsChanged(NodeId id);

    std::vector<std::unique_ptr<Entry>> m_entries;  // indexed by NodeId; null once removed
    std::unordered_map<std::string, NodeId> m_byName;
    std::unordered_map<std::string, int> m_nextSuffix;  // "Image" -> 3 once "Image 2" exists
    std::size_t m_liveCount = 0;
    std::vector<NodeId> m_topological;
    std::vector<NodeId> m_dirty;
    bool m_structureValid = false;
    std::uint64_t m_structureVersion = 1;
    std::uint64_t m_rebuildCount = 0;
    std::uint32_t m_epoch = 0;
    Size m_defaultSize{512, 512};
    std::function<void()> m_onDirty;
    bool m_logErrors = true;
    ApplyObserver* m_observer = nullptr;
    bool m_transient = false;
    std::vector<NodeId> m_kept;  // transient outputs: the nodes whose outputs stay
    Timeline m_timeline;
    int m_frame = 0;
    std::string m_baseDirectory;
    std::string m_pipelineFile;
    const Node* m_group = nullptr;
};

}  // namespace gratin
