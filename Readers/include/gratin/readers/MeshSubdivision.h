#pragma once

#include "gratin/engine/core/MeshData.h"

namespace gratin::readers {

/**
 * @brief @p mesh refined by @p levels steps of Loop subdivision (OpenMesh's uniform Loop
 *        subdivider): each step splits every triangle into four and smooths the vertices, so the
 *        count grows by 4^levels. Used to make large meshes from a scan (the large-mesh
 *        benchmark). Texture coordinates and attributes are dropped, normals computed again.
 *        Non-manifold triangles, which OpenMesh cannot hold, are left out, and so are the
 *        vertices no triangle uses: the vertices are renumbered.
 * @throws Error when the mesh cannot be drawn (checkMesh()), or @p levels is not 0 to 6.
 */
MeshData subdivide(const MeshData& mesh, int levels);

}  // namespace gratin::readers
