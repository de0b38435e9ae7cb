#include "OpenMeshBridge.h"

#include <OpenMesh/Core/System/omstream.hh>
#include <algorithm>

namespace gratin::readers {

std::size_t toTriMesh(const MeshData& mesh, TriMesh& tri, std::vector<bool>* placed) {
    std::vector<TriMesh::VertexHandle> handles;
    handles.reserve(mesh.positions.size());
    for (const glm::vec3& p : mesh.positions) handles.push_back(tri.add_vertex({p.x, p.y, p.z}));
    if (placed) placed->assign(mesh.positions.size(), true);
    std::size_t refused = 0;
    omerr().disable();  // OpenMesh says "complex edge" for each face it refuses: counted instead
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const auto a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
        if (!tri.add_face(handles[a], handles[b], handles[c]).is_valid()) {
            if (placed) (*placed)[a] = (*placed)[b] = (*placed)[c] = false;
            ++refused;
        }
    }
    omerr().enable();
    return refused;
}

MeshData fromTriMesh(const TriMesh& tri) {
    MeshData out;
    out.positions.reserve(tri.n_vertices());
    for (const TriMesh::VertexHandle v : tri.vertices()) {
        const TriMesh::Point& p = tri.point(v);
        out.positions.push_back({p[0], p[1], p[2]});
    }
    out.indices.reserve(3 * tri.n_faces());
    for (const TriMesh::FaceHandle f : tri.faces())
        for (const TriMesh::VertexHandle v : tri.fv_range(f))
            out.indices.push_back(std::uint32_t(v.idx()));
    return out;
}

void setAttribute(MeshData& mesh, const std::string& name, int components,
                  std::vector<float> values) {
    std::erase_if(mesh.attributes, [&](const VertexAttribute& a) { return a.name == name; });
    VertexAttribute attribute{name, components, std::move(values), {}};
    attribute.range = valueRange(attribute.values);
    mesh.attributes.push_back(std::move(attribute));
}

}  // namespace gratin::readers
