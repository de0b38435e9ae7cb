#pragma once

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <cstddef>
#include <vector>

#include "gratin/engine/core/MeshData.h"

namespace gratin::readers {

using TriMesh = OpenMesh::TriMesh_ArrayKernelT<>;

/**
 * @brief @p mesh as OpenMesh's halfedge structure: vertex i of the mesh is OpenMesh's vertex i.
 *        A triangle OpenMesh refuses (a non-manifold fan, a repeated face) is left out, and its
 *        vertices are marked false in @p placed (when given), so that the callers leave
 *        them alone instead of computing from a partial one-ring.
 * @return how many triangles were left out.
 */
std::size_t toTriMesh(const MeshData& mesh, TriMesh& tri, std::vector<bool>* placed = nullptr);

/** @brief The positions and triangles of @p tri (its vertices in OpenMesh's order, isolated
 *         ones too), without normals or attributes. */
MeshData fromTriMesh(const TriMesh& tri);

/** @brief Replaces (or adds) the attribute @p name of @p mesh, its range computed. */
void setAttribute(MeshData& mesh, const std::string& name, int components,
                  std::vector<float> values);

}  // namespace gratin::readers
