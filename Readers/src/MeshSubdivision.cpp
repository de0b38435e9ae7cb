#include "gratin/readers/MeshSubdivision.h"

#include <OpenMesh/Tools/Subdivider/Uniform/LoopT.hh>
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
    if (levels > 0) {
        OpenMesh::Subdivider::Uniform::LoopT<TriMesh> loop;
        loop.attach(tri);
        loop(std::size_t(levels));
        loop.detach();
    }
    MeshData out = fromTriMesh(tri);
    computeNormals(out);
    return out;
}

}  // namespace gratin::readers
