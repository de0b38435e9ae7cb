// Every mesh reader with its pre-checks (OBJ, PLY, STL, VTP, legacy VTK, glTF and GLB), the
// format chosen from the content as a user's file would be named.

#include "FuzzSupport.h"
#include "ReaderChecks.h"
#include "gratin/engine/core/MeshData.h"
#include "gratin/readers/MeshReader.h"

namespace {

using gratin::fuzzing::startsWith;

std::string fileName(std::string_view bytes) {
    const std::size_t first = bytes.find_first_not_of(" \t\r\n");
    const std::string_view start = first == std::string_view::npos ? "" : bytes.substr(first);
    if (startsWith(bytes, "ply")) return "input.ply";
    if (startsWith(bytes, "glTF")) return "input.glb";
    if (startsWith(start, "{")) return "input.gltf";
    if (startsWith(bytes, "# vtk DataFile")) return "input.vtk";
    if (startsWith(start, "<")) return "input.vtp";
    if (startsWith(bytes, "solid")) return "input.stl";
    // Binary STL: an 80-byte header, a count, 50 bytes per triangle.
    if (bytes.size() >= 84 && (bytes.size() - 84) % 50 == 0) return "input.stl";
    return "input.obj";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace gratin;
    const std::string_view bytes = fuzzing::text(data, size);
    const std::string path = fuzzing::writeInput(bytes, fileName(bytes));
    MeshData mesh;
    try {
        mesh = readers::readMesh(path);
    } catch (const Error&) {
        return 0;
    }
    fuzzing::expectValid(path, [&] { checkMesh(mesh); });
    for (const VertexAttribute& a : mesh.attributes)
        if (a.components < 1 ||
            a.values.size() != std::size_t(a.components) * mesh.positions.size())
            fuzzing::finding(path + ": attribute '" + a.name + "' has " +
                             std::to_string(a.values.size()) + " values for " +
                             std::to_string(mesh.positions.size()) + " vertices");
    return 0;
}
