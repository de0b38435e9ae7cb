#pragma once

#include "gratin/engine/core/MeshData.h"

namespace gratin::readers {

/**
 * @brief Adds per-vertex curvature to @p mesh as four vertex attributes: `meanCurvature` (H),
 *        `gaussianCurvature` (K), and the principal curvatures `k1` ≥ `k2`
 *        (H ± sqrt(max(H² − K, 0))), computed through OpenMesh's halfedge structure with the
 *        discrete operators of Meyer, Desbrun, Schröder and Barr ("Discrete
 *        Differential-Geometry Operators for Triangulated 2-Manifolds", 2003): H from the
 *        cotangent Laplace–Beltrami operator, K from the angle deficit, both over the mixed
 *        Voronoi area. H is positive where the surface bends away from its normals (a sphere of
 *        radius r with outward normals: H = 1/r, K = 1/r²). Boundary vertices, and vertices
 *        OpenMesh cannot place in a manifold (a non-manifold fan), get 0.
 * @throws Error when the mesh cannot be drawn (checkMesh()).
 */
void addCurvature(MeshData& mesh);

}  // namespace gratin::readers
