#pragma once

#include <string>
#include <vector>

#include "gratin/engine/core/MeshData.h"

class vtkPolyData;

namespace gratin::readers {

/**
 * @brief Reads a triangle mesh through VTK's readers, by extension: .obj, .ply, .stl, .vtp
 *        (VTK XML poly data), .vtk (legacy), and .gltf / .glb (glTF 2.0: every mesh primitive
 *        of the default scene, placed by its node's transform, merged into one mesh; materials,
 *        textures and cameras are ignored). Polygons are triangulated; normals the file
 *        lacks are computed (the area-weighted sum of the normals of the triangles around each
 *        vertex; the file's triangle orientation is trusted, vertices stay shared); texture
 *        coordinates are kept when the file has them (glTF's flipped to start at the bottom).
 * @throws Error naming the file when it is missing, unreadable, corrupt, of an unknown type, or
 *         holds no triangle.
 */
MeshData readMesh(const std::string& path);

/**
 * @brief The triangles of VTK poly data (polygons and strips triangulated when @p triangulate;
 *        vertices and lines dropped) with its point normals and texture coordinates, normals
 *        computed when it has none. What readMesh() and the VTK bridge share.
 * @throws Error when it holds no triangle.
 */
MeshData meshFromPolyData(vtkPolyData* poly, bool triangulate = true);

/** @brief The extensions readMesh() accepts, lower case without dots: "obj", "ply" ... */
const std::vector<std::string>& meshFileExtensions();

}  // namespace gratin::readers
