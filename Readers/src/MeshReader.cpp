#include "gratin/readers/MeshReader.h"

#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkCompositeDataGeometryFilter.h>
#include <vtkDataArray.h>
#include <vtkGLTFReader.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <map>
#include <sstream>

#include "GltfCheck.h"
#include "LegacyVtkCheck.h"
#include "ObjCheck.h"
#include "PlyReader.h"
#include "VtkMessages.h"
#include "VtkXmlCheck.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Text.h"
#include "gratin/readers/ReadCount.h"

namespace gratin::readers {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& message) {
    throw Error(message, ErrorContext{.file = path});
}

/**
 * A binary STL says how many triangles it holds (at byte 80) and each takes 50 bytes: VTK reads
 * a truncated one silently, with the triangles that are there, and allocates for the count
 * first (gigabytes for a bad one). VTK 9.1 chooses binary or ASCII as
 * vtksys::SystemTools::DetectFileType does: binary when 5% or more of the first 256 bytes are not
 * text, whatever the first word. The same rule here decides whether the count is checked; an
 * ASCII STL is left to VTK, which reports a cut facet.
 */
void checkBinaryStlLength(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char head[256] = {};
    in.read(head, sizeof head);
    const auto read = std::size_t(in.gcount());
    in.clear();  // a file shorter than 256 bytes set failbit
    in.seekg(0, std::ios::end);
    const auto size = std::uint64_t(in.tellg());
    const auto text = std::count_if(head, head + read, [](char c) {
        return (c >= 0x20 && c < 0x7f) || c == '\n' || c == '\r' || c == '\t';
    });
    if (read > 0 && double(read - std::size_t(text)) / double(read) < 0.05) return;  // ASCII
    if (read < 84)
        fail(path, "truncated STL file: " + std::to_string(size) +
                       " bytes, a binary "
                       "STL needs at least 84");
    std::uint32_t triangles = 0;
    std::memcpy(&triangles, head + 80, sizeof triangles);  // little-endian, as x86 and ARM
    const std::uint64_t needed = 84 + 50 * std::uint64_t(triangles);
    if (size < needed)
        fail(path, "truncated STL file: " + std::to_string(triangles) + " triangles declared (" +
                       std::to_string(needed) + " bytes), " + std::to_string(size) + " found");
}

vtkSmartPointer<vtkAlgorithm> readerFor(const std::string& ext, const std::string& path) {
    if (ext == ".obj") {
        checkObj(path);  // vtkOBJReader writes past its arrays for an index out of range
        auto r = vtkSmartPointer<vtkOBJReader>::New();
        r->SetFileName(path.c_str());
        return r;
    }
    if (ext == ".stl") {
        auto r = vtkSmartPointer<vtkSTLReader>::New();
        checkBinaryStlLength(path);
        r->SetFileName(path.c_str());
        return r;
    }
    if (ext == ".vtp") {
        checkVtkXml(path);  // vtkXMLDataParser allocates what a block header says
        auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
        if (!r->CanReadFile(path.c_str())) fail(path, "not a VTK XML poly data file");
        r->SetFileName(path.c_str());
        return r;
    }
    if (ext == ".vtk") {
        checkLegacyVtk(path);  // vtkPolyDataReader crashes on a file cut in its cells
        auto r = vtkSmartPointer<vtkPolyDataReader>::New();
        r->SetFileName(path.c_str());
        return r;
    }
    if (ext == ".gltf" || ext == ".glb") {
        checkGltf(path);  // VTK's loader crashes or reads zeros on some broken files
        // One block per mesh primitive of the scene, node transforms already applied to the
        // points and normals: merged into one poly data.
        auto r = vtkSmartPointer<vtkGLTFReader>::New();
        r->SetFileName(path.c_str());
        auto merged = vtkSmartPointer<vtkCompositeDataGeometryFilter>::New();
        merged->SetInputConnection(r->GetOutputPort());
        return merged;
    }
    fail(path, (ext.empty() ? std::string("no file extension")
                            : "unsupported mesh file type '" + ext + "'") +
                   " (supported: ." + join(meshFileExtensions(), ", .") + ")");
}

/**
 * Fails when a cell of @p poly names a point it does not have. VTK's glTF loader keeps the
 * indices the file gives, and the triangle filter and the normals then read past the points
 * (found by fuzzing).
 */
void checkPointIds(vtkPolyData& poly) {
    const vtkIdType points = poly.GetNumberOfPoints();
    for (vtkCellArray* cells : {poly.GetPolys(), poly.GetStrips()}) {
        const vtkIdType* ids = nullptr;
        vtkIdType count = 0;
        vtkIdType cell = 0;
        for (cells->InitTraversal(); cells->GetNextCell(count, ids); ++cell)
            for (vtkIdType k = 0; k < count; ++k)
                if (ids[k] < 0 || ids[k] >= points)
                    throw Error("face " + std::to_string(cell + 1) + " refers to vertex " +
                                std::to_string(ids[k]) + ", but the mesh has " +
                                std::to_string(points) + " vertices");
    }
}

}  // namespace

const std::vector<std::string>& meshFileExtensions() {
    static const std::vector<std::string> extensions{"obj", "ply",  "stl", "vtp",
                                                     "vtk", "gltf", "glb"};
    return extensions;
}

MeshData readMesh(const std::string& path) {
    countFileRead();
    const std::string ext = lowercaseExtension(path);
    const bool gltf = ext == ".gltf" || ext == ".glb";
    if (ext != ".obj" && ext != ".ply" && ext != ".stl" && ext != ".vtp" && ext != ".vtk" && !gltf)
        readerFor(ext, path);  // fails
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        fail(path, "cannot open the mesh file: no such file");
    if (ext == ".ply") {  // our reader: VTK's drops the custom properties
        MeshData mesh = readPly(path);
        if (mesh.normals.empty()) computeNormals(mesh);
        computeTangents(mesh);
        return mesh;
    }
    auto reader = readerFor(ext, path);
    VtkMessages messages;
    // The reader alone first: a legacy VTK file cut in its cells leaves a broken cell array,
    // on which the triangle filter crashed (found by cutting a file at many lengths).
    reader->Update();
    if (const std::string said = messages.text(); !said.empty() || reader->GetErrorCode() != 0)
        fail(path, "corrupt or unreadable mesh file" + (said.empty() ? "" : ": " + said));
    try {
        if (auto* poly = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0)))
            checkPointIds(*poly);
    } catch (const Error& e) {
        fail(path, e.message());
    }
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputConnection(reader->GetOutputPort());
    triangles->PassVertsOff();
    triangles->PassLinesOff();
    triangles->Update();
    if (const std::string said = messages.text(); !said.empty())
        fail(path, "corrupt or unreadable mesh file: " + said);
    MeshData mesh;
    try {
        mesh = meshFromPolyData(triangles->GetOutput(), false);
    } catch (const Error& e) {
        fail(path, e.message());
    }
    // glTF's texture coordinates start at the top-left of the image, Gratin's (and OpenGL's, and
    // OBJ's) at the bottom-left; VTK passes them on unchanged.
    if (gltf)
        for (glm::vec2& t : mesh.texcoords) t.y = 1.f - t.y;
    computeTangents(mesh);
    return mesh;
}

MeshData meshFromPolyData(vtkPolyData* input, bool triangulate) {
    if (!input) throw Error("no poly data given");
    checkPointIds(*input);
    vtkSmartPointer<vtkPolyData> poly = input;
    if (triangulate) {
        vtkNew<vtkTriangleFilter> triangles;
        triangles->SetInputData(input);
        triangles->PassVertsOff();
        triangles->PassLinesOff();
        triangles->Update();
        poly = triangles->GetOutput();
    }
    if (poly->GetNumberOfPolys() == 0) throw Error("the mesh has no triangles");
    MeshData mesh;
    const vtkIdType n = poly->GetNumberOfPoints();
    vtkDataArray* normals = poly->GetPointData()->GetNormals();
    vtkDataArray* tcoords = poly->GetPointData()->GetTCoords();
    // vtkOBJReader keeps as many normals and texture coordinates as the file has, fewer than
    // the points when the last vertices are in no face (a valid file): zeros for those, not a
    // read past the array (SEGV, found with the OBJ index check).
    const auto component = [](vtkDataArray* array, vtkIdType i, int c) {
        return i < array->GetNumberOfTuples() ? float(array->GetComponent(i, c)) : 0.f;
    };
    const bool hasNormals = normals && normals->GetNumberOfComponents() >= 3;
    const bool hasTcoords = tcoords && tcoords->GetNumberOfComponents() >= 2;
    mesh.positions.reserve(std::size_t(n));
    for (vtkIdType i = 0; i < n; ++i) {
        double p[3];
        poly->GetPoint(i, p);
        mesh.positions.emplace_back(float(p[0]), float(p[1]), float(p[2]));
        if (hasNormals)
            mesh.normals.emplace_back(component(normals, i, 0), component(normals, i, 1),
                                      component(normals, i, 2));
        if (hasTcoords)
            mesh.texcoords.emplace_back(component(tcoords, i, 0), component(tcoords, i, 1));
    }
    vtkCellArray* polys = poly->GetPolys();
    mesh.indices.reserve(std::size_t(polys->GetNumberOfCells()) * 3);
    const vtkIdType* ids = nullptr;
    vtkIdType count = 0;
    for (polys->InitTraversal(); polys->GetNextCell(count, ids);) {
        if (count != 3) continue;  // triangulated: only triangles are left
        for (int k = 0; k < 3; ++k) mesh.indices.push_back(std::uint32_t(ids[k]));
    }
    if (mesh.indices.empty()) throw Error("the mesh has no triangles");
    // Every other numeric point array of 1 to 4 components: the scientist's data.
    vtkPointData* data = poly->GetPointData();
    for (int a = 0; a < data->GetNumberOfArrays(); ++a) {
        vtkDataArray* array = data->GetArray(a);
        if (!array || array == normals || array == tcoords) continue;
        const int components = array->GetNumberOfComponents();
        if (components < 1 || components > 4) continue;
        VertexAttribute attribute;
        attribute.name = array->GetName() ? array->GetName() : "array" + std::to_string(a);
        attribute.components = components;
        attribute.values.reserve(std::size_t(n) * std::size_t(components));
        for (vtkIdType i = 0; i < n; ++i)
            for (int c = 0; c < components; ++c) attribute.values.push_back(component(array, i, c));
        attribute.range = valueRange(attribute.values);
        mesh.attributes.push_back(std::move(attribute));
    }
    if (mesh.normals.empty()) computeNormals(mesh);
    return mesh;
}

}  // namespace gratin::readers
