// The mesh kinds' optional stages: tessellation control and evaluation, and geometry. Each test
// predicts pixels from the grid's geometry and the camera, and checks the render against them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <numbers>

#include "BuiltinRegistry.h"
#include "GlTestContext.h"
#include "gratin/engine/core/Graph.h"
#include "gratin/engine/generic/GenericGridNode.h"
#include "gratin/engine/gl/GpuTransfer.h"
#include "gratin/engine/io/PipelineFile.h"
#include "gratin/nodes/GenericObjectNode.h"
#include "gratin/readers/MeshReader.h"

using namespace gratin;
using gl::ShaderStage;

namespace {

constexpr int kSize = 128;

// Each vertex in object space; the later stage projects.
const char* kPassThroughVertex =
    "out vec3 position;\n"
    "void main() { position = inVertex; }\n";
// One patch of 3 vertices in, the same 3 out, subdivided 'level' times (a parameter).
const char* kControl =
    "layout(vertices = 3) out;\n"
    "in vec3 position[];\n"
    "out vec3 controlPosition[];\n"
    "void main() {\n"
    "    controlPosition[gl_InvocationID] = position[gl_InvocationID];\n"
    "    gl_TessLevelOuter[0] = gl_TessLevelOuter[1] = gl_TessLevelOuter[2] = level;\n"
    "    gl_TessLevelInner[0] = level;\n"
    "}\n";
// The square [-1, 1]^2 onto the unit disk: each point keeps its direction and its distance
// becomes its max-norm. The corners move inwards to radius 1; only new vertices can round it.
const char* kSquareToDiskEvaluation =
    "layout(triangles, equal_spacing, ccw) in;\n"
    "in vec3 controlPosition[];\n"
    "out vec3 normalV;\n"
    "void main() {\n"
    "    vec3 p = gl_TessCoord.x * controlPosition[0] + gl_TessCoord.y * controlPosition[1] +\n"
    "             gl_TessCoord.z * controlPosition[2];\n"
    "    float r = length(p.xy);\n"
    "    if (r > 0.0) p.xy *= max(abs(p.x), abs(p.y)) / r;\n"
    "    normalV = vec3(0.0, 0.0, 1.0);\n"
    "    gl_Position = proj * view * model * vec4(p, 1.0);\n"
    "}\n";
const char* kNormalFragment =
    "in vec3 normalV;\n"
    "void main() { color = vec4(normalize(normalV) * 0.5 + 0.5, 1.0); }\n";

Camera lookingStraightDown() {
    Camera top;
    top.pitch = 1.5607964f;  // just under the pole
    top.yaw = 0.f;
    return top;
}

/** @brief The output pixel (column, row from the top) where @p world lands. */
glm::ivec2 pixelOf(const Camera& camera, glm::vec3 world) {
    const glm::vec4 clip = camera.projection(1.f) * camera.view() * glm::vec4(world, 1.f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {int(std::floor((ndc.x + 1.f) * 0.5f * kSize)),
            int(std::floor((1.f - ndc.y) * 0.5f * kSize))};
}

bool covered(const Image& image, glm::ivec2 p) {
    return image.pixel(p.x, p.y)[3] > 0.5f;
}

int coverage(const Image& image) {
    int n = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) n += covered(image, {x, y});
    return n;
}

class MeshStagesTest : public ::testing::Test {
protected:
    void SetUp() override { GRATIN_REQUIRE_CONTEXT(); }

    GenericGridNode& addGrid(Graph& graph, int resolution) {
        graph.setDefaultOutputSize({kSize, kSize});
        auto node = gratin::testing::builtinRegistry().create(GenericGridNode::kTypeId, 1);
        auto& grid = dynamic_cast<GenericGridNode&>(*node);
        grid.setResolution(resolution);
        grid.setCamera(lookingStraightDown());
        grid.addUserParameter(Parameter("level", ParameterType::Float).setDefault({1.0}));
        grid.setSource(ShaderStage::Fragment, kNormalFragment);
        graph.addNode(std::move(node), "grid");
        return grid;
    }
    static void tessellateIntoADisk(GenericGridNode& grid) {
        grid.setSource(ShaderStage::Vertex, kPassThroughVertex);
        grid.setSource(ShaderStage::TessControl, kControl);
        grid.setSource(ShaderStage::TessEvaluation, kSquareToDiskEvaluation);
    }
    static Image render(Graph& graph, GenericNode& node) {
        EXPECT_EQ(graph.evaluate().failed, 0) << node.error();
        EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
        return gl::readbackImage(*node.outputTexture(0));
    }
};

}  // namespace

TEST_F(MeshStagesTest, TessellationEvaluationRoundsTheGridIntoADiskThatItsCornersCannotMake) {
    Graph graph;
    GenericGridNode& grid = addGrid(graph, 1);  // two triangles
    const Camera camera = grid.camera();
    const Image plain = render(graph, grid);

    tessellateIntoADisk(grid);
    const Image corners = render(graph, grid);  // level 1: only the 4 corners, moved inwards
    grid.parameters().setValue("level", {32.0});
    const Image disk = render(graph, grid);

    // Seen from straight above, areas keep their ratios: the inner square (the corners moved to
    // radius 1) is half the grid, the disk pi / 4 of it.
    const double square = coverage(plain);
    EXPECT_GT(square, 0.5 * kSize * kSize) << "the grid fills most of the view";
    EXPECT_NEAR(coverage(corners) / square, 0.5, 0.02);
    EXPECT_NEAR(coverage(disk) / square, std::numbers::pi / 4.0, 0.02);

    const glm::ivec2 rim = pixelOf(camera, {0.93f, 0.f, 0.f});     // inside the disk only
    const glm::ivec2 corner = pixelOf(camera, {0.9f, 0.9f, 0.f});  // inside the square only
    const glm::ivec2 centre = pixelOf(camera, {0.f, 0.05f, 0.f});
    EXPECT_TRUE(covered(plain, rim) && covered(plain, corner) && covered(plain, centre));
    EXPECT_FALSE(covered(corners, rim));
    EXPECT_TRUE(covered(disk, rim));
    EXPECT_FALSE(covered(disk, corner));
    EXPECT_TRUE(covered(disk, centre));
    EXPECT_NEAR(disk.pixel(centre.x, centre.y)[2], 1.f, 1e-4) << "the normal the evaluation set";
}

namespace {

/** @brief Normal of the grid's triangle under (x, y) once lifted by @p height (makeGrid splits
 *         each quad along its (i, j)-(i + 1, j + 1) diagonal). */
template <class Height>
glm::vec3 faceNormalUnder(glm::vec2 p, int quadsPerSide, Height height) {
    const float step = 2.f / float(quadsPerSide);
    const glm::vec2 cell = glm::floor((p + 1.f) / step);
    const glm::vec2 lo = cell * step - 1.f;
    const glm::vec2 local = (p - lo) / step;
    auto lift = [&](glm::vec2 q) { return glm::vec3(q, height(q)); };
    const glm::vec3 a = lift(lo), c = lift(lo + step);
    const glm::vec3 b = local.y < local.x ? lift(lo + glm::vec2(step, 0.f)) : c;
    const glm::vec3 d = local.y < local.x ? c : lift(lo + glm::vec2(0.f, step));
    return glm::normalize(glm::cross(b - a, d - a));
}

float paraboloid(glm::vec2 q) {
    return 0.3f * glm::dot(q, q);
}

}  // namespace

TEST_F(MeshStagesTest, GeometryStageWithFaceNormalsShadesEveryTriangleFlat) {
    constexpr int kQuads = 2;  // 8 triangles
    Graph graph;
    GenericGridNode& grid = addGrid(graph, kQuads);
    grid.setSource(ShaderStage::Vertex,
                   "out vec3 position;\n"
                   "out vec3 normalV;\n"
                   "void main() {\n"
                   "    position = vec3(inVertex.xy, 0.3 * dot(inVertex.xy, inVertex.xy));\n"
                   "    normalV = normalize(vec3(-0.6 * inVertex.xy, 1.0));\n"
                   "    gl_Position = proj * view * model * vec4(position, 1.0);\n"
                   "}\n");
    const Image smooth = render(graph, grid);
    grid.setSource(
        ShaderStage::Geometry,
        "layout(triangles) in;\n"
        "layout(triangle_strip, max_vertices = 3) out;\n"
        "in vec3 position[];\n"
        "out vec3 normalV;\n"
        "void main() {\n"
        "    vec3 n = normalize(cross(position[1] - position[0], position[2] - position[0]));\n"
        "    for (int i = 0; i < 3; ++i) {\n"
        "        normalV = n;\n"
        "        gl_Position = gl_in[i].gl_Position;\n"
        "        EmitVertex();\n"
        "    }\n"
        "    EndPrimitive();\n"
        "}\n");
    const Image flat = render(graph, grid);

    // Every covered pixel shows the normal of one of the 8 faces, and the smooth render mostly
    // does not.
    std::vector<glm::vec3> faceColours;
    for (float y : {-0.75f, -0.25f, 0.25f, 0.75f})
        for (float x : {-0.75f, -0.25f, 0.25f, 0.75f})
            faceColours.push_back(faceNormalUnder({x, y}, kQuads, paraboloid) * 0.5f + 0.5f);
    auto isAFaceColour = [&](const float* c) {
        return std::any_of(faceColours.begin(), faceColours.end(), [&](glm::vec3 f) {
            return glm::length(glm::vec3(c[0], c[1], c[2]) - f) < 1e-4f;
        });
    };
    int flatPixels = 0, flatFaces = 0, smoothPixels = 0, smoothFaces = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            if (covered(flat, {x, y})) ++flatPixels, flatFaces += isAFaceColour(flat.pixel(x, y));
            if (covered(smooth, {x, y}))
                ++smoothPixels, smoothFaces += isAFaceColour(smooth.pixel(x, y));
        }
    EXPECT_EQ(flatPixels, smoothPixels) << "the geometry stage moved nothing";
    EXPECT_EQ(flatFaces, flatPixels);
    EXPECT_LT(smoothFaces, smoothPixels / 10);

    const glm::vec2 p(0.6f, 0.3f);  // on the face (0,0,0), (1,0,0.3), (1,1,0.6): z = 0.3x + 0.3y
    const glm::ivec2 at = pixelOf(grid.camera(), {p, 0.3f * p.x + 0.3f * p.y});
    const glm::vec3 expected = glm::normalize(glm::vec3(-0.3f, -0.3f, 1.f)) * 0.5f + 0.5f;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(flat.pixel(at.x, at.y)[c], expected[c], 1e-4) << c;
}

TEST_F(MeshStagesTest, GeometryStageThatDropsOddTrianglesLeavesHalfTheGrid) {
    Graph graph;
    GenericGridNode& grid = addGrid(graph, 1);
    grid.setSource(ShaderStage::Vertex,
                   "out vec3 normalV;\n"
                   "void main() { normalV = inNormal; gl_Position = proj * view * model * "
                   "vec4(inVertex, 1.0); }\n");
    const Image whole = render(graph, grid);
    grid.setSource(ShaderStage::Geometry,
                   "layout(triangles) in;\n"
                   "layout(triangle_strip, max_vertices = 3) out;\n"
                   "in vec3 normalV[];\n"
                   "out vec3 normal;\n"
                   "void main() {\n"
                   "    if (gl_PrimitiveIDIn % 2 == 1) return;\n"
                   "    for (int i = 0; i < 3; ++i) {\n"
                   "        normal = normalV[i];\n"
                   "        gl_Position = gl_in[i].gl_Position;\n"
                   "        EmitVertex();\n"
                   "    }\n"
                   "}\n");
    grid.setSource(ShaderStage::Fragment,
                   "in vec3 normal;\nvoid main() { color = vec4(normal, 1.0); }\n");
    const Image half = render(graph, grid);
    EXPECT_NEAR(double(coverage(half)) / coverage(whole), 0.5, 0.02);
    // Triangle 0 is (-1,-1), (1,-1), (1,1): the half below the diagonal y = x.
    const Camera& camera = grid.camera();
    EXPECT_TRUE(covered(half, pixelOf(camera, {0.5f, -0.5f, 0.f})));
    EXPECT_FALSE(covered(half, pixelOf(camera, {-0.5f, 0.5f, 0.f})));
    EXPECT_TRUE(covered(whole, pixelOf(camera, {-0.5f, 0.5f, 0.f})));
}

TEST_F(MeshStagesTest, CompileErrorsInTheOptionalStagesNameTheUsersLine) {
    Graph graph;
    GenericGridNode& grid = addGrid(graph, 1);
    tessellateIntoADisk(grid);
    grid.setSource(ShaderStage::Geometry,
                   "layout(triangles) in;\n"
                   "layout(triangle_strip, max_vertices = 3) out;\n"
                   "in vec3 normalV[];\n"
                   "out vec3 normal;\n"
                   "void main() {\n"
                   "    for (int i = 0; i < 3; ++i) { normal = normalV[i]; gl_Position = "
                   "gl_in[i].gl_Position; EmitVertex(); }\n"
                   "}\n");
    grid.setSource(ShaderStage::Fragment,
                   "in vec3 normal;\nvoid main() { color = vec4(normal, 1.0); }\n");
    const Image good = render(graph, grid);
    ASSERT_GT(coverage(good), 0);

    for (ShaderStage stage :
         {ShaderStage::TessControl, ShaderStage::TessEvaluation, ShaderStage::Geometry}) {
        const std::string working = grid.source(stage);
        // The mistake is on the user's line 4, after the stage's layout lines.
        std::string broken = working;
        std::size_t line3 = 0;
        for (int i = 0; i < 3; ++i) line3 = broken.find('\n', line3) + 1;
        broken.insert(line3, "float broken = undefinedThing;\n");
        grid.setSource(stage, broken);
        EXPECT_EQ(graph.evaluate().failed, 1) << gl::toString(stage);
        const std::string expected = std::string(gl::toString(stage)) + " shader line 4: ";
        EXPECT_NE(grid.error().find(expected), std::string::npos) << grid.error();
        EXPECT_NE(grid.error().find("showing the last program that compiled"), std::string::npos);
        // The last good program (with tessellation) still draws, as patches.
        EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
        EXPECT_EQ(coverage(gl::readbackImage(*grid.outputTexture(0))), coverage(good));
        grid.setSource(stage, working);
    }
    EXPECT_EQ(coverage(render(graph, grid)), coverage(good));
}

TEST_F(MeshStagesTest, LastGoodProgramKeepsItsOwnPrimitiveWhenNewTessellationFails) {
    Graph graph;
    GenericGridNode& grid = addGrid(graph, 1);
    const Image plain = render(graph, grid);  // triangles
    tessellateIntoADisk(grid);
    grid.setSource(ShaderStage::TessEvaluation,
                   "layout(triangles) in;\nvoid main() { nothing; }\n");
    EXPECT_EQ(graph.evaluate().failed, 1);
    EXPECT_NE(grid.error().find("tess-evaluation shader line 2: "), std::string::npos)
        << grid.error();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR))
        << "triangles drawn with the old program, not patches";
    EXPECT_EQ(coverage(gl::readbackImage(*grid.outputTexture(0))), coverage(plain));
}

TEST_F(MeshStagesTest, TessControlWithoutEvaluationIsAShaderErrorAndTheOldProgramDraws) {
    Graph graph;
    GenericGridNode& grid = addGrid(graph, 1);
    const Image plain = render(graph, grid);
    grid.setSource(ShaderStage::Vertex, kPassThroughVertex);
    grid.setSource(ShaderStage::TessControl, kControl);
    EXPECT_EQ(graph.evaluate().failed, 1);
    EXPECT_NE(grid.error().find(
                  "tess-control shader: a tess-control shader needs a tess-evaluation shader"),
              std::string::npos)
        << grid.error();
    EXPECT_NE(grid.error().find("showing the last program that compiled"), std::string::npos);
    EXPECT_EQ(coverage(gl::readbackImage(*grid.outputTexture(0))), coverage(plain));
}

TEST_F(MeshStagesTest, OptionalStagesAreSavedOnlyWhenPresentAndRoundTrip) {
    Graph graph;
    GenericGridNode& grid = addGrid(graph, 1);
    const std::string plain = serializePipeline(graph);
    for (const char* stage : {"tess-control", "tess-evaluation", "geometry"})
        EXPECT_EQ(plain.find(std::string("stage=\"") + stage + "\""), std::string::npos) << stage;

    tessellateIntoADisk(grid);
    grid.setSource(ShaderStage::Geometry, "// a geometry stage\n");
    const std::string text = serializePipeline(graph);
    const std::size_t vertex = text.find("stage=\"vertex\""),
                      control = text.find("stage=\"tess-control\""),
                      evaluation = text.find("stage=\"tess-evaluation\""),
                      geometry = text.find("stage=\"geometry\""),
                      fragment = text.find("stage=\"fragment\"");
    ASSERT_NE(geometry, std::string::npos);
    EXPECT_TRUE(vertex < control && control < evaluation && evaluation < geometry &&
                geometry < fragment)
        << "stages in pipeline order";
    auto reloaded = parsePipeline(text, gratin::testing::builtinRegistry());
    EXPECT_EQ(serializePipeline(*reloaded), text);
    auto& back = dynamic_cast<GenericGridNode&>(*reloaded->findNode("grid"));
    EXPECT_EQ(back.source(ShaderStage::TessEvaluation), kSquareToDiskEvaluation);
    EXPECT_EQ(back.source(ShaderStage::TessControl), kControl);

    grid.setSource(ShaderStage::TessControl, "");
    grid.setSource(ShaderStage::TessEvaluation, "  \n");
    grid.setSource(ShaderStage::Geometry, "");
    std::string removed = serializePipeline(graph);
    EXPECT_EQ(removed.find("stage=\"tess"), std::string::npos);
    EXPECT_EQ(removed.find("stage=\"geometry\""), std::string::npos);
}

TEST_F(MeshStagesTest, ObjectNodeDrawnAsPatchesOfItsTrianglesGivesTheSamePicture) {
    Graph graph;
    graph.setDefaultOutputSize({kSize, kSize});
    auto node = gratin::testing::builtinRegistry().create(nodes::GenericObjectNode::kTypeId, 1);
    auto& object = dynamic_cast<nodes::GenericObjectNode&>(*node);
    object.setMeshFile(std::string(GRATIN_TEST_DATA_DIR) + "/Angel_decimated.vtp");
    object.setSource(ShaderStage::Fragment, kNormalFragment);
    graph.addNode(std::move(node), "angel");
    object.setSource(ShaderStage::Vertex,
                     "out vec3 normalV;\n"
                     "void main() { normalV = normalMatrix * inNormal; gl_Position = proj * view * "
                     "model * vec4(inVertex, 1.0); }\n");
    const Image triangles = render(graph, object);
    // Independently of the patches: at the pixel of the vertex nearest the eye (nothing of the
    // fine scan lies in front of it), the colour is that vertex's normal in view space.
    const MeshData angel =
        readers::readMesh(std::string(GRATIN_TEST_DATA_DIR) + "/Angel_decimated.vtp");
    const Camera camera = object.camera();
    const glm::vec3 eye = camera.eye();
    std::size_t nearest = 0;
    for (std::size_t i = 1; i < angel.positions.size(); ++i)
        if (glm::distance(angel.positions[i], eye) < glm::distance(angel.positions[nearest], eye))
            nearest = i;
    const glm::ivec2 at = pixelOf(camera, angel.positions[nearest]);
    ASSERT_TRUE(covered(triangles, at));
    const float* shown = triangles.pixel(at.x, at.y);
    const glm::vec3 normal = glm::normalize(glm::vec3(shown[0], shown[1], shown[2]) * 2.f - 1.f);
    EXPECT_GT(glm::dot(normal, glm::normalize(glm::mat3(camera.view()) * angel.normals[nearest])),
              0.95f);

    // Level 1 keeps each triangle as it is; the evaluation stage projects instead.
    object.setSource(ShaderStage::Vertex,
                     "out vec3 position;\nout vec3 normal;\n"
                     "void main() { position = inVertex; normal = inNormal; }\n");
    object.setSource(ShaderStage::TessControl,
                     "layout(vertices = 3) out;\n"
                     "in vec3 position[];\nin vec3 normal[];\n"
                     "out vec3 p[];\nout vec3 n[];\n"
                     "void main() {\n"
                     "    p[gl_InvocationID] = position[gl_InvocationID];\n"
                     "    n[gl_InvocationID] = normal[gl_InvocationID];\n"
                     "    gl_TessLevelOuter[0] = gl_TessLevelOuter[1] = gl_TessLevelOuter[2] = "
                     "gl_TessLevelInner[0] = 1.0;\n"
                     "}\n");
    object.setSource(
        ShaderStage::TessEvaluation,
        "layout(triangles) in;\n"
        "in vec3 p[];\nin vec3 n[];\n"
        "out vec3 normalV;\n"
        "void main() {\n"
        "    vec3 b = gl_TessCoord;\n"
        "    normalV = normalMatrix * (b.x * n[0] + b.y * n[1] + b.z * n[2]);\n"
        "    gl_Position = proj * view * model * vec4(b.x * p[0] + b.y * p[1] + b.z * p[2], 1.0);\n"
        "}\n");
    const Image patches = render(graph, object);
    EXPECT_GT(coverage(triangles), kSize * kSize / 10);
    EXPECT_EQ(coverage(patches), coverage(triangles));
    float worst = 0.f;
    for (std::size_t i = 0; i < patches.pixels.size(); ++i)
        worst = std::max(worst, std::abs(patches.pixels[i] - triangles.pixels[i]));
    EXPECT_LT(worst, 1e-3f) << "only the rounding of the evaluation's barycentric sums";
}
