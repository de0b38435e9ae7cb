#include "gratin/readers/MeshSmoothing.h"

#include <glm/geometric.hpp>
#include <string>
#include <vector>

#include "OpenMeshBridge.h"
#include "gratin/engine/core/Error.h"

namespace gratin::readers {

void addSmoothedNormals(MeshData& mesh, int scales) {
    if (scales < 0 || scales > kMaxNormalScales)
        throw Error("normal scales are 0 to " + std::to_string(kMaxNormalScales) + ", not " +
                    std::to_string(scales));
    checkMesh(mesh);
    if (scales == 0) return;
    if (mesh.normals.empty()) computeNormals(mesh);
    TriMesh tri;
    toTriMesh(mesh, tri);  // a non-manifold face's vertices average the neighbours OpenMesh kept
    // The one-rings once, flat (offsets into neighbours), so that each pass is a plain loop.
    const std::size_t n = mesh.positions.size();
    std::vector<std::size_t> offsets(n + 1, 0);
    std::vector<std::uint32_t> neighbours;
    for (const TriMesh::VertexHandle v : tri.vertices()) {
        for (const TriMesh::VertexHandle u : tri.vv_range(v))
            neighbours.push_back(std::uint32_t(u.idx()));
        offsets[std::size_t(v.idx()) + 1] = neighbours.size();
    }
    std::vector<glm::vec3> current = mesh.normals, next(n);
    int done = 0;
    for (int scale = 1; scale <= scales; ++scale) {
        const int passes = 2 << (2 * (scale - 1));  // 2, 8, 32, 128
        for (; done < passes; ++done) {
            for (std::size_t i = 0; i < n; ++i) {
                glm::vec3 sum = current[i];
                for (std::size_t k = offsets[i]; k < offsets[i + 1]; ++k)
                    sum += current[neighbours[k]];
                const float length = glm::length(sum);
                next[i] = length > 0.f ? sum / length : current[i];
            }
            current.swap(next);
        }
        std::vector<float> values;
        values.reserve(3 * n);
        for (const glm::vec3& v : current) values.insert(values.end(), {v.x, v.y, v.z});
        setAttribute(mesh, "normal" + std::to_string(scale), 3, std::move(values));
    }
}

}  // namespace gratin::readers
