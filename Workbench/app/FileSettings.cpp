#include "FileSettings.h"

#include <filesystem>

#include "gratin/engine/Graph.h"
#include "gratin/engine/GroupNode.h"
#include "gratin/nodes/GenericObjectNode.h"
#include "gratin/nodes/ImageLoaderNode.h"
#include "gratin/nodes/ImageSaverNode.h"

namespace gratin::workbench {

namespace fs = std::filesystem;

std::optional<FileSetting> fileSettingOf(Node& n) {
    using nodes::GenericObjectNode, nodes::ImageLoaderNode, nodes::ImageSaverNode;
    if (auto* loader = dynamic_cast<ImageLoaderNode*>(&n))
        return FileSetting{
            loader->file(),
            [](Node& m, const std::string& f) { static_cast<ImageLoaderNode&>(m).setFile(f); },
            "Images (*.exr *.png *.jpg *.jpeg *.tif *.tiff);;All files (*)"};
    if (auto* saver = dynamic_cast<ImageSaverNode*>(&n))
        return FileSetting{
            saver->file(),
            [](Node& m, const std::string& f) { static_cast<ImageSaverNode&>(m).setFile(f); },
            "Images (*.exr *.png);;All files (*)"};
    if (auto* object = dynamic_cast<GenericObjectNode*>(&n))
        return FileSetting{object->meshFile(),
                           [](Node& m, const std::string& f) {
                               static_cast<GenericObjectNode&>(m).setMeshFile(f);
                           },
                           "Meshes (*.obj *.ply *.stl *.vtp *.vtk *.gltf *.glb);;All files (*)"};
    return std::nullopt;
}

namespace {

/** Calls @p change with each relative file setting of the graph (groups too) and its node. */
void forEachRelativeFile(Graph& graph,
                         const std::function<void(Node&, const FileSetting&)>& change) {
    for (NodeId id : graph.nodeIds()) {
        Node& n = graph.node(id);
        if (auto* group = dynamic_cast<GroupNode*>(&n)) forEachRelativeFile(group->inner(), change);
        const auto setting = fileSettingOf(n);
        if (setting && !setting->file.empty() && !fs::path(setting->file).is_absolute())
            change(n, *setting);
    }
}

}  // namespace

void rebaseFileSettings(Graph& graph, const std::string& oldBaseText,
                        const std::string& newBaseText) {
    const fs::path oldBase = fs::absolute(oldBaseText).lexically_normal();
    const fs::path newBase = fs::absolute(newBaseText).lexically_normal();
    if (oldBase == newBase) return;
    forEachRelativeFile(graph, [&](Node& n, const FileSetting& s) {
        const fs::path target = (oldBase / s.file).lexically_normal();
        s.set(n, target.lexically_relative(newBase).string());
    });
}

void makeFileSettingsAbsolute(Graph& graph, const std::string& baseText) {
    const fs::path base = fs::absolute(baseText).lexically_normal();
    forEachRelativeFile(graph, [&](Node& n, const FileSetting& s) {
        s.set(n, (base / s.file).lexically_normal().string());
    });
}

}  // namespace gratin::workbench
