#include "gratin/readers/MeshCurvature.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <vector>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Log.h"

namespace gratin::readers {
namespace {

using TriMesh = OpenMesh::TriMesh_ArrayKernelT<>;

glm::vec3 toGlm(const TriMesh::Point& p) {
    return {p[0], p[1], p[2]};
}

double cotangent(const glm::dvec3& a, const glm::dvec3& b) {
    const double sine = glm::length(glm::cross(a, b));
    return sine > 1e-30 ? glm::dot(a, b) / sine : 0.0;
}

}  // namespace

void addCurvature(MeshData& mesh) {
    checkMesh(mesh);
    TriMesh tri;
    std::vector<TriMesh::VertexHandle> handles;
    handles.reserve(mesh.positions.size());
    for (const glm::vec3& p : mesh.positions) handles.push_back(tri.add_vertex({p.x, p.y, p.z}));
    std::vector<bool> placed(mesh.positions.size(), true);
    std::size_t refused = 0;
    omerr().disable();  // OpenMesh says "complex edge" for each face it refuses: counted instead
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const auto a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
        // A face OpenMesh refuses (a non-manifold fan, a repeated face) leaves its vertices out.
        if (!tri.add_face(handles[a], handles[b], handles[c]).is_valid()) {
            placed[a] = placed[b] = placed[c] = false;
            ++refused;
        }
    }
    omerr().enable();
    if (refused > 0)
        logWarning("curvature: " + std::to_string(refused) +
                   " non-manifold triangles left out; their vertices get curvature 0");
    const std::size_t n = mesh.positions.size();
    std::vector<float> mean(n, 0.f), gaussian(n, 0.f), k1(n, 0.f), k2(n, 0.f);
    for (const TriMesh::VertexHandle v : tri.vertices()) {
        const std::size_t i = std::size_t(v.idx());
        if (!placed[i] || tri.is_boundary(v) || tri.is_isolated(v)) continue;
        const glm::dvec3 x = toGlm(tri.point(v));
        double area = 0.0, angles = 0.0;
        glm::dvec3 laplace(0.0), normal(0.0);
        // Each face around v, as its two other corners p (next) and q (previous).
        for (const TriMesh::HalfedgeHandle h : tri.voh_range(v)) {
            if (tri.is_boundary(h)) continue;
            const glm::dvec3 p = toGlm(tri.point(tri.to_vertex_handle(h)));
            const glm::dvec3 q =
                toGlm(tri.point(tri.to_vertex_handle(tri.next_halfedge_handle(h))));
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
    }
    for (auto [name, values] :
         {std::pair{"meanCurvature", &mean}, std::pair{"gaussianCurvature", &gaussian},
          std::pair{"k1", &k1}, std::pair{"k2", &k2}}) {
        std::erase_if(mesh.attributes, [&](const VertexAttribute& a) { return a.name == name; });
        VertexAttribute attribute{name, 1, std::move(*values), {}};
        attribute.range = valueRange(attribute.values);
        mesh.attributes.push_back(std::move(attribute));
    }
}

}  // namespace gratin::readers
