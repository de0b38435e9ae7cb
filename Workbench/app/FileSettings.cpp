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

void rebaseFileSettings(Graph& graph, const std::string& oldBaseText,
                        const std::string& newBaseText) {
    const fs::path oldBase = fs::absolute(oldBaseText).lexically_normal();
    const fs::path newBase = fs::absolute(newBaseText).lexically_normal();
    if (oldBase == newBase) return;
    for (NodeId id : graph.nodeIds()) {
        Node& n = graph.node(id);
        if (auto* group = dynamic_cast<GroupNode*>(&n))
            rebaseFileSettings(group->inner(), oldBaseText, newBaseText);
        const auto setting = fileSettingOf(n);
        if (!setting || setting->file.empty() || fs::path(setting->file).is_absolute()) continue;
        const fs::path target = (oldBase / setting->file).lexically_normal();
        setting->set(n, target.lexically_relative(newBase).string());
    }
}

}  // namespace gratin::workbench
