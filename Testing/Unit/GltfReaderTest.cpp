// glTF 2.0 through readMesh(): files written by the test (one embedded base64 buffer), merged
// scenes with node transforms, the GLB container, and broken files.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <glm/geometric.hpp>
#include <string>
#include <vector>

#include "TempDir.h"
#include "gratin/engine/core/Error.h"
#include "gratin/readers/MeshReader.h"

using namespace gratin;

namespace {

std::string base64(const std::string& bytes) {
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        std::uint32_t v = std::uint32_t(std::uint8_t(bytes[i])) << 16;
        if (i + 1 < bytes.size()) v |= std::uint32_t(std::uint8_t(bytes[i + 1])) << 8;
        if (i + 2 < bytes.size()) v |= std::uint8_t(bytes[i + 2]);
        out += digits[(v >> 18) & 63];
        out += digits[(v >> 12) & 63];
        out += i + 1 < bytes.size() ? digits[(v >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? digits[v & 63] : '=';
    }
    return out;
}

template <class T>
std::string bytesOf(const std::vector<T>& values) {
    return std::string(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

/**
 * A unit quad (two triangles, normals +z, texture coordinates with glTF's v down) in one buffer,
 * drawn twice: by node 0 as it is, and by node 2 (scaled by 2) under node 1 (turned 90 degrees
 * about x, then moved by 5 along x). Pieces of the JSON can be replaced to break it.
 */
struct QuadScene {
    std::string buffer;
    std::string bufferUri;                 ///< default: the buffer as a base64 data URI
    std::size_t declaredBufferLength = 0;  ///< default: the buffer's size
    std::string version = "2.0";
    std::string node0 = R"({"mesh": 0})";
    std::string mode;  ///< e.g. R"(, "mode": 0)" for points

    QuadScene() {
        const std::vector<float> positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
        const std::vector<float> normals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
        const std::vector<float> texcoords = {0, 0, 1, 0, 1, 1, 0, 1};
        const std::vector<std::uint16_t> indices = {0, 1, 2, 0, 2, 3};
        buffer = bytesOf(positions) + bytesOf(normals) + bytesOf(texcoords) + bytesOf(indices);
    }

    std::string json() const {
        const std::string uri = bufferUri.empty()
                                    ? "data:application/octet-stream;base64," + base64(buffer)
                                    : bufferUri;
        const std::size_t length = declaredBufferLength ? declaredBufferLength : buffer.size();
        return R"({"asset": {"version": ")" + version + R"("},
 "scene": 0, "scenes": [{"nodes": [0, 1]}],
 "nodes": [)" + node0 +
               R"(,
           {"translation": [5, 0, 0], "rotation": [0.7071068, 0, 0, 0.7071068], "children": [2]},
           {"mesh": 0, "scale": [2, 2, 2]}],
 "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
                             "indices": 3)" +
               mode + R"(}]}],
 "buffers": [{"byteLength": )" +
               std::to_string(length) + R"(, "uri": ")" + uri + R"("}],
 "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48},
                 {"buffer": 0, "byteOffset": 48, "byteLength": 48},
                 {"buffer": 0, "byteOffset": 96, "byteLength": 32},
                 {"buffer": 0, "byteOffset": 128, "byteLength": 12}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                "min": [0, 0, 0], "max": [1, 1, 0]},
               {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
               {"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"},
               {"bufferView": 3, "componentType": 5123, "count": 6, "type": "SCALAR"}]}
)";
    }
};

/** The same document as a .glb: the JSON chunk, then the buffer as the binary chunk. */
std::string glb(QuadScene scene) {
    scene.bufferUri = "x";  // replaced below: a .glb's buffer 0 has no uri
    std::string json = scene.json();
    const std::string uri = R"(, "uri": "x")";
    json.erase(json.find(uri), uri.size());
    while (json.size() % 4) json += ' ';
    std::string binary = scene.buffer;
    while (binary.size() % 4) binary += '\0';
    auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
    const std::uint32_t total =
        12 + 8 + std::uint32_t(json.size()) + 8 + std::uint32_t(binary.size());
    return u32(0x46546C67) + u32(2) + u32(total) + u32(std::uint32_t(json.size())) +
           u32(0x4E4F534A) + json + u32(std::uint32_t(binary.size())) + u32(0x004E4942) + binary;
}

std::string write(const gratin::testing::TempDir& dir, const std::string& name,
                  const std::string& contents) {
    const std::string path = (dir.path / name).string();
    std::ofstream(path, std::ios::binary) << contents;
    return path;
}

/** Index of the vertex at @p p, -1 when none. */
int vertexAt(const MeshData& mesh, glm::vec3 p) {
    for (std::size_t i = 0; i < mesh.positions.size(); ++i)
        if (glm::length(mesh.positions[i] - p) < 1e-5f) return int(i);
    return -1;
}

void expectQuadScene(const MeshData& mesh) {
    EXPECT_EQ(mesh.indices.size(), 4u * 3) << "two quads of two triangles";
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
    ASSERT_EQ(mesh.texcoords.size(), mesh.positions.size());
    // Node 0: as in the file, texture coordinates turned bottom-up.
    const int corner = vertexAt(mesh, {1, 0, 0});
    ASSERT_GE(corner, 0);
    EXPECT_EQ(mesh.normals[corner], glm::vec3(0, 0, 1));
    EXPECT_EQ(mesh.texcoords[corner], glm::vec2(1, 1)) << "glTF (1, 0) is the top right";
    // Node 2: (1, 1, 0) scaled by 2, turned about x (y becomes z), moved to x + 5.
    const int moved = vertexAt(mesh, {7, 0, 2});
    ASSERT_GE(moved, 0) << "node transforms applied";
    EXPECT_LT(glm::length(mesh.normals[moved] - glm::vec3(0, -1, 0)), 1e-5f)
        << "normals turned too";
    const auto [lo, hi] = bounds(mesh);
    EXPECT_LT(glm::length(lo - glm::vec3(0, 0, 0)), 1e-5f);
    EXPECT_LT(glm::length(hi - glm::vec3(7, 1, 2)), 1e-5f);
}

void expectError(const std::string& path, const std::string& fragment) {
    try {
        readers::readMesh(path);
        ADD_FAILURE() << "no error for " << path;
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
}

}  // namespace

TEST(GltfReader, SceneNodesAreMergedWithTheirTransforms) {
    gratin::testing::TempDir dir("gltf");
    expectQuadScene(readers::readMesh(write(dir, "quads.gltf", QuadScene().json())));
}

TEST(GltfReader, BinaryGlbGivesTheSameMesh) {
    gratin::testing::TempDir dir("glb");
    expectQuadScene(readers::readMesh(write(dir, "quads.glb", glb(QuadScene()))));
}

TEST(GltfReader, ExternalBufferFileNextToTheGltf) {
    gratin::testing::TempDir dir("gltf-bin");
    QuadScene scene;
    scene.bufferUri = "quads.bin";
    write(dir, "quads.bin", scene.buffer);
    expectQuadScene(readers::readMesh(write(dir, "quads.gltf", scene.json())));
}

TEST(GltfReader, BrokenFilesAreErrorsNamingTheFileAndTheFault) {
    gratin::testing::TempDir dir("gltf-bad");
    expectError((dir.path / "missing.gltf").string(), "no such file");
    expectError(write(dir, "cut.gltf", QuadScene().json().substr(0, 120)),
                "its JSON does not parse");

    QuadScene shortBuffer;
    shortBuffer.declaredBufferLength = shortBuffer.buffer.size() + 4;
    expectError(write(dir, "short.gltf", shortBuffer.json()),
                "buffer 0 holds 140 bytes, 144 declared");

    // VTK 9.1's loader crashes on this one: checked before it reads.
    QuadScene lostBuffer;
    lostBuffer.bufferUri = "lost.bin";
    expectError(write(dir, "lost.gltf", lostBuffer.json()),
                "buffer 0: cannot open its file 'lost.bin'");

    QuadScene wrongMesh;
    wrongMesh.node0 = R"({"mesh": 3})";
    expectError(write(dir, "mesh.gltf", wrongMesh.json()),
                "node 0 refers to meshes 3, which does not exist");

    std::string longAccessor = QuadScene().json();
    longAccessor.replace(longAccessor.find(R"("count": 6)"), 10, R"("count": 7)");
    expectError(write(dir, "accessor.gltf", longAccessor),
                "accessor 3 needs 14 bytes of buffer view 3, which has 12");

    QuadScene oldVersion;
    oldVersion.version = "1.0";
    expectError(write(dir, "old.gltf", oldVersion.json()),
                "glTF version 1.0 (only 2.x is supported)");

    const std::string cutGlb = glb(QuadScene());
    expectError(write(dir, "cut.glb", cutGlb.substr(0, cutGlb.size() - 8)),
                "truncated binary glTF file");

    // VTK's loader passes indices on as they are: one past the vertices reached the normals
    // (found by fuzzing). The scene's two quads are merged into 8 vertices.
    QuadScene farIndex;
    farIndex.buffer[128 + 10] = 9;  // the last index of the first quad's second triangle
    expectError(write(dir, "index.gltf", farIndex.json()),
                "face 2 refers to vertex 9, but the mesh has 8 vertices");
    expectError(write(dir, "index.glb", glb(farIndex)), "face 2 refers to vertex 9");

    // Indices read from the positions' accessor crashed VTK's loader (found by fuzzing).
    std::string positionsAsIndices = QuadScene().json();
    positionsAsIndices.replace(positionsAsIndices.find(R"("indices": 3)"), 12, R"("indices": 0)");
    expectError(write(dir, "kinds.gltf", positionsAsIndices),
                "mesh 0 primitive 0 indices: accessor 0 is VEC3 of componentType 5126, which glTF "
                "does not allow there");

    QuadScene points;
    points.mode = R"(, "mode": 0)";
    expectError(write(dir, "points.gltf", points.json()), "the mesh has no triangles");
}
