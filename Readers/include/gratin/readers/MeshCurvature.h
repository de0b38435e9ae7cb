#pragma once

#include "gratin/engine/core/MeshData.h"

namespace gratin::readers {

/**
 * @brief Adds per-vertex curvature to @p mesh as six vertex attributes: `meanCurvature` (H),
 *        `gaussianCurvature` (K), the principal curvatures `k1` ≥ `k2`
 *        (H ± sqrt(max(H² − K, 0))), and the principal directions `k1Direction` and
 *        `k2Direction` (unit vectors of the tangent plane, k2Direction = n × k1Direction; their
 *        sign is arbitrary, as a direction's is).
 *
 * Computed through OpenMesh's halfedge structure with the discrete operators of Meyer, Desbrun,
 * Schröder and Barr ("Discrete Differential-Geometry Operators for Triangulated 2-Manifolds",
 * 2003): H from the cotangent Laplace–Beltrami operator, K from the angle deficit, both over the
 * mixed Voronoi area. H is positive where the surface bends away from its normals (a sphere of
 * radius r with outward normals: H = 1/r, K = 1/r²). The directions are the eigenvectors of the
 * tangent-plane tensor fitted in least squares to the normal curvatures of the one-ring's edges,
 * as in their section 4.2 but unweighted and without its trace constraint (only the directions
 * are taken from the fit); at an umbilic (a sphere) any pair is right, and where the one-ring
 * cannot determine the fit they are (0, 0, 0). Boundary vertices, and vertices OpenMesh cannot
 * place in a manifold (a non-manifold fan), get 0 throughout.
 * @throws Error when the mesh cannot be drawn (checkMesh()).
 */
void addCurvature(MeshData& mesh);

}  // namespace gratin::readers
