#pragma once

#include <string>
#include <vector>

#include "gratin/engine/core/NodeRegistry.h"
#include "gratin/engine/core/Setting.h"

namespace gratin::workbench {

/** @brief A node type that reads a kind of data file through one of its file settings. */
struct DataFileReader {
    std::string typeId;
    int version = 1;
    std::string setting;  ///< the file setting's name ("mesh", "file", "volume")
    FileKind kind = FileKind::Any;
    std::string label;  ///< the type's library path and name ("Generic/Object")
};

/**
 * @brief The node types of @p registry that read @p path, found from their declared file
 *        settings (read mode, the file's extension among theirs; ".nii.gz" as one), one per
 *        file kind, built-in types first: a new reader costs a declaration, not workbench code.
 *        Several for an extension two kinds share (.vtk: mesh or volume; .tif: image or
 *        terrain). Each type is made once to read its settings: call with the engine's context
 *        current.
 */
std::vector<DataFileReader> readersOf(const NodeRegistry& registry, const std::string& path);

/**
 * @brief The pipeline text that shows a mesh file @p path: an object node "mesh" drawing its
 *        view-space normals and depth (a g-buffer), and a generic image node "shading" lighting
 *        the normals (a key light and a fill), connected; for Document::paste().
 */
std::string meshViewerNodes(const std::string& path);

}  // namespace gratin::workbench
