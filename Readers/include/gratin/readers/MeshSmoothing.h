#pragma once

#include "gratin/engine/core/MeshData.h"

namespace gratin::readers {

/** @brief The most scales addSmoothedNormals() makes (its normals are averaged 128 times). */
constexpr int kMaxNormalScales = 4;

/**
 * @brief Adds @p scales smoothed copies of the mesh's normals as vertex attributes `normal1` …
 *        `normalN` (unit vec3s), for multi-scale shading such as exaggerated shading
 *        (Rusinkiewicz, Burns and DeCarlo, "Exaggerated Shading for Depicting Shape and
 *        Detail", 2006). Scale i averages each normal with its one-ring neighbours' (OpenMesh's
 *        halfedge structure, uniform weights) 2·4^(i−1) times: as in diffusion, the width grows
 *        with the square root of the count, so it about doubles from one scale to the next.
 *        Normals are computed first when the mesh has none.
 * @throws Error when the mesh cannot be drawn (checkMesh()) or @p scales is not 0 to
 *         kMaxNormalScales.
 */
void addSmoothedNormals(MeshData& mesh, int scales);

}  // namespace gratin::readers
