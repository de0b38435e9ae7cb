#include "gratin/engine/core/MeshData.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

#include "gratin/engine/core/Error.h"

namespace gratin {
namespace {

/** A unit vector orthogonal to @p n: n crossed with the axis it is least aligned with. */
glm::vec3 anyOrthogonal(glm::vec3 n) {
    const glm::vec3 a = std::abs(n.x) < 0.9f ? glm::vec3(1.f, 0.f, 0.f) : glm::vec3(0.f, 1.f, 0.f);
    return glm::normalize(glm::cross(glm::cross(n, a), n));
}

}  // namespace

void checkMesh(const MeshData& mesh) {
    const std::size_t n = mesh.positions.size();
    if (n == 0 || mesh.indices.empty()) throw Error("a mesh needs vertices and triangles");
    if (mesh.indices.size() % 3 != 0) throw Error("mesh indices must come three per triangle");
    if ((!mesh.normals.empty() && mesh.normals.size() != n) ||
        (!mesh.texcoords.empty() && mesh.texcoords.size() != n) ||
        (!mesh.tangents.empty() && mesh.tangents.size() != n))
        throw Error("a mesh needs one normal, texture coordinate and tangent per vertex, or none");
    if (*std::max_element(mesh.indices.begin(), mesh.indices.end()) >= n)
        throw Error("a mesh index refers to a vertex that does not exist");
    for (std::size_t i = 0; i < mesh.attributes.size(); ++i) {
        const VertexAttribute& a = mesh.attributes[i];
        if (a.components < 1 || a.components > 4 ||
            a.values.size() != n * std::size_t(a.components))
            throw Error("vertex attribute '" + a.name + "' needs 1 to 4 values per vertex (" +
                        std::to_string(a.values.size()) + " values for " + std::to_string(n) +
                        " vertices)");
        for (std::size_t j = 0; j < i; ++j)
            if (mesh.attributes[j].name == a.name)
                throw Error("two vertex attributes are named '" + a.name + "'");
    }
}

glm::vec2 valueRange(const std::vector<float>& values) {
    float lo = std::numeric_limits<float>::infinity(), hi = -lo;
    for (float v : values) {
        if (std::isnan(v)) continue;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    return lo <= hi ? glm::vec2(lo, hi) : glm::vec2(0.f);
}

void computeNormals(MeshData& mesh) {
    mesh.normals.assign(mesh.positions.size(), glm::vec3(0.f));
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
        const glm::vec3 n = glm::cross(mesh.positions[b] - mesh.positions[a],
                                       mesh.positions[c] - mesh.positions[a]);
        mesh.normals[a] += n;
        mesh.normals[b] += n;
        mesh.normals[c] += n;
    }
    for (glm::vec3& n : mesh.normals) {
        const float length = glm::length(n);
        n = length > 0.f ? n / length : glm::vec3(0.f, 0.f, 1.f);
    }
}

void computeTangents(MeshData& mesh) {
    const std::size_t n = mesh.positions.size();
    if (mesh.normals.size() != n) throw Error("tangents need one normal per vertex");
    std::vector<glm::vec3> sum(n, glm::vec3(0.f));
    if (mesh.texcoords.size() == n) {
        for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
            const std::uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1],
                                i2 = mesh.indices[t + 2];
            const glm::vec3 e1 = mesh.positions[i1] - mesh.positions[i0],
                            e2 = mesh.positions[i2] - mesh.positions[i0];
            const glm::vec2 d1 = mesh.texcoords[i1] - mesh.texcoords[i0],
                            d2 = mesh.texcoords[i2] - mesh.texcoords[i0];
            const float det = d1.x * d2.y - d2.x * d1.y;
            if (std::abs(det) < 1e-12f) continue;  // degenerate uv: no direction from this one
            const glm::vec3 tangent = (e1 * d2.y - e2 * d1.y) / det;
            sum[i0] += tangent;
            sum[i1] += tangent;
            sum[i2] += tangent;
        }
    }
    mesh.tangents.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 normal = mesh.normals[i];
        const glm::vec3 t = sum[i] - normal * glm::dot(normal, sum[i]);  // Gram-Schmidt
        const float length = glm::length(t);
        mesh.tangents[i] = length > 1e-12f ? t / length : anyOrthogonal(normal);
    }
}

}  // namespace gratin
