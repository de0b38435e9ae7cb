#pragma once

#include <string>

#include "gratin/engine/core/MeshData.h"

namespace gratin::readers {

/**
 * @brief Reads a PLY file (ASCII, binary little- or big-endian) with every per-vertex property
 *        kept: x y z; nx ny nz as normals; u v (or s t, texture_u texture_v) as texture
 *        coordinates; red green blue [alpha] as a 3- or 4-component "color" attribute (8-bit
 *        values as 0 to 1); every other scalar property as an attribute of its own name. Faces
 *        (`vertex_indices` or `vertex_index` lists) are triangulated as fans; other elements and
 *        properties are read past. vtkPLYReader drops the custom properties and crashed on a
 *        file cut in its face list: every count, index and byte is checked here.
 * @throws Error naming the file, and the header line or the element and its number, for a bad
 *         header, a truncated body, a face naming a vertex that is not there, or no triangle.
 */
MeshData readPly(const std::string& path);

}  // namespace gratin::readers
