#include "gratin/readers/MeshDecimation.h"

#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#include <vector>

#include "OpenMeshBridge.h"
#include "gratin/engine/core/Error.h"

namespace gratin::readers {

MeshData decimate(const MeshData& mesh, std::size_t triangles) {
    checkMesh(mesh);
    if (triangles >= mesh.indices.size() / 3) return mesh;
    TriMesh tri;
    toTriMesh(mesh, tri);  // non-manifold faces are left out
    // Which vertex of the mesh each of OpenMesh's is: its data follow it through the collapses.
    OpenMesh::VPropHandleT<int> original;
    tri.add_property(original);
    for (const TriMesh::VertexHandle v : tri.vertices()) tri.property(original, v) = v.idx();
    OpenMesh::Decimater::DecimaterT<TriMesh> decimater(tri);
    OpenMesh::Decimater::ModQuadricT<TriMesh>::Handle quadric;
    decimater.add(quadric);
    decimater.module(quadric).unset_max_err();  // the count decides, not an error bound
    decimater.initialize();
    decimater.decimate_to_faces(0, triangles);
    tri.garbage_collection();
    // The vertices left (in OpenMesh's order after garbage collection), and their faces.
    MeshData out;
    std::vector<int> newIndex(mesh.positions.size(), -1);
    std::vector<std::size_t> kept;
    for (const TriMesh::VertexHandle v : tri.vertices()) {
        if (tri.is_isolated(v)) continue;
        const int old = tri.property(original, v);
        newIndex[std::size_t(old)] = int(kept.size());
        kept.push_back(std::size_t(old));
    }
    for (std::size_t old : kept) {
        out.positions.push_back(mesh.positions[old]);
        if (!mesh.texcoords.empty()) out.texcoords.push_back(mesh.texcoords[old]);
    }
    for (const TriMesh::FaceHandle f : tri.faces())
        for (const TriMesh::VertexHandle v : tri.fv_range(f))
            out.indices.push_back(std::uint32_t(newIndex[std::size_t(tri.property(original, v))]));
    for (const VertexAttribute& a : mesh.attributes) {
        VertexAttribute copy{a.name, a.components, {}, {}};
        for (std::size_t old : kept)
            copy.values.insert(
                copy.values.end(),
                a.values.begin() + std::ptrdiff_t(old * std::size_t(a.components)),
                a.values.begin() + std::ptrdiff_t((old + 1) * std::size_t(a.components)));
        copy.range = valueRange(copy.values);
        out.attributes.push_back(std::move(copy));
    }
    if (out.indices.empty()) throw Error("the decimated mesh has no triangles left");
    computeNormals(out);
    return out;
}

}  // namespace gratin::readers
