#include "document/FileSettings.h"

#include <filesystem>
#include <functional>

#include "gratin/engine/core/Graph.h"
#include "gratin/engine/core/GroupNode.h"

namespace gratin::workbench {

namespace fs = std::filesystem;

namespace {

/** Calls @p change with each relative file setting of the graph (groups too) and its node. */
void forEachRelativeFile(
    Graph& graph, const std::function<void(Node&, const Setting&, const fs::path&)>& change) {
    for (NodeId id : graph.nodeIds()) {
        Node& n = graph.node(id);
        if (auto* group = dynamic_cast<GroupNode*>(&n)) forEachRelativeFile(group->inner(), change);
        for (const Setting& s : n.settings()) {
            if (s.type() != SettingType::File) continue;
            const fs::path file = s.text();
            if (!file.empty() && file.is_relative()) change(n, s, file);
        }
    }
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

}  // namespace gratin::workbench
