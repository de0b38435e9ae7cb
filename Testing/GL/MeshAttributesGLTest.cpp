// A mesh's own per-vertex arrays in the shaders, as a program uses them: the MaSIF molecular
// surface's charge, checked at every covered pixel against the file's values.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "SharedData.h"
#include "gratin/Pipeline.h"
#include "gratin/nodes/GenericObjectNode.h"

using namespace gratin;
namespace fs = std::filesystem;

namespace {

/** The 4th value of every vertex line of an ASCII PLY with x y z charge first: read here,
 *  independently of the engine's reader. */
std::vector<float> chargesOf(const fs::path& ply, std::size_t vertices) {
    std::ifstream in(ply);
    std::string line;
    while (std::getline(in, line) && line != "end_header") {
    }
    std::vector<float> charges;
    for (std::size_t v = 0; v < vertices && std::getline(in, line); ++v) {
        std::istringstream words(line);
        float x, y, z, charge;
        words >> x >> y >> z >> charge;
        charges.push_back(charge);
    }
    return charges;
}

/** Face list of the same file: three vertex indices per triangle. */
std::vector<std::uint32_t> facesOf(const fs::path& ply, std::size_t vertices) {
    std::ifstream in(ply);
    std::string line;
    while (std::getline(in, line) && line != "end_header") {
    }
    for (std::size_t v = 0; v < vertices; ++v) std::getline(in, line);
    std::vector<std::uint32_t> indices;
    int n = 0;
    std::uint32_t a, b, c;
    while (in >> n >> a >> b >> c) indices.insert(indices.end(), {a, b, c});
    return indices;
}

}  // namespace

TEST(MeshAttributes, TheChargeOfEachTriangleReachesTheFragmentsItCovers) {
    const fs::path ply = gratin::testing::sharedDataDir() / "meshes" / "masif_2V9T_B.ply";
    GRATIN_REQUIRE_SHARED_DATA(ply);
    Pipeline p;
    p.setSize({200, 160});
    auto& surface = p.add<nodes::GenericObjectNode>("surface");
    surface.setMeshFile(ply.string());
    // Flat: every fragment of a triangle gets its provoking (last) vertex's charge, with the
    // triangle's number, so each covered pixel can be checked against the file.
    surface.setSource(gl::ShaderStage::Vertex,
                      "flat out float q;\n"
                      "void main() {\n"
                      "    q = charge;\n"
                      "    gl_Position = proj * view * model * vec4(inVertex, 1.0);\n"
                      "}\n");
    surface.setSource(gl::ShaderStage::Fragment,
                      "flat in float q;\n"
                      "void main() {\n"
                      "    color = vec4(q, float(gl_PrimitiveID), charge_range.y, 1.0);\n"
                      "}\n");
    const Image image = p.render("surface");
    const std::vector<float> charges = chargesOf(ply, 4135);
    const std::vector<std::uint32_t> faces = facesOf(ply, 4135);
    ASSERT_EQ(charges.size(), 4135u);
    ASSERT_EQ(faces.size(), 8272u * 3);
    const float highest = *std::max_element(charges.begin(), charges.end());
    int covered = 0, wrong = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const float* px = image.pixel(x, y);
            if (px[3] < 0.5f) continue;
            ++covered;
            const auto triangle = std::size_t(px[1]);
            ASSERT_LT(triangle, 8272u);
            const float want = charges[faces[3 * triangle + 2]];
            if (px[0] != want && ++wrong < 5)
                ADD_FAILURE() << "pixel " << x << ", " << y << " of triangle " << triangle
                              << ": charge " << px[0] << ", the file says " << want;
            EXPECT_EQ(px[2], highest);
        }
    EXPECT_EQ(wrong, 0);
    EXPECT_GT(covered, 200 * 160 / 10);
    // Only the arrays chosen are declared: without 'charge' the shader no longer compiles.
    surface.setAttributeChoice("hphob, iface");
    EXPECT_THROW(p.evaluate(), EvaluationError);
    EXPECT_NE(surface.error().find("charge"), std::string::npos) << surface.error();
    surface.setAttributeChoice("pressure");
    EXPECT_THROW(p.evaluate(), EvaluationError);
    EXPECT_NE(surface.error().find("the mesh has no vertex attribute 'pressure' (it has charge, "
                                   "hbond, hphob, iface)"),
              std::string::npos)
        << surface.error();
}

TEST(MeshAttributes, ArrayNamesTheHeaderUsesAreRenamedAndStillCompile) {
    // Arrays called as the header's own names, a GLSL keyword and a reserved word.
    const fs::path ply =
        fs::temp_directory_path() / ("gratin-names-" + std::to_string(::getpid()) + ".ply");
    std::ofstream(ply) << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                          "property float y\nproperty float z\nproperty float time\n"
                          "property float view\nproperty float class\nproperty float sample\n"
                          "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                          "0 0 0 1 2 3 4\n1 0 0 1 2 3 4\n0 1 0 1 2 3 4\n3 0 1 2\n";
    Pipeline p;
    p.setSize({16, 16});
    auto& node = p.add<nodes::GenericObjectNode>("mesh");
    node.setMeshFile(ply.string());
    EXPECT_NO_THROW(p.evaluate()) << node.error();
    std::vector<std::string> names;
    for (const auto& a : node.meshAttributes()) names.push_back(a.name);
    EXPECT_EQ(names, (std::vector<std::string>{"time_", "view_", "class_", "sample_"}));
    fs::remove(ply);
}
