#include "gratin/engine/core/Grouping.h"

#include <algorithm>
#include <glm/common.hpp>
#include <map>
#include <set>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/GroupNode.h"

namespace gratin {
namespace {

/** Nodes reached from @p starts following edges forward (or backward), @p starts excluded. */
std::set<NodeId> reachedFrom(const Graph& graph, const std::set<NodeId>& starts, bool forward) {
    std::set<NodeId> seen;
    std::vector<NodeId> stack(starts.begin(), starts.end());
    while (!stack.empty()) {
        const NodeId id = stack.back();
        stack.pop_back();
        const Node& n = graph.node(id);
        auto visit = [&](NodeId next) {
            if (!starts.count(next) && seen.insert(next).second) stack.push_back(next);
        };
        if (forward) {
            for (int port = 0; port < n.outputCount(); ++port)
                for (const Endpoint& t : graph.targets(id, port)) visit(t.node);
        } else {
            for (int port = 0; port < n.inputCount(); ++port)
                if (auto s = graph.source(id, port)) visit(s->node);
        }
    }
    return seen;
}

/** @p base, or base_2, base_3 ... whichever is not in @p taken yet. */
std::string uniqueName(const std::string& base, std::set<std::string>& taken) {
    std::string name = base;
    for (int n = 2; taken.count(name); ++n) name = base + "_" + std::to_string(n);
    taken.insert(name);
    return name;
}

template <class Proxy>
Proxy& addProxy(Graph& inner, const std::string& port, glm::vec2 position) {
    auto node = Proxy::handle().createInstance();
    auto& proxy = dynamic_cast<Proxy&>(*node);
    proxy.setPort(port);
    proxy.setPosition(position);
    inner.addNode(std::move(node),
                  std::string(Proxy::kTypeId == GroupInputNode::kTypeId ? "in " : "out ") + port);
    return proxy;
}

}  // namespace

NodeId groupNodes(Graph& graph, const std::vector<NodeId>& nodes, const std::string& name) {
    if (nodes.empty()) throw Error("nothing to group: the selection is empty");
    const std::set<NodeId> selected(nodes.begin(), nodes.end());
    for (NodeId id : selected) {
        const Node& n = graph.node(id);  // throws for an unknown id
        if (dynamic_cast<const GroupInputNode*>(&n) || dynamic_cast<const GroupOutputNode*>(&n))
            throw Error("cannot group: node '" + n.name() + "' is a port of the group it is in");
    }
    // An outside node both reached from and reaching the selection would sit in a cycle
    // through the group.
    const std::set<NodeId> after = reachedFrom(graph, selected, true);
    for (NodeId id : reachedFrom(graph, selected, false))
        if (after.count(id))
            throw Error("cannot group: node '" + graph.node(id).name() +
                        "' is outside the selection but between selected nodes");

    const std::vector<Connection> edges = graph.connections();
    auto group = GroupNode::handle().createInstance();
    auto& g = dynamic_cast<GroupNode&>(*group);
    Graph& inner = g.inner();
    inner.setBaseDirectory(graph.baseDirectory());
    inner.setDefaultOutputSize(graph.defaultOutputSize());
    inner.setTimeline(graph.timeline());
    inner.setFrame(graph.frame());

    // Move the nodes, in the order they were added, keeping their names.
    std::map<NodeId, NodeId> moved;
    glm::vec2 centre{0.f}, left{1e30f}, right{-1e30f};
    for (NodeId id : graph.nodeIds()) {
        if (!selected.count(id)) continue;
        std::unique_ptr<Node> node = graph.removeNode(id);
        centre += node->position();
        left = glm::min(left, node->position());
        right = glm::max(right, node->position());
        const std::string nodeName = node->name();
        moved[id] = inner.addNode(std::move(node), nodeName);
    }
    centre /= float(selected.size());

    std::set<std::string> inputNames, outputNames;
    std::map<Endpoint, NodeId> inputProxyOf, outputProxyOf;
    std::vector<std::pair<Endpoint, std::string>> outerInputs;   // outside source -> group port
    std::vector<std::pair<std::string, Endpoint>> outerOutputs;  // group port -> outside target
    for (const Connection& c : edges) {
        const bool fromInside = selected.count(c.from.node) > 0;
        const bool toInside = selected.count(c.to.node) > 0;
        if (fromInside && toInside) {
            inner.connect(moved[c.from.node], c.from.port, moved[c.to.node], c.to.port);
        } else if (toInside) {
            const Endpoint target{moved[c.to.node], c.to.port};
            auto it = inputProxyOf.find(c.from);
            if (it == inputProxyOf.end()) {
                const std::string port = uniqueName(
                    inner.node(target.node).inputNames()[std::size_t(target.port)], inputNames);
                auto& proxy = addProxy<GroupInputNode>(inner, port, {left.x - 150.f, centre.y});
                it = inputProxyOf.emplace(c.from, proxy.id()).first;
                outerInputs.push_back({c.from, port});
            }
            inner.connect(it->second, 0, target.node, target.port);
        } else if (fromInside) {
            const Endpoint source{moved[c.from.node], c.from.port};
            auto it = outputProxyOf.find(source);
            if (it == outputProxyOf.end()) {
                const std::string port = uniqueName(
                    inner.node(source.node).outputNames()[std::size_t(source.port)], outputNames);
                auto& proxy = addProxy<GroupOutputNode>(inner, port, {right.x + 150.f, centre.y});
                inner.connect(source.node, source.port, proxy.id(), 0);
                it = outputProxyOf.emplace(source, proxy.id()).first;
            }
            outerOutputs.push_back(
                {dynamic_cast<GroupOutputNode&>(inner.node(it->second)).port(), c.to});
        }
    }
    // Selected nodes whose results fed nothing (the pipeline's results) stay visible: their
    // first output becomes a group output too.
    for (const auto& [before, now] : moved) {
        Node& n = inner.node(now);
        if (n.outputCount() == 0 || outputProxyOf.count(Endpoint{now, 0})) continue;
        bool fedSomething = false;
        for (const Connection& c : edges) fedSomething = fedSomething || c.from.node == before;
        if (fedSomething) continue;
        auto& proxy = addProxy<GroupOutputNode>(inner, uniqueName(n.outputNames()[0], outputNames),
                                                {right.x + 150.f, centre.y});
        inner.connect(now, 0, proxy.id(), 0);
        outputProxyOf.emplace(Endpoint{now, 0}, proxy.id());
    }
    g.refreshPorts();
    g.setPosition(centre);
    const NodeId groupId = graph.addNode(std::move(group), name.empty() ? "Group" : name);
    for (const auto& [source, port] : outerInputs)
        graph.connect(source, {groupId, g.inputIndex(port)});
    for (const auto& [port, target] : outerOutputs)
        graph.connect({groupId, g.outputIndex(port)}, target);
    return groupId;
}

std::vector<NodeId> ungroupNode(Graph& graph, NodeId groupId) {
    auto* group = dynamic_cast<GroupNode*>(&graph.node(groupId));
    if (!group) throw Error("node '" + graph.node(groupId).name() + "' is not a group");
    Graph& inner = group->inner();
    // What the group is connected to outside.
    std::vector<std::optional<Endpoint>> outerSource(std::size_t(group->inputCount()));
    for (int port = 0; port < group->inputCount(); ++port)
        outerSource[std::size_t(port)] = graph.source(groupId, port);
    std::vector<std::vector<Endpoint>> outerTargets(std::size_t(group->outputCount()));
    for (int port = 0; port < group->outputCount(); ++port)
        outerTargets[std::size_t(port)] = graph.targets(groupId, port);
    std::map<NodeId, int> inputPortOf, outputPortOf;
    for (int port = 0; port < group->inputCount(); ++port)
        inputPortOf[group->inputProxy(port)] = port;
    for (int port = 0; port < group->outputCount(); ++port)
        outputPortOf[group->outputProxy(port)] = port;

    const std::vector<Connection> edges = inner.connections();
    std::map<NodeId, NodeId> moved;
    std::vector<NodeId> restored;
    for (NodeId id : inner.nodeIds()) {
        if (inputPortOf.count(id) || outputPortOf.count(id)) continue;
        std::unique_ptr<Node> node = inner.removeNode(id);
        const std::string nodeName = node->name();
        moved[id] = graph.addNode(std::move(node), nodeName);
        restored.push_back(moved[id]);
    }
    graph.removeNode(groupId);
    for (const Connection& c : edges) {
        const bool fromProxy = inputPortOf.count(c.from.node) > 0;
        const bool toProxy = outputPortOf.count(c.to.node) > 0;
        if (fromProxy && toProxy) continue;  // an input passed straight through: rewired below
        if (fromProxy) {
            if (const auto& source = outerSource[std::size_t(inputPortOf[c.from.node])])
                graph.connect(*source, {moved[c.to.node], c.to.port});
        } else if (toProxy) {
            for (const Endpoint& target : outerTargets[std::size_t(outputPortOf[c.to.node])])
                graph.connect({moved[c.from.node], c.from.port}, target);
        } else {
            graph.connect(moved[c.from.node], c.from.port, moved[c.to.node], c.to.port);
        }
    }
    // Inputs passed straight to outputs: connect the outside source to the outside targets.
    for (const Connection& c : edges)
        if (inputPortOf.count(c.from.node) && outputPortOf.count(c.to.node))
            if (const auto& source = outerSource[std::size_t(inputPortOf[c.from.node])])
                for (const Endpoint& target : outerTargets[std::size_t(outputPortOf[c.to.node])])
                    graph.connect(*source, target);
    return restored;
}

Node* findNodeByPath(Graph& graph, const std::string& path) {
    Graph* current = &graph;
    std::size_t start = 0;
    while (true) {
        const std::size_t slash = path.find('/', start);
        Node* node = current->findNode(
            path.substr(start, slash == std::string::npos ? std::string::npos : slash - start));
        if (!node || slash == std::string::npos) return node;
        auto* group = dynamic_cast<GroupNode*>(node);
        if (!group) return nullptr;
        current = &group->inner();
        start = slash + 1;
    }
}

const Node& outermostNode(const Node& node) {
    const Node* top = &node;
    while (top->graph() && top->graph()->group()) top = top->graph()->group();
    return *top;
}

}  // namespace gratin
