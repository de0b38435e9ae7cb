#pragma once

#include "gratin/engine/core/MeshData.h"

class vtkPolyData;

namespace gratin {

/**
 * @brief The triangle mesh of VTK poly data, for Pipeline::addMesh() or an object node's
 *        setMeshData(): polygons and strips triangulated, point normals and texture
 *        coordinates kept, normals computed when there are none (as for a mesh file).
 * @throws Error when it holds no triangle.
 */
MeshData meshFromVtkPolyData(vtkPolyData* poly);

}  // namespace gratin
