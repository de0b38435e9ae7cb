#include <gtest/gtest.h>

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
