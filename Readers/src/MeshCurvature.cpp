#include "gratin/readers/MeshCurvature.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <numbers>
#include <vector>

#include "OpenMeshBridge.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Log.h"

namespace gratin::readers {
namespace {

glm::vec3 toGlm(const TriMesh::Point& p) {
    return {p[0], p[1], p[2]};
}

double cotangent(const glm::dvec3& a, const glm::dvec3& b) {
    const double sine = glm::length(glm::cross(a, b));
    return sine > 1e-30 ? glm::dot(a, b) / sine : 0.0;
}

/**
 * The direction of largest normal curvature at @p x, of unit normal @p n, from its one-ring
 * @p ring (Meyer et al., section 4.2): the symmetric tensor B of the tangent plane that best
 * fits, in least squares, each edge's normal curvature 2 (x - p).n / |x - p|^2 as t^T B t
 * along the edge's tangent direction t; its eigenvector of the larger eigenvalue. (0, 0, 0)
 * where the ring does not determine B (fewer than three independent directions).
 */
glm::dvec3 largestCurvatureDirection(const glm::dvec3& x, const glm::dvec3& n,
                                     const std::vector<glm::dvec3>& ring) {
    const glm::dvec3 seed = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 u = glm::normalize(glm::cross(n, seed));
    const glm::dvec3 w = glm::cross(n, u);
    glm::dmat3 normal(0.0);  // the normal equations of the fit of (a, b, c), B = [a b; b c]
    glm::dvec3 right(0.0);
    for (const glm::dvec3& p : ring) {
        const glm::dvec3 d = p - x;
        const double lengthSquared = glm::dot(d, d);
        const glm::dvec3 tangent = d - glm::dot(d, n) * n;
        const double tangentLength = glm::length(tangent);
        if (lengthSquared <= 0.0 || tangentLength <= 0.0) continue;
        const double tu = glm::dot(tangent, u) / tangentLength;
        const double tw = glm::dot(tangent, w) / tangentLength;
        const glm::dvec3 row(tu * tu, 2.0 * tu * tw, tw * tw);
        const double curvature = 2.0 * glm::dot(-d, n) / lengthSquared;
        normal += glm::outerProduct(row, row);
        right += row * curvature;
    }
    if (std::abs(glm::determinant(normal)) < 1e-12) return glm::dvec3(0.0);
    const glm::dvec3 abc = glm::inverse(normal) * right;
    const double angle = 0.5 * std::atan2(2.0 * abc.y, abc.x - abc.z);
    return std::cos(angle) * u + std::sin(angle) * w;
}

}  // namespace

void addCurvature(MeshData& mesh) {
    checkMesh(mesh);
    TriMesh tri;
    std::vector<bool> placed;
    if (const std::size_t refused = toTriMesh(mesh, tri, &placed); refused > 0)
        logWarning("curvature: " + std::to_string(refused) +
                   " non-manifold triangles left out; their vertices get curvature 0");
    const std::size_t n = mesh.positions.size();
    std::vector<float> mean(n, 0.f), gaussian(n, 0.f), k1(n, 0.f), k2(n, 0.f);
    std::vector<float> k1Direction(3 * n, 0.f), k2Direction(3 * n, 0.f);
    std::vector<glm::dvec3> ring;
    for (const TriMesh::VertexHandle v : tri.vertices()) {
        const std::size_t i = std::size_t(v.idx());
        if (!placed[i] || tri.is_boundary(v) || tri.is_isolated(v)) continue;
        const glm::dvec3 x = toGlm(tri.point(v));
        double area = 0.0, angles = 0.0;
        glm::dvec3 laplace(0.0), normal(0.0);
        ring.clear();
        // Each face around v, as its two other corners p (next) and q (previous).
        for (const TriMesh::HalfedgeHandle h : tri.voh_range(v)) {
            if (tri.is_boundary(h)) continue;
            const glm::dvec3 p = toGlm(tri.point(tri.to_vertex_handle(h)));
            const glm::dvec3 q =
                toGlm(tri.point(tri.to_vertex_handle(tri.next_halfedge_handle(h))));
            ring.push_back(p);
            const glm::dvec3 e1 = p - x, e2 = q - x;
            const glm::dvec3 cross = glm::cross(e1, e2);
            const double faceArea = 0.5 * glm::length(cross);
            normal += cross;
            angles += std::atan2(glm::length(cross), glm::dot(e1, e2));
            const double cotP = cotangent(x - p, q - p);  // the angle at p, facing edge x-q
            const double cotQ = cotangent(x - q, p - q);  // the angle at q, facing edge x-p
            laplace += cotQ * (x - p) + cotP * (x - q);
            // The mixed area: Voronoi where the triangle is not obtuse, else a share of it.
            const bool obtuseAtX = glm::dot(e1, e2) < 0.0;
            const bool obtuseElsewhere =
                glm::dot(x - p, q - p) < 0.0 || glm::dot(x - q, p - q) < 0.0;
            if (!obtuseAtX && !obtuseElsewhere)
                area += (glm::dot(e1, e1) * cotQ + glm::dot(e2, e2) * cotP) / 8.0;
            else
                area += obtuseAtX ? faceArea / 2.0 : faceArea / 4.0;
        }
        if (area <= 0.0) continue;
        const glm::dvec3 meanNormal = laplace / (2.0 * area);  // = 2 H n (Meyer et al., eq. 8)
        const double h =
            0.5 * glm::length(meanNormal) * (glm::dot(meanNormal, normal) > 0.0 ? 1.0 : -1.0);
        const double k = (2.0 * std::numbers::pi - angles) / area;
        const double spread = std::sqrt(std::max(h * h - k, 0.0));
        mean[i] = float(h);
        gaussian[i] = float(k);
        k1[i] = float(h + spread);
        k2[i] = float(h - spread);
        if (glm::length(normal) <= 0.0) continue;
        const glm::dvec3 unitNormal = glm::normalize(normal);
        const glm::dvec3 d1 = largestCurvatureDirection(x, unitNormal, ring);
        const glm::dvec3 d2 = glm::cross(unitNormal, d1);
        for (int c = 0; c < 3; ++c) {
            k1Direction[3 * i + std::size_t(c)] = float(d1[c]);
            k2Direction[3 * i + std::size_t(c)] = float(d2[c]);
        }
    }
    setAttribute(mesh, "meanCurvature", 1, std::move(mean));
    setAttribute(mesh, "gaussianCurvature", 1, std::move(gaussian));
    setAttribute(mesh, "k1", 1, std::move(k1));
    setAttribute(mesh, "k2", 1, std::move(k2));
    setAttribute(mesh, "k1Direction", 3, std::move(k1Direction));
    setAttribute(mesh, "k2Direction", 3, std::move(k2Direction));
}

}  // namespace gratin::readers
