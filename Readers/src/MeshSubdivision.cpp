#include "gratin/readers/MeshSubdivision.h"

#include <OpenMesh/Tools/Subdivider/Uniform/LoopT.hh>
#include <algorithm>
#include <string>

#include "OpenMeshBridge.h"
#include "gratin/engine/core/Error.h"

namespace gratin::readers {

MeshData subdivide(const MeshData& mesh, int levels) {
    if (levels < 0 || levels > 6)
        throw Error("subdivision levels are 0 to 6 (4^6 times the triangles), not " +
                    std::to_string(levels));
    checkMesh(mesh);
    TriMesh tri;
    toTriMesh(mesh, tri);
    // Loop's smoothing skips a vertex without edges and leaves its position undefined.
    tri.request_vertex_status();
    tri.request_edge_status();
    tri.request_face_status();
    tri.delete_isolated_vertices();
    tri.garbage_collection();
    if (levels > 0) {
        // Its weights are tabulated by valence, for 50 by default: a fan's centre (a cone's apex,
        // a sphere's pole) can have more. New vertices have valence 6 (4 on a boundary).
        std::size_t valence = 0;
        for (const TriMesh::VertexHandle v : tri.vertices())
            valence = std::max<std::size_t>(valence, tri.valence(v));
        OpenMesh::Subdivider::Uniform::LoopT<TriMesh> loop;
        loop.attach(tri);
        loop.init_weights(std::max<std::size_t>(50, valence + 1));
        loop(std::size_t(levels));
        loop.detach();
    }
    MeshData out = fromTriMesh(tri);
    computeNormals(out);
    return out;
}

}  // namespace gratin::readers
