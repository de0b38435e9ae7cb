#include "gratin/engine/io/FileSettings.h"

#include <filesystem>

#include "gratin/engine/core/Graph.h"
#include "gratin/engine/core/GroupNode.h"

namespace gratin {

namespace fs = std::filesystem;

namespace {

void visitFileSettings(
    const Graph& graph, const std::string& prefix,
    const std::function<void(const std::string&, Node&, const Setting&)>& visit) {
    for (NodeId id : graph.nodeIds()) {
        Node& n = const_cast<Graph&>(graph).node(id);
        const std::string path = prefix + n.name();
        if (auto* group = dynamic_cast<GroupNode*>(&n))
            visitFileSettings(group->inner(), path + "/", visit);
        for (const Setting& s : n.settings())
            if (s.type() == SettingType::File && !s.text().empty()) visit(path, n, s);
    }
}

}  // namespace

void forEachFileSetting(
    const Graph& graph,
    const std::function<void(const std::string& path, Node&, const Setting&)>& visit) {
    visitFileSettings(graph, "", visit);
}

namespace {

/** Calls @p change with each relative file setting of the graph (groups too) and its node. */
void forEachRelativeFile(
    Graph& graph, const std::function<void(Node&, const Setting&, const fs::path&)>& change) {
    forEachFileSetting(graph, [&](const std::string&, Node& n, const Setting& s) {
        const fs::path file = s.text();
        if (file.is_relative()) change(n, s, file);
    });
}

}  // namespace

void rebaseFileSettings(Graph& graph, const std::string& oldBaseText,
                        const std::string& newBaseText) {
    const fs::path oldBase = fs::absolute(oldBaseText).lexically_normal();
    const fs::path newBase = fs::absolute(newBaseText).lexically_normal();
    if (oldBase == newBase) return;
    forEachRelativeFile(graph, [&](Node& n, const Setting& s, const fs::path& file) {
        const fs::path target = (oldBase / file).lexically_normal();
        n.setSetting(s.name(), target.lexically_relative(newBase).string());
    });
}

void makeFileSettingsAbsolute(Graph& graph, const std::string& baseText) {
    const fs::path base = fs::absolute(baseText).lexically_normal();
    forEachRelativeFile(graph, [&](Node& n, const Setting& s, const fs::path& file) {
        n.setSetting(s.name(), (base / file).lexically_normal().string());
    });
}

}  // namespace gratin
