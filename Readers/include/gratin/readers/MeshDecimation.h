#pragma once

#include <cstddef>

#include "gratin/engine/core/MeshData.h"

namespace gratin::readers {

/**
 * @brief @p mesh with at most @p triangles triangles, by OpenMesh's decimater with its quadric
 *        error module (Garland and Heckbert's quadrics): edges collapse onto one of their
 *        vertices, so every vertex left is one of the mesh's, with its texture coordinates and
 *        attributes; normals are computed again, tangents dropped. A target at or above the
 *        mesh's count gives the mesh back unchanged.
 * @throws Error when the mesh cannot be drawn (checkMesh()).
 */
MeshData decimate(const MeshData& mesh, std::size_t triangles);

}  // namespace gratin::readers
