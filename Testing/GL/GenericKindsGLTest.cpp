#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "BuiltinRegistry.h"
#include "GlTestContext.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Graph.h"
#include "gratin/engine/generic/GenericGridNode.h"
#include "gratin/engine/generic/GenericImageNode.h"
#include "gratin/engine/generic/GenericPingPongNode.h"
#include "gratin/engine/generic/GenericPyramidNode.h"
#include "gratin/engine/generic/GenericSplatNode.h"
#include "gratin/engine/gl/GpuTransfer.h"
#include "gratin/engine/io/ImageFile.h"
#include "gratin/engine/io/PipelineFile.h"
#include "gratin/nodes/GenericObjectNode.h"
#include "gratin/nodes/ImageLoaderNode.h"

using namespace gratin;
namespace fs = std::filesystem;

namespace {

class GenericKindsTest : public ::testing::Test {
protected:
    void SetUp() override {
        GRATIN_REQUIRE_CONTEXT();
        m_dir = fs::temp_directory_path() / ("gratin-kinds-" + std::to_string(::getpid()));
        fs::create_directories(m_dir);
    }
    void TearDown() override {
        if (!m_dir.empty()) fs::remove_all(m_dir);
    }
    NodeId addImage(Graph& graph, const Image& image) {
        const std::string file = (m_dir / "input.exr").string();
        writeExr(file, {{"", image}});
        auto node = gratin::testing::builtinRegistry().create(nodes::ImageLoaderNode::kTypeId, 1);
        dynamic_cast<nodes::ImageLoaderNode&>(*node).setFile(file);
        return graph.addNode(std::move(node), "input");
    }
    template <class Kind>
    Kind& addKind(Graph& graph, std::vector<std::string> outputs, const std::string& body) {
        auto node = gratin::testing::builtinRegistry().create(Kind::kTypeId, 1);
        auto& kind = dynamic_cast<Kind&>(*node);
        kind.setPortNames({"img"}, std::move(outputs));
        kind.setSource(gl::ShaderStage::Fragment, body);
        graph.addNode(std::move(node), "kind");
        return kind;
    }
    fs::path m_dir;
};

Image noise(int w, int h) {
    Image image(w, h);
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        image.pixels[i] = float((i * 2654435761u) % 1009) / 1009.f * 4.f - 2.f;
    return image;
}

}  // namespace

TEST_F(GenericKindsTest, Figure9MinMaxPyramidEndsOnTheTrueMinAndMax) {
    const Image image = noise(32, 16);
    Graph graph;
    const NodeId input = addImage(graph, image);
    auto& pyramid = addKind<GenericPyramidNode>(
        graph, {"minColor", "maxColor"},
        "void main() {\n"
        "    if (isFinest) {\n"
        "        minColor = maxColor = texelFetch(img, ivec2(gl_FragCoord.xy), 0);\n"
        "        return;\n"
        "    }\n"
        "    ivec2 p = 2 * ivec2(gl_FragCoord.xy);\n"
        "    ivec2 last = textureSize(prevLevel0, 0) - 1;\n"
        "    vec4 a = vec4(1e30), b = vec4(-1e30);\n"
        "    for (int j = 0; j < 2; ++j)\n"
        "        for (int i = 0; i < 2; ++i) {\n"
        "            a = min(a, texelFetch(prevLevel0, min(p + ivec2(i, j), last), 0));\n"
        "            b = max(b, texelFetch(prevLevel1, min(p + ivec2(i, j), last), 0));\n"
        "        }\n"
        "    minColor = a;\n"
        "    maxColor = b;\n"
        "}\n");
    graph.connect(input, 0, pyramid.id(), 0);
    ASSERT_EQ(graph.evaluate().failed, 0) << pyramid.error();
    const int coarsest = GenericPyramidNode::levelCount({32, 16}) - 1;
    EXPECT_EQ(coarsest, 5);
    const Image lo = gl::readbackImage(*pyramid.outputTexture(0), coarsest);
    const Image hi = gl::readbackImage(*pyramid.outputTexture(1), coarsest);
    ASSERT_EQ(lo.width, 1);
    for (int c = 0; c < 4; ++c) {
        float expectedMin = 1e30f, expectedMax = -1e30f;
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 32; ++x) {
                expectedMin = std::min(expectedMin, image.pixel(x, y)[c]);
                expectedMax = std::max(expectedMax, image.pixel(x, y)[c]);
            }
        EXPECT_EQ(lo.pixel(0, 0)[c], expectedMin) << c;
        EXPECT_EQ(hi.pixel(0, 0)[c], expectedMax) << c;
    }
}

TEST_F(GenericKindsTest, DefaultPyramidIsAMeanPyramidAndLevelsRunInTheChosenOrder) {
    Image image(8, 8);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) image.pixel(x, y)[0] = float(x + 8 * y);
    Graph graph;
    const NodeId input = addImage(graph, image);
    auto node = gratin::testing::builtinRegistry().create(GenericPyramidNode::kTypeId, 1);
    auto& mean = dynamic_cast<GenericPyramidNode&>(*node);
    graph.addNode(std::move(node), "mean");
    graph.connect(input, 0, mean.id(), 0);
    ASSERT_EQ(graph.evaluate().failed, 0) << mean.error();
    EXPECT_FLOAT_EQ(gl::readbackImage(*mean.outputTexture(0), 3).pixel(0, 0)[0], 31.5f)
        << "the mean of 0..63";

    // Coarse to fine: each level counts one more than the coarser one computed before it.
    auto& counter = addKind<GenericPyramidNode>(
        graph, {"count"},
        "void main() {\n"
        "    float before = isCoarsest ? -1.0 : texelFetch(prevLevel0, ivec2(gl_FragCoord.xy) / 2, "
        "0).r;\n"
        "    count = vec4(before + 1.0, float(numLevel), float(nbLevels), 1.0);\n"
        "}\n");
    counter.setOrder(GenericPyramidNode::Order::CoarseToFine);
    graph.connect(input, 0, counter.id(), 0);
    ASSERT_EQ(graph.evaluate().failed, 0) << counter.error();
    const Image level0 = gl::readbackImage(*counter.outputTexture(0), 0);
    const float* finest = level0.pixel(5, 2);
    EXPECT_EQ(finest[0], 3.f) << "three coarser levels came first";
    EXPECT_EQ(finest[1], 0.f);
    EXPECT_EQ(finest[2], 4.f);
}

TEST_F(GenericKindsTest, PingPongPassesEqualACpuReference) {
    const Image image = noise(19, 7);
    Graph graph;
    const NodeId input = addImage(graph, image);
    auto& node = addKind<GenericPingPongNode>(
        graph, {"result"},
        "void main() {\n"
        "    ivec2 p = ivec2(gl_FragCoord.xy);\n"
        "    if (numPass == 0) { result = texelFetch(img, p, 0); return; }\n"
        "    int last = textureSize(pingpong0, 0).x - 1;\n"
        "    result = 0.25 * texelFetch(pingpong0, ivec2(max(p.x - 1, 0), p.y), 0) + 0.5 * "
        "texelFetch(pingpong0, p, 0) +\n"
        "             0.25 * texelFetch(pingpong0, ivec2(min(p.x + 1, last), p.y), 0);\n"
        "}\n");
    graph.connect(input, 0, node.id(), 0);
    for (int passes : {1, 2, 7}) {
        node.setPasses(passes);
        ASSERT_EQ(graph.evaluate().failed, 0) << node.error();
        Image cpu = image;
        for (int pass = 1; pass < passes; ++pass) {
            const Image previous = cpu;
            for (int y = 0; y < cpu.height; ++y)
                for (int x = 0; x < cpu.width; ++x)
                    for (int c = 0; c < 4; ++c)
                        cpu.pixel(x, y)[c] =
                            0.25f * previous.pixel(std::max(x - 1, 0), y)[c] +
                            0.5f * previous.pixel(x, y)[c] +
                            0.25f * previous.pixel(std::min(x + 1, cpu.width - 1), y)[c];
        }
        const Image gpu = gl::readbackImage(*node.outputTexture(0));
        double worst = 0;
        for (std::size_t i = 0; i < gpu.pixels.size(); ++i)
            worst = std::max(worst, double(std::abs(gpu.pixels[i] - cpu.pixels[i])));
        EXPECT_LT(worst, 1e-5) << passes << " passes";
    }
}

TEST_F(GenericKindsTest, EveryKindAllocatesItsOutputsInTheChosenPrecision) {
    for (const char* type :
         {GenericImageNode::kTypeId, GenericPingPongNode::kTypeId, GenericPyramidNode::kTypeId,
          GenericGridNode::kTypeId, GenericSplatNode::kTypeId}) {
        SCOPED_TRACE(type);
        Graph graph;
        graph.setDefaultOutputSize({32, 16});
        auto created = gratin::testing::builtinRegistry().create(type, 1);
        Node& node = *created;
        graph.addNode(std::move(created), "kind");
        for (const auto& [name, format] : {std::pair{"rgba16f", GL_RGBA16F}, {"r32f", GL_R32F}}) {
            node.setSetting("precision", name);
            EXPECT_EQ(graph.evaluate().failed, 0) << node.error();
            for (int port = 0; port < node.outputCount(); ++port) {
                ASSERT_NE(node.outputTexture(port), nullptr);
                EXPECT_EQ(node.outputTexture(port)->internalFormat(), GLenum(format)) << name;
            }
        }
    }
}

TEST_F(GenericKindsTest, KindSettingsRoundTripAndBadValuesNameTheLine) {
    Graph graph;
    auto& pingpong = addKind<GenericPingPongNode>(graph, {"result"},
                                                  "void main() { result = vec4(numPass); }\n");
    pingpong.setPasses(42);
    auto node = gratin::testing::builtinRegistry().create(GenericPyramidNode::kTypeId, 1);
    dynamic_cast<GenericPyramidNode&>(*node).setOrder(GenericPyramidNode::Order::CoarseToFine);
    graph.addNode(std::move(node), "pyramid");
    const std::string text = serializePipeline(graph);
    EXPECT_NE(text.find("passes=\"42\""), std::string::npos);
    EXPECT_NE(text.find("order=\"coarse-to-fine\""), std::string::npos);
    auto reloaded = parsePipeline(text, gratin::testing::builtinRegistry());
    EXPECT_EQ(serializePipeline(*reloaded), text);
    EXPECT_EQ(dynamic_cast<GenericPingPongNode&>(*reloaded->findNode("kind")).passes(), 42);
    std::string bad = text;
    bad.replace(bad.find("passes=\"42\""), 11, "passes=\"0\"");
    try {
        parsePipeline(bad, gratin::testing::builtinRegistry(), "kinds.gratin");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("kinds.gratin:"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(
                      "attribute 'passes' must be an integer from 1 to 10000, got '0'"),
                  std::string::npos)
            << e.what();
    }
}

TEST_F(GenericKindsTest, GridSeenFromAboveShowsItsNormalsAndTheClearColourAround) {
    Graph graph;
    graph.setDefaultOutputSize({33, 33});
    auto node = gratin::testing::builtinRegistry().create(GenericGridNode::kTypeId, 1);
    auto& grid = dynamic_cast<GenericGridNode&>(*node);
    graph.addNode(std::move(node), "grid");
    Camera top;
    top.pitch = 1.5607964f;  // straight down
    top.yaw = 0.f;
    grid.setCamera(top);
    grid.setResolution(8);
    ASSERT_EQ(graph.evaluate().failed, 0) << grid.error();
    Image out = gl::readbackImage(*grid.outputTexture(0));
    EXPECT_NEAR(out.pixel(16, 16)[0], 0.5f, 1e-3) << "flat: the normal faces the camera";
    EXPECT_NEAR(out.pixel(16, 16)[2], 1.0f, 1e-3);
    EXPECT_EQ(out.pixel(0, 0)[3], 0.f) << "the corners are outside the grid: clear colour";

    // A paraboloid z = x^2 + y^2: normals lean outwards, so left and right differ.
    grid.setSource(gl::ShaderStage::Vertex,
                   "out vec3 normalV;\nout vec2 uv;\n"
                   "void main() {\n"
                   "    vec3 p = vec3(inVertex.xy, dot(inVertex.xy, inVertex.xy) * 0.3);\n"
                   "    normalV = normalize(vec3(-0.6 * inVertex.xy, 1.0));  // world space\n"
                   "    uv = inTexcoord;\n"
                   "    gl_Position = proj * view * model * vec4(p, 1.0);\n"
                   "}\n");
    ASSERT_EQ(graph.evaluate().failed, 0) << grid.error();
    out = gl::readbackImage(*grid.outputTexture(0));
    const float left = out.pixel(9, 16)[0] + out.pixel(9, 16)[1];
    const float right = out.pixel(23, 16)[0] + out.pixel(23, 16)[1];
    EXPECT_GT(std::abs(left - right), 0.1f) << "the normals tilt opposite ways on both sides";
}

TEST_F(GenericKindsTest, AMeshNodeKnowsWhenItDrewNothing) {
    Graph graph;
    graph.setDefaultOutputSize({33, 33});
    auto node = gratin::testing::builtinRegistry().create(GenericGridNode::kTypeId, 1);
    auto& grid = dynamic_cast<GenericGridNode&>(*node);
    graph.addNode(std::move(node), "grid");
    EXPECT_FALSE(grid.drewNothing()) << "not drawn yet";
    ASSERT_EQ(graph.evaluate().failed, 0) << grid.error();
    EXPECT_FALSE(grid.drewNothing()) << "the default camera sees the grid";
    // Looking at a point far from the grid: nothing covers a pixel.
    Camera away = grid.camera();
    away.target = glm::vec3(100.f, 0.f, 0.f);
    away.yaw = 3.14159265f;  // looking along +x: the grid is behind the camera
    away.pitch = 0.f;
    grid.setCamera(away);
    ASSERT_EQ(graph.evaluate().failed, 0) << grid.error();
    EXPECT_TRUE(grid.drewNothing());
    const Image out = gl::readbackImage(*grid.outputTexture(0));
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) ASSERT_EQ(out.pixel(x, y)[3], 0.f);
    grid.setCamera(Camera{});
    ASSERT_EQ(graph.evaluate().failed, 0) << grid.error();
    EXPECT_FALSE(grid.drewNothing());
}

TEST(Camera, TextRoundTripAndTrackballMoves) {
    Camera c;
    c.target = {1.f, -2.f, 0.5f};
    c.fit({-1.f, -1.f, -1.f}, {1.f, 1.f, 1.f});
    EXPECT_EQ(c.target, glm::vec3(0.f));
    EXPECT_NEAR(glm::length(c.eye()), c.distance, 1e-5f);
    const Camera back = *Camera::parse(c.format());
    EXPECT_EQ(back, c);
    c.orbit(0.f, 10.f);
    EXPECT_LT(c.pitch, 1.571f) << "never over the pole";
    const float d = c.distance;
    c.zoom(0.5f);
    EXPECT_FLOAT_EQ(c.distance, 0.5f * d);
    EXPECT_FALSE(Camera::parse("1 2 3"));
    EXPECT_FALSE(Camera::parse("0 0 0 -1 0 0 45")) << "negative distance";
}

TEST_F(GenericKindsTest, ObjectNodeFramesAndDrawsAMeshFile) {
    Graph graph;
    graph.setDefaultOutputSize({64, 64});
    auto node = gratin::testing::builtinRegistry().create(nodes::GenericObjectNode::kTypeId, 1);
    auto& object = dynamic_cast<nodes::GenericObjectNode&>(*node);
    object.setMeshFile(std::string(GRATIN_TEST_DATA_DIR) + "/Angel_decimated.vtp");
    graph.addNode(std::move(node), "angel");
    ASSERT_EQ(graph.evaluate().failed, 0) << object.error();
    EXPECT_EQ(object.triangleCount(), 35804u);
    EXPECT_GT(object.camera().distance, 300.f) << "framed on the statue (about 400 units tall)";
    // What it holds, for gratin info and the workbench (and the log when it was read).
    EXPECT_NE(object.summary().find("35804 triangles, bounds ("), std::string::npos)
        << object.summary();
    const Image out = gl::readbackImage(*object.outputTexture(0));
    int covered = 0, top = 64, bottom = -1, left = 64, right = -1;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            if (out.pixel(x, y)[3] > 0.5f) {
                ++covered;
                top = std::min(top, y), bottom = std::max(bottom, y);
                left = std::min(left, x), right = std::max(right, x);
            }
    EXPECT_GT(covered, 64 * 64 / 10) << "the statue fills part of the view";
    EXPECT_LT(covered, 64 * 64 * 9 / 10) << "and the background the rest";
    // Framed on its bounding sphere: the statue (taller than wide) spans most of the height,
    // its box centred in the view, and nothing is cut by the border.
    EXPECT_GT(bottom - top, 64 / 2) << top << " to " << bottom;
    EXPECT_NEAR((top + bottom) / 2.0, 31.5, 64 * 0.15);
    EXPECT_NEAR((left + right) / 2.0, 31.5, 64 * 0.15);
    EXPECT_GT(top, 0);
    EXPECT_LT(bottom, 63);
    // A missing mesh is a node error naming the file, not a crash.
    object.setMeshFile((m_dir / "nothing.ply").string());
    EXPECT_EQ(graph.evaluate().failed, 1);
    EXPECT_NE(object.error().find("nothing.ply"), std::string::npos) << object.error();
    EXPECT_EQ(object.summary(), "") << "no mesh read for the file named now";
}

TEST_F(GenericKindsTest, FramingAMeshDoesNotMakeTheObjectRunAgain) {
    // A pipeline built in code, as a script does: object -> shading. Framing the mesh at the
    // first run is part of that run; the next evaluation runs nothing, and an edit of the
    // shading runs the shading only.
    Graph graph;
    graph.setDefaultOutputSize({32, 32});
    auto node = gratin::testing::builtinRegistry().create(nodes::GenericObjectNode::kTypeId, 1);
    auto& object = dynamic_cast<nodes::GenericObjectNode&>(*node);
    object.setMeshFile(std::string(GRATIN_TEST_DATA_DIR) + "/tetrahedron.obj");
    const NodeId mesh = graph.addNode(std::move(node), "mesh");
    auto& shading = addKind<GenericImageNode>(
        graph, {"shaded"}, "void main() { shaded = texture(img, texcoord) * gain; }\n");
    Parameter gain("gain", ParameterType::Float);
    gain.setDefault({1.0});
    shading.addUserParameter(gain);
    graph.connect(mesh, 0, graph.findNode("kind")->id(), 0);
    const Camera before = object.camera();
    const EvaluationStats first = graph.evaluate();
    ASSERT_EQ(first.failed, 0) << object.error() << shading.error();
    EXPECT_EQ(first.executed, 2);
    EXPECT_NE(object.camera(), before) << "framed at its first run";
    EXPECT_FALSE(graph.isDirty(mesh)) << "framing left the object dirty";
    EXPECT_EQ(graph.evaluate().executed, 0);
    shading.parameters().setValue("gain", {0.5});
    EXPECT_EQ(graph.evaluate().executed, 1) << "the edit reaches the shading only";
}

TEST_F(GenericKindsTest, ACameraSetInCodeBeforeTheFirstRunIsNotFramedOver) {
    Graph graph;
    graph.setDefaultOutputSize({16, 16});
    auto node = gratin::testing::builtinRegistry().create(nodes::GenericObjectNode::kTypeId, 1);
    auto& object = dynamic_cast<nodes::GenericObjectNode&>(*node);
    Camera chosen;
    chosen.distance = 7.f;
    chosen.yaw = 1.2f;
    object.setCamera(chosen);  // before the node has a file, as before its first run
    object.setMeshFile(std::string(GRATIN_TEST_DATA_DIR) + "/tetrahedron.obj");
    graph.addNode(std::move(node), "mesh");
    ASSERT_EQ(graph.evaluate().failed, 0) << object.error();
    EXPECT_EQ(object.camera(), chosen);
    // Pointed at another mesh afterwards, the node frames that one.
    object.setMeshFile(std::string(GRATIN_TEST_DATA_DIR) + "/Angel_decimated.vtp");
    ASSERT_EQ(graph.evaluate().failed, 0) << object.error();
    EXPECT_GT(object.camera().distance, 300.f);
}

TEST_F(GenericKindsTest, ObjectNodeSummaryGivesCountsAndBounds) {
    Graph graph;
    graph.setDefaultOutputSize({16, 16});
    auto node = gratin::testing::builtinRegistry().create(nodes::GenericObjectNode::kTypeId, 1);
    auto& object = dynamic_cast<nodes::GenericObjectNode&>(*node);
    object.setMeshFile(std::string(GRATIN_TEST_DATA_DIR) + "/tetrahedron.obj");
    graph.addNode(std::move(node), "tetrahedron");
    EXPECT_EQ(object.summary(), "") << "nothing read before the first run";
    ASSERT_EQ(graph.evaluate().failed, 0) << object.error();
    const std::string s = object.summary();
    EXPECT_NE(s.find(" vertices, 4 triangles, bounds (-1, -1, -1) to (1, 1, 1)"), std::string::npos)
        << s;
}

TEST_F(GenericKindsTest, AnotherMeshIsFramedAndTheFilesCameraKeptForItsOwnMesh) {
    // The statue example keeps the camera saved with it; pointed at another mesh (as
    // `gratin render --set angel:mesh=...` does), the new mesh is framed.
    auto graph = loadPipeline(std::string(GRATIN_EXAMPLES_DIR) + "/pipelines/object.gratin",
                              gratin::testing::builtinRegistry());
    auto& object = dynamic_cast<nodes::GenericObjectNode&>(*graph->findNode("angel"));
    const Camera saved = object.camera();
    ASSERT_EQ(graph->evaluate().failed, 0) << object.error();
    EXPECT_EQ(object.camera().format(), saved.format()) << "the file's camera, not a new frame";
    object.setSetting("mesh", std::string(GRATIN_TEST_DATA_DIR) + "/tetrahedron.obj");
    ASSERT_EQ(graph->evaluate().failed, 0) << object.error();
    EXPECT_EQ(object.triangleCount(), 4u);
    EXPECT_LT(object.camera().distance, 20.f) << "framed on the tetrahedron (side 2.8)";
    const Image out = gl::readbackImage(*object.outputTexture(0));
    int covered = 0;
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) covered += out.pixel(x, y)[3] > 0.5f;
    EXPECT_GT(covered, out.width * out.height / 20) << "the tetrahedron is seen";
}

TEST_F(GenericKindsTest, Figure8SplatsMakeAJointHistogramWhoseCountsAddUp) {
    const Image image = noise(16, 8);
    Graph graph;
    const NodeId input = addImage(graph, image);
    auto node = gratin::testing::builtinRegistry().create(GenericSplatNode::kTypeId, 1);
    auto& splat = dynamic_cast<GenericSplatNode&>(*node);
    splat.setPortNames({"img1", "img2"}, {"counts"});
    splat.setSizeOverride(Size{32, 32});
    splat.setSource(gl::ShaderStage::Vertex,
                    "out vec4 c1;\nout vec4 c2;\n"
                    "void main() { c1 = texture(img1, inVertex); c2 = texture(img2, inVertex); "
                    "gl_Position = vec4(0, 0, 0, 1); }\n");
    splat.setSource(
        gl::ShaderStage::Geometry,
        "layout(points) in;\nlayout(points, max_vertices = 3) out;\nin vec4 c1[];\nin vec4 "
        "c2[];\nout vec4 colour;\n"
        "void main() {\n"
        "    for (int i = 0; i < 3; ++i) {\n"
        "        vec2 p = clamp(vec2(c1[0][i], c2[0][i]) * 0.25 + 0.5, 0.0, 1.0);\n"
        "        vec2 bin = min(floor(p * vec2(outputSize)), vec2(outputSize) - 1.0);\n"
        "        gl_Position = vec4(2.0 * (bin + 0.5) / vec2(outputSize) - 1.0, 0.0, 1.0);\n"
        "        gl_PointSize = 1.0;\n"
        "        colour = vec4(0.0);\n"
        "        colour[i] = 1.0;\n"
        "        EmitVertex();\n"
        "        EndPrimitive();\n"
        "    }\n"
        "}\n");
    splat.setSource(gl::ShaderStage::Fragment,
                    "in vec4 colour;\nvoid main() { counts = colour; }\n");
    graph.addNode(std::move(node), "histogram");
    graph.connect(input, 0, splat.id(), 0);
    graph.connect(input, 0, splat.id(), 1);  // an image against itself: all on the diagonal
    ASSERT_EQ(graph.evaluate().failed, 0) << splat.error();
    const Image counts = gl::readbackImage(*splat.outputTexture(0));
    double total[3] = {0, 0, 0};
    double offDiagonal = 0;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x)
            for (int c = 0; c < 3; ++c) {
                total[c] += counts.pixel(x, y)[c];
                if (x != 31 - y) offDiagonal += counts.pixel(x, y)[c];  // row 0 is the top
            }
    for (int c = 0; c < 3; ++c)
        EXPECT_EQ(total[c], 32.0 * 32.0) << "one count per splat, channel " << c;
    EXPECT_EQ(offDiagonal, 0.0);

    // Without blending the counts no longer add up: the test above can fail.
    RenderSettings overwrite = splat.renderSettings();
    overwrite.blend = Blend::None;
    splat.setRenderSettings(overwrite);
    graph.evaluate();
    const Image overwritten = gl::readbackImage(*splat.outputTexture(0));
    double sum = 0;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) sum += overwritten.pixel(x, y)[0];
    EXPECT_LT(sum, 32.0 * 32.0);
}

TEST_F(GenericKindsTest, RenderSettingsBlendOverTheClearColourAndRoundTrip) {
    Graph graph;
    graph.setDefaultOutputSize({4, 4});
    auto node = gratin::testing::builtinRegistry().create(GenericImageNode::kTypeId, 1);
    auto& image = dynamic_cast<GenericImageNode&>(*node);
    image.setPortNames({}, {"o"});
    image.setSource(gl::ShaderStage::Fragment, "void main() { o = vec4(0.5); }\n");
    graph.addNode(std::move(node), "n");
    RenderSettings settings;
    settings.clear = {0.25f, 0.f, 0.f, 0.f};
    settings.blend = Blend::Add;
    settings.filter = gl::Filter::Nearest;
    settings.wrap = gl::Wrap::Repeat;
    image.setRenderSettings(settings);
    ASSERT_EQ(graph.evaluate().failed, 0) << image.error();
    EXPECT_FLOAT_EQ(gl::readbackImage(*image.outputTexture(0)).pixel(1, 1)[0], 0.75f)
        << "0.25 cleared + 0.5 added";
    GLint wrap = 0;
    glGetTextureParameteriv(image.outputTexture(0)->id(), GL_TEXTURE_WRAP_S, &wrap);
    EXPECT_EQ(wrap, GL_REPEAT);
    const std::string text = serializePipeline(graph);
    EXPECT_NE(text.find("clear=\"0.25 0 0 0\" blend=\"add\" filter=\"nearest\" wrap=\"repeat\""),
              std::string::npos)
        << text;
    auto reloaded = parsePipeline(text, gratin::testing::builtinRegistry());
    EXPECT_EQ(dynamic_cast<GenericNode&>(*reloaded->findNode("n")).renderSettings(), settings);
    std::string bad = text;
    bad.replace(bad.find("blend=\"add\""), 11, "blend=\"mul\"");
    EXPECT_THROW(parsePipeline(bad, gratin::testing::builtinRegistry()), Error);
}
