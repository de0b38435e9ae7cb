#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>

#include "SharedData.h"
#include "TempDir.h"
#include "gratin/engine/core/Error.h"
#include "gratin/readers/MeshReader.h"

using namespace gratin;
namespace fs = std::filesystem;

namespace {

fs::path sharedMeshes() {
    return gratin::testing::sharedDataDir() / "meshes";
}

void expectError(const std::string& path, const std::string& fragment) {
    try {
        readers::readMesh(path);
        ADD_FAILURE() << path;
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
}

}  // namespace

TEST(MeshReader, TheCommittedScanReadsWithNormals) {
    const MeshData angel =
        readers::readMesh(std::string(GRATIN_TEST_DATA_DIR) + "/Angel_decimated.vtp");
    EXPECT_EQ(angel.positions.size(), 18412u);
    EXPECT_EQ(angel.indices.size(), 35804u * 3);
    ASSERT_EQ(angel.normals.size(), angel.positions.size())
        << "computed: the file has no point arrays";
    for (std::size_t i = 0; i < angel.normals.size(); i += 997)
        EXPECT_NEAR(glm::length(angel.normals[i]), 1.f, 1e-3f);
    const auto [lo, hi] = bounds(angel);
    EXPECT_NEAR(lo.z, -116.6f, 0.1f);
    EXPECT_NEAR(hi.z, 205.2f, 0.1f);
}

TEST(MeshReader, EveryFormatOfTheSharedMeshes) {
    GRATIN_REQUIRE_SHARED_DATA(sharedMeshes());
    const std::pair<const char*, std::size_t> meshes[] = {{"bunny.ply", 69451},
                                                          {"armadillo.obj", 86482},
                                                          {"masif_2V9T_B.ply", 8272},
                                                          {"horse.ply", 96966},
                                                          {"greatWhite.stl", 6264}};
    for (const auto& [name, triangles] : meshes) {
        const MeshData mesh = readers::readMesh((sharedMeshes() / name).string());
        EXPECT_EQ(mesh.indices.size(), triangles * 3) << name;
        EXPECT_EQ(mesh.normals.size(), mesh.positions.size()) << name;
    }
}

TEST(MeshReader, BadFilesAreErrorsNamingTheFile) {
    gratin::testing::TempDir dir("meshes");
    expectError((dir.path / "missing.obj").string(), "no such file");
    expectError((dir.path / "mesh.fbx").string(),
                "unsupported mesh file type '.fbx' (supported: .obj");
    const std::string magic = (dir.path / "magic.ply").string();
    std::ofstream(magic) << "not a ply at all\n";
    expectError(magic, "not a PLY file");
    const std::string points = (dir.path / "points.obj").string();
    std::ofstream(points) << "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    expectError(points, "the mesh has no triangles");
    // A binary STL cut in its triangles: 2 declared, 1 and a half there.
    const std::string stl = (dir.path / "cut.stl").string();
    {
        std::string bytes(84 + 75, '\0');
        bytes.replace(0, 6, "binary");
        bytes[80] = 2;
        std::ofstream(stl, std::ios::binary) << bytes;
    }
    expectError(stl, "truncated STL file: 2 triangles declared (184 bytes), 159 found");
    // Starting with "solid" does not make a file ASCII: VTK reads binary past a few binary
    // bytes, and allocates for the count (found by fuzzing: 16 GB).
    const std::string disguised = (dir.path / "disguised.stl").string();
    {
        std::string bytes = "solid t\n" + std::string(12, '\0') + "facet normal 0 0 1\n";
        bytes.resize(105, ' ');
        bytes.replace(80, 4, "cet\n");
        std::ofstream(disguised, std::ios::binary) << bytes;
    }
    expectError(disguised, "truncated STL file: 175400291 triangles declared");
    // An ASCII STL named in UTF-8 is ASCII still.
    const std::string named = (dir.path / "named.stl").string();
    std::ofstream(named) << "solid Gr\xc3\xa4ber\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
                            "vertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid\n";
    EXPECT_EQ(readers::readMesh(named).indices.size(), 3u);
    // The bunny cut after its header and a few vertices (its first 2000 bytes, committed).
    const std::string cut = std::string(GRATIN_TEST_DATA_DIR) + "/Bad/bunny-cut.ply";
    try {
        const MeshData mesh = readers::readMesh(cut);
        ADD_FAILURE() << "a truncated PLY read with " << mesh.indices.size() / 3 << " triangles";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("bunny-cut.ply"), std::string::npos) << e.what();
    }
}

TEST(MeshData, TangentsFollowIncreasingUAndStayOrthogonalToTheNormals) {
    // A quad in the xy plane whose u runs along +y: the tangent is +y.
    MeshData quad;
    quad.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    quad.normals.assign(4, glm::vec3(0, 0, 1));
    quad.texcoords = {{0, 0}, {0, 1}, {1, 1}, {1, 0}};
    quad.indices = {0, 1, 2, 0, 2, 3};
    computeTangents(quad);
    for (const glm::vec3& t : quad.tangents) {
        EXPECT_NEAR(t.y, 1.f, 1e-6f);
        EXPECT_NEAR(t.x, 0.f, 1e-6f);
    }
    // Without texture coordinates (the statue): unit vectors orthogonal to the normals.
    const MeshData angel =
        readers::readMesh(std::string(GRATIN_TEST_DATA_DIR) + "/Angel_decimated.vtp");
    ASSERT_EQ(angel.tangents.size(), angel.positions.size());
    for (std::size_t i = 0; i < angel.tangents.size(); i += 101) {
        EXPECT_NEAR(glm::length(angel.tangents[i]), 1.f, 1e-4f);
        EXPECT_NEAR(glm::dot(angel.tangents[i], angel.normals[i]), 0.f, 1e-4f);
    }
    MeshData noNormals = quad;
    noNormals.normals.clear();
    EXPECT_THROW(computeTangents(noNormals), Error);
}

namespace {

const VertexAttribute* attributeNamed(const MeshData& mesh, const std::string& name) {
    for (const VertexAttribute& a : mesh.attributes)
        if (a.name == name) return &a;
    return nullptr;
}

}  // namespace

TEST(MeshReader, PlyCustomPropertiesAndColoursBecomeVertexAttributes) {
    GRATIN_REQUIRE_SHARED_DATA(sharedMeshes());
    // A MaSIF molecular surface (ASCII): charge, hbond, hphob, iface per vertex, and normals.
    const MeshData surface = readers::readMesh((sharedMeshes() / "masif_2V9T_B.ply").string());
    ASSERT_EQ(surface.positions.size(), 4135u);
    std::vector<std::string> names;
    for (const VertexAttribute& a : surface.attributes) names.push_back(a.name);
    EXPECT_EQ(names, (std::vector<std::string>{"charge", "hbond", "hphob", "iface"}));
    // The first vertex line: -5.557 -37.705 -29.04 -0.327437 -0.269839 4.2 0 0.0144633 ...
    EXPECT_FLOAT_EQ(attributeNamed(surface, "charge")->values[0], -0.327437f);
    EXPECT_FLOAT_EQ(attributeNamed(surface, "hphob")->values[0], 4.2f);
    EXPECT_FLOAT_EQ(surface.positions[0].y, -37.705f);
    EXPECT_FLOAT_EQ(surface.normals[0].x, 0.0144633f) << "the file's normals, not computed ones";
    EXPECT_EQ(attributeNamed(surface, "hphob")->range, glm::vec2(-4.5f, 4.5f));
    // The horse (binary big-endian): 8-bit colours as a 3-component attribute in [0, 1].
    const MeshData horse = readers::readMesh((sharedMeshes() / "horse.ply").string());
    const VertexAttribute* colour = attributeNamed(horse, "color");
    ASSERT_TRUE(colour);
    EXPECT_EQ(colour->components, 3);
    EXPECT_EQ(colour->values.size(), horse.positions.size() * 3);
    EXPECT_GE(colour->range.x, 0.f);
    EXPECT_LE(colour->range.y, 1.f);
    ASSERT_TRUE(attributeNamed(horse, "confidence"));
}

TEST(MeshReader, VtkPointArraysBecomeVertexAttributes) {
    gratin::testing::TempDir dir("mesh-arrays");
    std::ofstream(dir.path / "quad.vtk")
        << "# vtk DataFile Version 3.0\nquad\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n"
           "0 0 0 1 0 0 1 1 0 0 1 0\nPOLYGONS 1 5\n4 0 1 2 3\nPOINT_DATA 4\n"
           "SCALARS temperature float 1\nLOOKUP_TABLE default\n10 20 30 40\n"
           "VECTORS flow float\n1 0 0 0 1 0 0 0 1 1 1 1\n";
    const MeshData quad = readers::readMesh((dir.path / "quad.vtk").string());
    EXPECT_EQ(quad.indices.size(), 6u);
    const VertexAttribute* temperature = attributeNamed(quad, "temperature");
    ASSERT_TRUE(temperature);
    EXPECT_EQ(temperature->values, (std::vector<float>{10, 20, 30, 40}));
    EXPECT_EQ(temperature->range, glm::vec2(10.f, 40.f));
    const VertexAttribute* flow = attributeNamed(quad, "flow");
    ASSERT_TRUE(flow);
    EXPECT_EQ(flow->components, 3);
}

/** PLY cut at many lengths, ASCII and binary (the lesson of the face list that crashed VTK):
 *  an error naming the file every time, never a crash or a mesh read short. */
TEST(MeshReader, PlyCutAtManyLengthsOrWithBadIndicesFailsCleanly) {
    GRATIN_REQUIRE_SHARED_DATA(sharedMeshes());
    gratin::testing::TempDir dir("ply-cuts");
    for (const char* name : {"masif_2V9T_B.ply", "horse.ply"}) {
        std::ifstream in(sharedMeshes() / name, std::ios::binary);
        const std::string bytes{std::istreambuf_iterator<char>(in),
                                std::istreambuf_iterator<char>()};
        std::vector<std::size_t> lengths = {0, 3, 20, 200, 400};
        for (int i = 1; i < 50; ++i) lengths.push_back(bytes.size() * std::size_t(i) / 50);
        for (std::size_t back : {1u, 2u, 5u, 13u}) lengths.push_back(bytes.size() - back);
        for (std::size_t length : lengths) {
            const fs::path cut = dir.path / ("cut-" + std::to_string(length) + ".ply");
            std::ofstream(cut, std::ios::binary) << bytes.substr(0, length);
            try {
                const MeshData mesh = readers::readMesh(cut.string());
                // Only a cut in the last face's trailing white space may still read whole.
                EXPECT_EQ(mesh.indices.size() % 3, 0u);
                EXPECT_GE(length, bytes.size() - 2) << name << " cut at " << length << " read";
            } catch (const Error& e) {
                EXPECT_NE(std::string(e.what()).find(cut.filename().string()), std::string::npos)
                    << e.what();
            }
        }
    }
    const std::string header =
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
        "0 0 0\n1 0 0\n0 1 0\n";
    std::ofstream(dir.path / "index.ply") << header << "3 0 1 7\n";
    expectError((dir.path / "index.ply").string(), "face 0 of 1 names vertex 7 of 3");
    std::ofstream(dir.path / "count.ply") << header << "200 0 1 2\n";
    expectError((dir.path / "count.ply").string(), "truncated PLY file: it ends in face 0 of 1");
    std::ofstream(dir.path / "word.ply") << header << "3 0 one 2\n";
    expectError((dir.path / "word.ply").string(), "not a number in face 0 of 1");
    std::ofstream(dir.path / "type.ply") << "ply\nformat ascii 1.0\nelement vertex 3\n"
                                            "property quaternion x\nend_header\n";
    expectError((dir.path / "type.ply").string(), "type.ply:4: unknown property type 'quaternion'");
}

/** Every other mesh format cut at many lengths: an error naming the file, or a mesh read
 *  whole (a cut in trailing text), never a crash or a hang. Which cuts still read, and with
 *  what, is printed: an OBJ or a legacy VTK file cut between two whole faces is a smaller
 *  valid file, which no reader can tell from one written that way. */
TEST(MeshReader, EveryFormatCutAtManyLengthsFailsCleanlyOrReadsAValidMesh) {
    GRATIN_REQUIRE_SHARED_DATA(sharedMeshes());
    gratin::testing::TempDir dir("mesh-cuts");
    // A legacy VTK file with a point array, written here.
    std::ofstream(dir.path / "quad.vtk")
        << "# vtk DataFile Version 3.0\nquad\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n"
           "0 0 0 1 0 0 1 1 0 0 1 0\nPOLYGONS 2 8\n3 0 1 2\n3 0 2 3\nPOINT_DATA 4\n"
           "SCALARS temperature float 1\nLOOKUP_TABLE default\n10 20 30 40\n";
    const fs::path data = GRATIN_TEST_DATA_DIR;
    const fs::path files[] = {data / "Angel_decimated.vtp",      data / "tetrahedron.obj",
                              sharedMeshes() / "greatWhite.stl", dir.path / "quad.vtk",
                              data / "sphere-ascii.vtk",         data / "sphere-binary.vtk"};
    for (const fs::path& file : files) {
        std::ifstream in(file, std::ios::binary);
        const std::string bytes{std::istreambuf_iterator<char>(in),
                                std::istreambuf_iterator<char>()};
        const MeshData whole = readers::readMesh(file.string());
        std::vector<std::size_t> lengths = {0, 1, 10, 84, 100};
        for (int i = 1; i < 40; ++i) lengths.push_back(bytes.size() * std::size_t(i) / 40);
        for (std::size_t back : {1u, 3u, 17u}) lengths.push_back(bytes.size() - back);
        int read = 0;
        for (std::size_t length : lengths) {
            if (length >= bytes.size()) continue;
            const fs::path cut =
                dir.path / ("cut-" + std::to_string(length) + "-" + file.filename().string());
            std::ofstream(cut, std::ios::binary) << bytes.substr(0, length);
            try {
                const MeshData mesh = readers::readMesh(cut.string());
                ++read;
                EXPECT_NO_THROW(checkMesh(mesh)) << cut;
                EXPECT_LE(mesh.indices.size(), whole.indices.size()) << cut;
            } catch (const Error& e) {
                EXPECT_NE(std::string(e.what()).find(cut.filename().string()), std::string::npos)
                    << e.what();
            }
        }
        std::printf("%s: %d of %zu cuts read as a valid smaller mesh\n", file.filename().c_str(),
                    read, lengths.size());
    }
}

/** Inputs that corrupted VTK's heap (found by flipping bytes): each is now an error. */
TEST(MeshReader, IndicesOutOfRangeAreErrorsBeforeVtkReadsThem) {
    gratin::testing::TempDir dir("mesh-indices");
    // An OBJ face naming a fourth vertex of three (vtkOBJReader wrote past its arrays).
    std::ofstream(dir.path / "face.obj") << "v 1 1 1\nv -1 -1 1\nv -1 1 -1\nf 1 2 4\n";
    expectError((dir.path / "face.obj").string(), "face.obj:4: an index names vertex 4 of 3");
    std::ofstream(dir.path / "normal.obj")
        << "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//2 3//1\n";
    expectError((dir.path / "normal.obj").string(), "an index names normal 2 of 1");
    // A binary legacy VTK file whose connectivity names a point that is not there.
    std::ifstream in(std::string(GRATIN_TEST_DATA_DIR) + "/sphere-binary.vtk", std::ios::binary);
    std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    const std::size_t at = bytes.find("CONNECTIVITY vtktypeint64\n");
    ASSERT_NE(at, std::string::npos);
    bytes[at + 26] = char(0x7f);  // the first id's high byte (big-endian)
    std::ofstream(dir.path / "ids.vtk", std::ios::binary) << bytes;
    expectError((dir.path / "ids.vtk").string(), "POLYGONS names point");
}

/**
 * OBJ indices as vtkOBJReader reads them, with sscanf from each word to the end of the line:
 * a texture coordinate the file lacks, read across a blank, made VTK read an empty vector
 * (SEGV, found by fuzzing: Bad/Fuzz/mesh-reader/obj-texture-index-after-a-blank.obj).
 */
TEST(MeshReader, ObjIndicesAreCheckedAsVtkReadsThem) {
    gratin::testing::TempDir dir("mesh-obj-indices");
    const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    const auto write = [&](const std::string& name, const std::string& text) {
        std::ofstream(dir.path / name, std::ios::binary) << text;
        return (dir.path / name).string();
    };
    // "3/ 4" is vertex 3, texture coordinate 4 to VTK (%d skips the blank), of none.
    expectError(write("blank.obj", triangle + "v 1 1 0\nf 2 3/ 4\n"),
                "blank.obj:5: an index names texture coordinate 4 of 0 (read from '3/ 4')");
    // A negative index counts back from the vertices before the line, not all of them.
    expectError(write("back.obj", "v 0 0 0\nf -1 -2 -1\nv 1 0 0\nv 0 1 0\n"),
                "back.obj:2: an index names vertex -2 of 1 defined before it");
    expectError(write("zero.obj", triangle + "vt 0 0\nf 1/1 2/0 3/1\n"),
                "zero.obj:5: an index names texture coordinate 0 of 1");
    expectError(write("normal.obj", triangle + "vn 0 0 1\nf 1//1 2//1 3//-2\n"),
                "normal.obj:5: an index names normal -2 of 1 defined before it");
    // An index past an int wraps in sscanf, as it does in VTK: 2^32 + 4 is vertex 4.
    expectError(write("wrap.obj", triangle + "f 1 2 4294967300\n"),
                "wrap.obj:4: an index names vertex 4 of 3");
    expectError(write("line.obj", triangle + "l 1 7/1\nf 1 2 3\n"),
                "line.obj:4: an index names vertex 7 of 3");
    expectError(write("word.obj", triangle + "f 1 2 x3\n"), "word.obj:4: 'x3' is not an index");
    expectError(write("end.obj", triangle + "f 1 2 \\\n"),
                "end.obj:4: the line ends in '\\' but no line follows");
    expectError(write("nul.obj", triangle + std::string("f 1 2 3\0 9\n", 11)),
                "nul.obj:4: a NUL byte in the line");
    // What VTK reads stays readable: a vt after the face naming it, a face continued on the
    // next line, an int-wrapped index that lands on a vertex, indices back from the end.
    for (const std::string& text :
         {triangle + "f 1/1 2/1 3/1\nvt 0 0\n", triangle + "f 1 2 \\\n 3\n",
          triangle + "f 1 2 4294967299\n", triangle + "f -3 -2 -1\n"}) {
        const std::string path = write("good.obj", text);
        EXPECT_NO_THROW(EXPECT_EQ(readers::readMesh(path).indices.size(), 3u)) << text;
    }
    // Fewer normals than vertices, the last vertices in no face: VTK keeps the short array,
    // which was read past (SEGV); the vertices without one get zeros.
    std::string unused;
    for (int i = 0; i < 20000; ++i) unused += "v 5 5 5\n";
    const MeshData mesh = readers::readMesh(
        write("short.obj", triangle + unused + "vn 0 0 1\nvn 0 0 1\nvn 0 0 1\nf 1//1 2//2 3//3\n"));
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
    EXPECT_EQ(mesh.normals[0], glm::vec3(0.f, 0.f, 1.f));
    EXPECT_EQ(mesh.normals.back(), glm::vec3(0.f));
}

/**
 * glTF nesting VTK 9.1 recurses into: JSON past jsoncpp's stackLimit threw out of the parse
 * (an abort, found by fuzzing: Bad/Fuzz/mesh-reader/gltf-json-nested-too-deep.gltf), and a
 * node hierarchy is walked once per level (a cycle overflowed the stack).
 */
TEST(MeshReader, GltfNestingPastWhatVtkRecursesIsRefused) {
    gratin::testing::TempDir dir("mesh-gltf-nesting");
    const auto write = [&](const std::string& name, const std::string& text) {
        std::ofstream(dir.path / name, std::ios::binary) << text;
        return (dir.path / name).string();
    };
    // One triangle, drawn by the nodes given.
    const auto scene = [](const std::string& nodes) {
        return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], )"
               R"("nodes": [)" +
               nodes +
               R"(], "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}], )"
               R"("buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,)"
               R"(AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}], )"
               R"("bufferViews": [{"buffer": 0, "byteLength": 36}], "accessors": [{"bufferView": )"
               R"(0, "componentType": 5126, "count": 3, "type": "VEC3"}]})";
    };
    const auto chain = [](int length) {
        std::string nodes;
        for (int i = 0; i + 1 < length; ++i)
            nodes += R"({"mesh": 0, "children": [)" + std::to_string(i + 1) + "]}, ";
        return nodes + R"({"mesh": 0})";
    };
    EXPECT_EQ(readers::readMesh(write("one.gltf", scene(R"({"mesh": 0})"))).positions.size(), 3u);
    expectError(write("deep.gltf", R"({"asset": {"version": "2.0"}, "x": )" +
                                       std::string(1500, '[') + std::string(1500, ']') + "}"),
                "corrupt glTF file: its JSON nests arrays or objects more than 1000 deep");
    expectError(write("cycle.gltf", scene(R"({"mesh": 0, "children": [0]})")),
                "node 0 is its own ancestor (a cycle of children)");
    expectError(write("loop.gltf", scene(R"({"children": [1]}, {"mesh": 0, "children": [0]})")),
                "is its own ancestor");
    expectError(write("twice.gltf", scene(R"({"children": [1, 1]}, {"mesh": 0})")),
                "node 1 is a child of node 0 and of node 0 (glTF nodes form trees");
    // A thousand levels read (each node's triangle, merged); one more is refused.
    EXPECT_EQ(readers::readMesh(write("chain.gltf", scene(chain(1000)))).positions.size(), 3000u);
    expectError(write("longer.gltf", scene(chain(1001))),
                "node 1000 lies more than 1000 levels down the node hierarchy");
}

/** Headers written to hurt the checks themselves (found by a review). */
TEST(MeshReader, HostileCountsAndCasesAreRefusedQuickly) {
    gratin::testing::TempDir dir("mesh-hostile");
    // Two hundred million vertices declared over a few bytes: refused before allocating.
    std::ofstream(dir.path / "many.ply") << "ply\nformat binary_little_endian 1.0\nelement vertex "
                                            "200000000\nproperty float x\nproperty float y\n"
                                            "property float z\nend_header\n0123456789";
    expectError((dir.path / "many.ply").string(), "200000000 vertices declared");
    // An element without properties, of any count, holds nothing to read.
    std::ofstream(dir.path / "empty.ply")
        << "ply\nformat ascii 1.0\nelement junk 2147483648\nelement vertex 3\nproperty float x\n"
           "property float y\nproperty float z\nelement face 1\n"
           "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    EXPECT_EQ(readers::readMesh((dir.path / "empty.ply").string()).indices.size(), 3u);
    std::ofstream(dir.path / "nan.ply")
        << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
           "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
           "end_header\n0 0 0\n1 0 0\n0 1 0\nnan 0 1 2\n";
    expectError((dir.path / "nan.ply").string(), "a list of nan values in face 0 of 1");
    // Legacy VTK: keywords in lower case are VTK's too; a cell past the declared count; a
    // count whose products would overflow.
    const std::string head = "# vtk DataFile Version 3.0\nt\nascii\nDATASET POLYDATA\n";
    std::ofstream(dir.path / "lower.vtk") << head
                                          << "points 3 float\n0 0 0 1 0 0 0 1 0\n"
                                             "polygons 1 4\n3 0 1 9\n";
    expectError((dir.path / "lower.vtk").string(), "POLYGONS names point 9 of 3");
    std::ofstream(dir.path / "cells.vtk") << head
                                          << "POINTS 3 float\n0 0 0 1 0 0 0 1 0\n"
                                             "POLYGONS 1 8\n3 0 1 2\n3 0 1 99999999\n";
    expectError((dir.path / "cells.vtk").string(), "POLYGONS names point 99999999 of 3");
    std::ofstream(dir.path / "huge.vtk") << head
                                         << "POINTS 6148914691236517206 float\n"
                                            "0 0 0 1 0 0\n";
    expectError((dir.path / "huge.vtk").string(), "the count 6148914691236517206 is too large");
    // VTK takes a word that starts with a keyword for the keyword: a FIELD here (its crash
    // found by fuzzing).
    std::ofstream(dir.path / "prefix.vtk") << head << "FIELDPOINTS 3 float\n0 0 0 1 0 0 0 1 0\n";
    expectError((dir.path / "prefix.vtk").string(), "FIELDPOINTS");
    // VTK lays cells out by the version: offsets from 5 on, the old counts before, and when the
    // version cannot be read (a 5.1 layout under an unreadable version crashed VTK; fuzzing).
    const std::string cells51 =
        "ascii\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\n"
        "POLYGONS 2 3\nOFFSETS vtktypeint64\n0 3\n"
        "CONNECTIVITY vtktypeint64\n0 1 2\n";
    std::ofstream(dir.path / "v51.vtk") << "# vtk DataFile Version 5.1\nt\n" << cells51;
    EXPECT_EQ(readers::readMesh((dir.path / "v51.vtk").string()).indices.size(), 3u);
    std::ofstream(dir.path / "unversioned.vtk", std::ios::binary)
        << "# vtk DataFile Version " << std::string(3, '\0')
        << "\xff"
           "5.1\nt\n"
        << cells51;
    expectError((dir.path / "unversioned.vtk").string(), "POLYGONS declares 3 values, 0 found");
    std::ofstream(dir.path / "old.vtk") << head << "POINTS 3 float\n0 0 0 1 0 0 0 1 0\n"
                                        << "POLYGONS 2 3\nOFFSETS vtktypeint64\n0 3\n";
    expectError((dir.path / "old.vtk").string(), "POLYGONS declares 3 values, 0 found");
    std::ofstream(dir.path / "new.vtk") << "# vtk DataFile Version 5.1\nt\nascii\n"
                                        << "DATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\n"
                                        << "POLYGONS 1 4\n3 0 1 2\n";
    expectError((dir.path / "new.vtk").string(), "POLYGONS: OFFSETS expected");
    // VTK reads a type missing from its line from the values, and takes "DATASET(" for
    // DATASET (both crashed it; found by fuzzing).
    std::ofstream(dir.path / "untyped.vtk") << "# vtk DataFile Version 3.0\nt\nBINARY\n"
                                            << "DATASET POLYDATA\nPOINTS 1\n"
                                            << std::string(12, 'x');
    expectError((dir.path / "untyped.vtk").string(), "'POINTS' lacks its data type");
    std::ofstream(dir.path / "paren.vtk")
        << "# vtk DataFile Version 3.0\nt\nascii\nDATASET( POLYDATA\nPOINTS 3 float\n"
        << "0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 7\n";
    expectError((dir.path / "paren.vtk").string(), "POLYGONS names point 7 of 3");
    std::ofstream(dir.path / "nodataset.vtk") << "# vtk DataFile Version 3.0\nt\nascii\n"
                                              << "POINT_DATA 99999999999\n";
    expectError((dir.path / "nodataset.vtk").string(), "not 'DATASET POLYDATA'");
}

/** A compressed array's header declares its blocks: vtkXMLDataParser allocates what it says
 *  (a fuzzed .vti asked for 8 GB). More blocks, or more compressed bytes, than the file holds
 *  are refused, inline (base64) as in the statue's .vtp. */
TEST(MeshReader, VtpBlockHeadersPastTheirDataAreErrorsNamingTheArray) {
    gratin::testing::TempDir dir("vtp-blocks");
    std::ifstream in(std::string(GRATIN_TEST_DATA_DIR) + "/Angel_decimated.vtp", std::ios::binary);
    const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    const std::size_t array = bytes.find("<DataArray");
    const std::size_t data = bytes.find_first_not_of(" \n", bytes.find('>', array) + 1);
    ASSERT_NE(data, std::string::npos);
    const int line =
        int(std::count(bytes.begin(), bytes.begin() + std::ptrdiff_t(array), '\n')) + 1;
    // "////" is three 0xff bytes: at least 16,777,215 blocks.
    std::string blocks = bytes;
    blocks.replace(data, 4, "////");
    std::ofstream(dir.path / "blocks.vtp", std::ios::binary) << blocks;
    expectError((dir.path / "blocks.vtp").string(),
                ":" + std::to_string(line) + ": DataArray 'Points': its header declares");
    // The first block's compressed size (the fourth word) made far too large.
    std::string sizes = bytes;
    sizes.replace(data + 16, 4, "////");
    std::ofstream(dir.path / "sizes.vtp", std::ios::binary) << sizes;
    expectError((dir.path / "sizes.vtp").string(), "compressed bytes, but");
}
