#include "gratin/engine/core/Graph.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Log.h"
#include "gratin/engine/core/Text.h"

namespace gratin {

struct Graph::Entry {
    std::unique_ptr<Node> node;
    std::vector<std::optional<Endpoint>> inputs;  // one source per input port
    std::vector<std::vector<Endpoint>> outputs;   // any number of targets per output port
    bool dirty = true;
    bool initialized = false;
    bool scheduled = false;     // dirty when evaluate() started
    bool inputsTouched = true;  // edges or default size changed since the last run
    bool ran = false;           // scratch flag of evaluate()
    bool released = false;      // transient outputs: freed, to run again before a reader runs
    std::string loggedError;    // last error written to the log
    std::uint32_t mark = 0;     // scratch epoch of graph walks
    std::size_t topologicalIndex = 0;
    std::vector<NodeId> downstream;  // cached per-node topological list
    std::uint64_t downstreamVersion = 0;
};

namespace {

std::uint32_t index(NodeId id) {
    return static_cast<std::uint32_t>(id);
}

}  // namespace

Graph::Graph() = default;

Graph::~Graph() = default;

Graph::Entry& Graph::entry(NodeId id) {
    return const_cast<Entry&>(static_cast<const Graph*>(this)->entry(id));
}

const Graph::Entry& Graph::entry(NodeId id) const {
    if (!contains(id))
        throw LogicError("no node with id " + std::to_string(index(id)) + " in the graph");
    return *m_entries[index(id)];
}

bool Graph::contains(NodeId id) const {
    return index(id) < m_entries.size() && m_entries[index(id)] != nullptr;
}

Node& Graph::node(NodeId id) {
    return *entry(id).node;
}
const Node& Graph::node(NodeId id) const {
    return *entry(id).node;
}

Node* Graph::findNode(const std::string& name) {
    return const_cast<Node*>(static_cast<const Graph*>(this)->findNode(name));
}

const Node* Graph::findNode(const std::string& name) const {
    auto it = m_byName.find(name);
    return it == m_byName.end() ? nullptr : m_entries[index(it->second)]->node.get();
}

std::vector<NodeId> Graph::nodeIds() const {
    std::vector<NodeId> ids;
    ids.reserve(m_liveCount);
    for (std::uint32_t i = 0; i < m_entries.size(); ++i)
        if (m_entries[i]) ids.push_back(NodeId{i});
    return ids;
}

NodeId Graph::addNode(std::unique_ptr<Node> node, const std::string& name) {
    if (!node) throw LogicError("cannot add a null node");
    std::string unique = name.empty() ? node->typeInfo().name : name;
    if (unique.empty()) unique = "node";
    if (findNode(unique)) {
        // "lighting 2" taken too: "lighting 3", not "lighting 2 2".
        std::string stem = unique;
        if (const auto space = stem.find_last_of(' ');
            space != std::string::npos && space + 1 < stem.size() && space > 0 &&
            stem.find_first_not_of("0123456789", space + 1) == std::string::npos)
            stem.resize(space);
        int& suffix = m_nextSuffix.try_emplace(stem, 2).first->second;
        while (findNode(unique = stem + " " + std::to_string(suffix))) ++suffix;
    }
    const NodeId id{std::uint32_t(m_entries.size())};
    m_entries.emplace_back();
    insert(id, std::move(node), unique);
    return id;
}

void Graph::restoreNode(NodeId id, std::unique_ptr<Node> node, const std::string& name) {
    if (!node) throw LogicError("cannot restore a null node");
    if (index(id) >= m_entries.size() || m_entries[index(id)])
        throw LogicError("node id " + std::to_string(index(id)) + " is not free in the graph");
    if (name.empty() || findNode(name))
        throw Error("cannot restore node '" + name + "': the name is empty or taken");
    insert(id, std::move(node), name);
}

void Graph::insert(NodeId id, std::unique_ptr<Node> node, const std::string& name) {
    auto e = std::make_unique<Entry>();
    node->m_graph = this;
    node->m_id = id;
    node->m_name = name;
    m_byName.emplace(name, id);
    e->inputs.resize(std::size_t(node->inputCount()));
    e->outputs.resize(std::size_t(node->outputCount()));
    e->node = std::move(node);
    m_entries[index(id)] = std::move(e);
    ++m_liveCount;
    m_dirty.push_back(id);
    structureChanged();
}

void Graph::reassignId(NodeId from, NodeId to) {
    if (from == to) return;
    entry(from);  // throws for an unknown id
    if (index(to) >= m_entries.size() || m_entries[index(to)])
        throw LogicError("node id " + std::to_string(index(to)) + " is not free in the graph");
    std::unique_ptr<Entry> moved = std::move(m_entries[index(from)]);
    // Edges name nodes by id: rewrite both ends of every edge of the node.
    for (int port = 0; port < int(moved->inputs.size()); ++port)
        if (const auto& source = moved->inputs[std::size_t(port)])
            for (Endpoint& t : entry(source->node).outputs[std::size_t(source->port)])
                if (t == Endpoint{from, port}) t.node = to;
    for (auto& targets : moved->outputs)
        for (const Endpoint& t : targets) entry(t.node).inputs[std::size_t(t.port)]->node = to;
    moved->node->m_id = to;
    m_byName[moved->node->m_name] = to;
    std::replace(m_dirty.begin(), m_dirty.end(), from, to);
    m_entries[index(to)] = std::move(moved);
    structureChanged();
}

std::unique_ptr<Node> Graph::removeNode(NodeId id) {
    Entry& e = entry(id);
    for (int port = 0; port < int(e.inputs.size()); ++port) disconnect({id, port});
    for (auto& targets : e.outputs) {
        for (const Endpoint& t : targets) {
            entry(t.node).inputs[std::size_t(t.port)].reset();
            markInputsChanged(t.node);
        }
        targets.clear();
    }
    std::unique_ptr<Node> node = std::move(e.node);
    if (e.initialized) node->clean();
    node->m_graph = nullptr;
    node->m_id = kNoNode;
    m_byName.erase(node->m_name);
    m_entries[index(id)].reset();
    --m_liveCount;
    structureChanged();
    return node;
}

NodeId Graph::onlySink(const std::string& howToChoose) const {
    const std::vector<NodeId> ends = sinks();
    if (ends.size() == 1) return ends.front();
    if (ends.empty()) throw Error("the pipeline has no nodes");
    std::vector<std::string> names;
    for (NodeId id : ends) names.push_back("'" + node(id).name() + "'");
    throw Error("the pipeline has several final nodes (" + join(names) + "); " + howToChoose);
}

void Graph::renameNode(NodeId id, const std::string& name) {
    Node& n = node(id);
    if (name.empty()) throw Error("a node name cannot be empty");
    if (name.find_first_of("/:") != std::string::npos)
        throw Error(
            "a node name cannot hold '/' (it separates groups in paths) or ':' (it names "
            "settings on the command line): '" +
            name + "'");
    if (name.front() == ' ' || name.back() == ' ')
        throw Error("a node name cannot begin or end with a space: '" + name + "'");
    if (const Node* other = findNode(name); other && other != &n)
        throw Error("another node is already named '" + name + "'");
    m_byName.erase(n.m_name);
    n.m_name = name;
    m_byName.emplace(name, id);
}

void Graph::connect(Endpoint from, Endpoint to) {
    const Node& producer = node(from.node);
    const Node& consumer = node(to.node);
    if (from.port < 0 || from.port >= producer.outputCount())
        throw Error("node '" + producer.name() + "' has no output " + std::to_string(from.port));
    if (to.port < 0 || to.port >= consumer.inputCount())
        throw Error("node '" + consumer.name() + "' has no input " + std::to_string(to.port));
    Entry& target = entry(to.node);
    if (const auto& existing = target.inputs[std::size_t(to.port)]) {
        if (*existing == from) return;
        throw Error("input '" + consumer.inputNames()[std::size_t(to.port)] + "' of node '" +
                    consumer.name() + "' is already connected to '" + node(existing->node).name() +
                    "'; disconnect it first");
    }
    if (from.node == to.node || reaches(to.node, from.node))
        throw Error("connecting '" + producer.name() + "' to '" + consumer.name() +
                    "' would make a cycle: '" + consumer.name() + "' already feeds '" +
                    producer.name() + "'" + (from.node == to.node ? " (same node)" : ""));
    target.inputs[std::size_t(to.port)] = from;
    entry(from.node).outputs[std::size_t(from.port)].push_back(to);
    markInputsChanged(to.node);
    structureChanged();
}

void Graph::disconnect(Endpoint to) {
    Entry& target = entry(to.node);
    if (to.port < 0 || to.port >= int(target.inputs.size())) return;
    auto& source = target.inputs[std::size_t(to.port)];
    if (!source) return;
    auto& targets = entry(source->node).outputs[std::size_t(source->port)];
    std::erase(targets, to);
    source.reset();
    markInputsChanged(to.node);
    structureChanged();
}

std::vector<Connection> Graph::connections() const {
    std::vector<Connection> out;
    for (std::uint32_t i = 0; i < m_entries.size(); ++i) {
        if (!m_entries[i]) continue;
        const auto& inputs = m_entries[i]->inputs;
        for (int port = 0; port < int(inputs.size()); ++port)
            if (inputs[std::size_t(port)])
                out.push_back({*inputs[std::size_t(port)], {NodeId{i}, port}});
    }
    return out;
}

std::optional<Endpoint> Graph::source(NodeId id, int port) const {
    const Entry& e = entry(id);
    if (port < 0 || port >= int(e.inputs.size())) return std::nullopt;
    return e.inputs[std::size_t(port)];
}

const std::vector<Endpoint>& Graph::targets(NodeId id, int port) const {
    static const std::vector<Endpoint> none;
    const Entry& e = entry(id);
    if (port < 0 || port >= int(e.outputs.size())) return none;
    return e.outputs[std::size_t(port)];
}

std::vector<NodeId> Graph::sinks() const {
    std::vector<NodeId> out;
    for (std::uint32_t i = 0; i < m_entries.size(); ++i) {
        if (!m_entries[i]) continue;
        const auto& outputs = m_entries[i]->outputs;
        if (std::all_of(outputs.begin(), outputs.end(), [](const auto& t) { return t.empty(); }))
            out.push_back(NodeId{i});
    }
    return out;
}

bool Graph::reaches(NodeId from, NodeId to) {
    // Depth-first over output edges; marks with a fresh epoch instead of clearing flags.
    const std::uint32_t epoch = ++m_epoch;
    std::vector<NodeId> stack{from};
    while (!stack.empty()) {
        const NodeId id = stack.back();
        stack.pop_back();
        if (id == to) return true;
        Entry& e = entry(id);
        if (e.mark == epoch) continue;
        e.mark = epoch;
        for (const auto& targets : e.outputs)
            for (const Endpoint& t : targets) stack.push_back(t.node);
    }
    return false;
}

void Graph::structureChanged() {
    m_structureValid = false;
    ++m_structureVersion;
}

void Graph::rebuild() {
    // Iterative depth-first search; reverse post-order is a topological order.
    m_topological.clear();
    m_topological.reserve(m_liveCount);
    const std::uint32_t epoch = ++m_epoch;
    struct Frame {
        NodeId id;
        std::size_t port;
        std::size_t target;
    };
    std::vector<Frame> stack;
    for (std::uint32_t i = 0; i < m_entries.size(); ++i) {
        if (!m_entries[i] || m_entries[i]->mark == epoch) continue;
        m_entries[i]->mark = epoch;
        stack.push_back({NodeId{i}, 0, 0});
        while (!stack.empty()) {
            Frame& f = stack.back();
            Entry& e = *m_entries[index(f.id)];
            bool descended = false;
            // descended first: after a push_back, f may refer to freed storage.
            while (!descended && f.port < e.outputs.size()) {
                const auto& targets = e.outputs[f.port];
                if (f.target >= targets.size()) {
                    ++f.port;
                    f.target = 0;
                    continue;
                }
                const NodeId next = targets[f.target++].node;
                Entry& n = *m_entries[index(next)];
                if (n.mark != epoch) {
                    n.mark = epoch;
                    stack.push_back({next, 0, 0});
                    descended = true;
                }
            }
            if (!descended) {
                m_topological.push_back(f.id);
                stack.pop_back();
            }
        }
    }
    std::reverse(m_topological.begin(), m_topological.end());
    for (std::size_t i = 0; i < m_topological.size(); ++i)
        m_entries[index(m_topological[i])]->topologicalIndex = i;
    m_structureValid = true;
    ++m_rebuildCount;
}

void Graph::ensureStructure() {
    if (!m_structureValid) rebuild();
}

const std::vector<NodeId>& Graph::topologicalOrder() {
    ensureStructure();
    return m_topological;
}

const std::vector<NodeId>& Graph::downstreamOrder(NodeId id) {
    ensureStructure();
    Entry& e = entry(id);
    if (e.downstreamVersion == m_structureVersion) return e.downstream;
    // Mark what @p id reaches, then keep the marked nodes of the global list from its position.
    const std::uint32_t epoch = ++m_epoch;
    std::vector<NodeId> stack{id};
    std::size_t reached = 0;
    while (!stack.empty()) {
        Entry& n = entry(stack.back());
        stack.pop_back();
        if (n.mark == epoch) continue;
        n.mark = epoch;
        ++reached;
        for (const auto& targets : n.outputs)
            for (const Endpoint& t : targets) stack.push_back(t.node);
    }
    e.downstream.clear();
    e.downstream.reserve(reached);
    for (std::size_t i = e.topologicalIndex;
         i < m_topological.size() && e.downstream.size() < reached; ++i)
        if (m_entries[index(m_topological[i])]->mark == epoch)
            e.downstream.push_back(m_topological[i]);
    e.downstreamVersion = m_structureVersion;
    return e.downstream;
}

void Graph::markDirty(NodeId id) {
    Entry& e = entry(id);
    if (e.dirty) return;
    e.dirty = true;
    m_dirty.push_back(id);
    if (m_onDirty) m_onDirty();
}

void Graph::markInputsChanged(NodeId id) {
    entry(id).inputsTouched = true;
    markDirty(id);
}

void Graph::markAllDirty() {
    for (NodeId id : nodeIds()) markDirty(id);
}

bool Graph::isDirty(NodeId id) const {
    return entry(id).dirty;
}

void Graph::setDefaultOutputSize(Size size) {
    if (!size.valid())
        throw Error("default output size " + size.toString() + " is not between 1x1 and " +
                    std::to_string(kMaxTextureSize) + "x" + std::to_string(kMaxTextureSize));
    if (size == m_defaultSize) return;
    m_defaultSize = size;
    for (NodeId id : nodeIds()) markInputsChanged(id);
}

void Graph::setTimeline(const Timeline& timeline) {
    if (timeline.lastFrame < timeline.firstFrame)
        throw Error("the last frame (" + std::to_string(timeline.lastFrame) +
                    ") is before the first one (" + std::to_string(timeline.firstFrame) + ")");
    if (!(timeline.fps > 0.0) || !std::isfinite(timeline.fps))
        throw Error("the frame rate must be positive, got " + std::to_string(timeline.fps));
    const bool rateChanged = timeline.fps != m_timeline.fps;
    m_timeline = timeline;
    if (rateChanged) setFrame(m_frame);  // the same frame is another time now
}

void Graph::setFrame(int frame) {
    m_frame = frame;
    const double t = time();
    for (auto& e : m_entries) {
        if (!e) continue;
        Node& n = *e->node;
        n.parameters().applyTime(t);  // marks the node dirty when a value changes
        n.onFrameChanged(m_timeline, frame);
        if (n.readsTime()) markDirty(n.id());
    }
}

void Graph::run(NodeId id, EvaluationStats& stats, bool inputsRan) {
    Entry& e = entry(id);
    Node& n = *e.node;
    n.clearError();
    n.m_inputsChanged = inputsRan || e.inputsTouched;
    e.inputsTouched = false;
    bool observed = false;
    try {
        // New nodes (and nodes whose init failed) get their GPU resources on their first run,
        // which follows the structural rebuild that added them.
        if (!e.initialized) {
            n.init();
            e.initialized = true;
        }
        if (m_observer) {
            m_observer->beforeApply(n);
            observed = true;
        }
        n.apply();
    } catch (const std::exception& ex) {
        n.setError(ex.what());
    }
    if (observed) m_observer->afterApply(n);
    n.m_inputsChanged = false;
    ++stats.executed;
    if (n.error().empty()) {
        e.loggedError.clear();
        return;
    }
    ++stats.failed;
    if (m_logErrors && n.error() != e.loggedError) {  // once, not at every frame of an animation
        logError("node '" + n.name() + "': " + n.error());
        e.loggedError = n.error();
    }
}

EvaluationStats Graph::evaluate(const std::function<bool()>& pause) {
    ensureStructure();
    EvaluationStats stats;
    // Marks made while nodes run (a node dirtying another) wait for the next evaluate().
    std::vector<NodeId> dirty = std::exchange(m_dirty, {});
    std::erase_if(dirty, [this](NodeId id) { return !contains(id); });
    for (NodeId id : dirty) {
        Entry& e = entry(id);
        e.dirty = false;
        e.scheduled = true;
    }
    const auto paused = [&] { return pause && stats.executed > 0 && pause(); };
    if (dirty.size() == 1 && !m_transient) {
        // The common interactive case: one edited node, its own topological list.
        const std::vector<NodeId>& order = downstreamOrder(dirty.front());
        for (std::size_t k = 0; k < order.size(); ++k) {
            if (paused()) {
                // Everything left is downstream of the edited node, which ran.
                for (; k < order.size(); ++k) markInputsChanged(order[k]);
                stats.complete = false;
                break;
            }
            run(order[k], stats, order[k] != dirty.front());
        }
    } else if (!dirty.empty() || m_transient) {
        // Several changes: one pass over the whole list, running a node if it was dirty or one
        // of its sources ran in this pass. Transient outputs: each node's outputs are released
        // once its last reader has been passed.
        std::vector<std::vector<NodeId>> releaseAt(m_transient ? m_topological.size() : 0);
        if (m_transient)
            for (NodeId id : m_topological) releaseAt[lastReaderIndex(id)].push_back(id);
        std::vector<NodeId> restored;  // released nodes run again for a reader in this pass
        for (std::size_t i = 0; i < m_topological.size(); ++i) {
            const NodeId id = m_topological[i];
            Entry& e = entry(id);
            const bool inputsRan = sourceRan(e);
            e.ran = e.scheduled || inputsRan;
            if (e.ran && paused()) {
                markRemaining(i);
                stats.complete = false;
                break;
            }
            if (e.ran) {
                restoreReleasedSources(id, stats, restored);
                e.released = false;
                run(id, stats, inputsRan);
            }
            if (!m_transient) continue;
            for (NodeId done : releaseAt[i]) releaseOutputs(done);
            std::erase_if(restored, [&](NodeId r) {
                if (lastReaderIndex(r) > i) return false;
                releaseOutputs(r);
                return true;
            });
        }
    }
    for (NodeId id : dirty) entry(id).scheduled = false;
    return stats;
}

bool Graph::sourceRan(const Entry& e) const {
    for (const auto& source : e.inputs)
        if (source && entry(source->node).ran) return true;
    return false;
}

void Graph::markRemaining(std::size_t from) {
    // In order, so that a node sees whether its sources ran in this pass (those before
    // @p from) and not the stale flags of an earlier pass (those after it, cleared here).
    for (std::size_t j = from; j < m_topological.size(); ++j) {
        const NodeId id = m_topological[j];
        Entry& e = entry(id);
        const bool inputsRan = sourceRan(e);
        const bool due = e.scheduled;
        e.ran = false;
        if (inputsRan)
            markInputsChanged(id);
        else if (due)
            markDirty(id);
    }
}

void Graph::restoreReleasedSources(NodeId id, EvaluationStats& stats,
                                   std::vector<NodeId>& restored) {
    for (const auto& source : entry(id).inputs) {
        if (!source || !entry(source->node).released) continue;
        restoreReleasedSources(source->node, stats, restored);
        entry(source->node).released = false;
        run(source->node, stats, true);
        restored.push_back(source->node);
    }
}

std::size_t Graph::lastReaderIndex(NodeId id) const {
    const Entry& e = entry(id);
    std::size_t last = e.topologicalIndex;
    for (const auto& targets : e.outputs)
        for (const Endpoint& t : targets) last = std::max(last, entry(t.node).topologicalIndex);
    return last;
}

bool Graph::isKept(NodeId id) const {
    if (std::find(m_kept.begin(), m_kept.end(), id) != m_kept.end()) return true;
    // A kept node may show a source's texture as its own (a saver passes its input on).
    const Node& node = *entry(id).node;
    for (NodeId k : m_kept) {
        if (!contains(k)) continue;
        const Node& shown = *entry(k).node;
        for (int p = 0; p < shown.outputCount(); ++p)
            for (int q = 0; q < node.outputCount(); ++q)
                if (shown.outputTexture(p) && shown.outputTexture(p) == node.outputTexture(q))
                    return true;
    }
    return false;
}

void Graph::releaseOutputs(NodeId id) {
    Entry& e = entry(id);
    if (!e.released && e.initialized && !isKept(id)) e.released = e.node->releaseOutputs();
}

void Graph::setTransientOutputs(bool on, std::vector<NodeId> kept) {
    m_transient = on;
    m_kept = std::move(kept);
    // A released node that must now hold its outputs runs at the next evaluate().
    for (auto& e : m_entries)
        if (e && e->released && (!on || isKept(e->node->id()))) {
            e->released = false;
            markDirty(e->node->id());
        }
}

void Graph::releaseGpuResources() {
    for (auto& e : m_entries) {
        if (!e || !e->initialized) continue;
        e->node->clean();
        e->initialized = false;
        e->released = false;
        markDirty(e->node->id());
    }
}

void Graph::onPortsChanged(NodeId id, const std::vector<std::string>& oldInputs,
                           const std::vector<std::string>& oldOutputs) {
    Entry& e = entry(id);
    Node& n = *e.node;
    // Edges survive on ports whose names survive; the others are dropped. Every endpoint of
    // this node is first taken out of its sources' lists, then the kept ones are put back, so a
    // source feeding several of its inputs keeps one entry per edge.
    for (const auto& source : e.inputs)
        if (source)
            std::erase_if(entry(source->node).outputs[std::size_t(source->port)],
                          [id](const Endpoint& t) { return t.node == id; });
    std::vector<std::optional<Endpoint>> inputs(std::size_t(n.inputCount()));
    for (std::size_t old = 0; old < e.inputs.size(); ++old) {
        const int now = n.inputIndex(oldInputs[old]);
        if (e.inputs[old] && now >= 0) inputs[std::size_t(now)] = e.inputs[old];
    }
    for (int port = 0; port < int(inputs.size()); ++port)
        if (const auto& source = inputs[std::size_t(port)])
            entry(source->node).outputs[std::size_t(source->port)].push_back({id, port});

    std::vector<std::vector<Endpoint>> outputs(std::size_t(n.outputCount()));
    for (std::size_t old = 0; old < e.outputs.size(); ++old) {
        const int now = n.outputIndex(oldOutputs[old]);
        for (const Endpoint& t : e.outputs[old]) {
            auto& in = entry(t.node).inputs[std::size_t(t.port)];
            if (now >= 0) {
                in = Endpoint{id, now};
                outputs[std::size_t(now)].push_back(t);
            } else {
                in.reset();
            }
            markInputsChanged(t.node);
        }
    }
    e.inputs = std::move(inputs);
    e.outputs = std::move(outputs);
    markInputsChanged(id);
    structureChanged();
}

}  // namespace gratin
