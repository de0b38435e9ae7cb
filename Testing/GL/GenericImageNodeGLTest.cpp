#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "BuiltinRegistry.h"
#include "GlTestContext.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/generic/GenericImageNode.h"
#include "gratin/engine/gl/GpuTransfer.h"
#include "gratin/engine/io/ImageFile.h"
#include "gratin/engine/io/NodeFile.h"
#include "gratin/engine/io/PipelineFile.h"
#include "gratin/nodes/ImageLoaderNode.h"

using namespace gratin;
namespace fs = std::filesystem;

namespace {

const NodeRegistry& registry() {
    return gratin::testing::builtinRegistry();
}

/** An image node with the given ports and body, added to @p graph. */
GenericImageNode& addImageNode(Graph& graph, const std::string& name,
                               std::vector<std::string> inputs, std::vector<std::string> outputs,
                               const std::string& body) {
    auto node = registry().create(GenericImageNode::kTypeId, GenericImageNode::kVersion);
    auto& image = dynamic_cast<GenericImageNode&>(*node);
    image.setPortNames(std::move(inputs), std::move(outputs));
    image.setSource(gl::ShaderStage::Fragment, body);
    graph.addNode(std::move(node), name);
    return image;
}

Image readOutput(const Node& node, int port = 0) {
    EXPECT_NE(node.outputTexture(port), nullptr) << node.name();
    return gl::readbackImage(*node.outputTexture(port));
}

/** A w x h image whose pixel (x, y) is f(x, y). */
template <class F>
Image makeImage(int w, int h, F f) {
    Image image(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::array<float, 4> c = f(x, y);
            std::copy(c.begin(), c.end(), image.pixel(x, y));
        }
    return image;
}

class GenericImageNodeTest : public ::testing::Test {
protected:
    void SetUp() override {
        GRATIN_REQUIRE_CONTEXT();
        m_dir = fs::temp_directory_path() /
                ("gratin-gl-" + std::to_string(::getpid()) + "-" +
                 ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(m_dir);
    }
    void TearDown() override {
        if (!m_dir.empty()) fs::remove_all(m_dir);
        if (gratin::testing::sharedContext()) {
            EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
        }
    }
    fs::path m_dir;
};

}  // namespace

TEST_F(GenericImageNodeTest, Figure6MaxOfTwoKnownImages) {
    const Image a = makeImage(5, 3, [](int x, int y) {
        return std::array<float, 4>{0.1f * float(x), 2.5f, -1.f + float(y), 1.f};
    });
    const Image b = makeImage(5, 3, [](int x, int y) {
        return std::array<float, 4>{0.25f, 0.1f * float(y * 10), 0.f, 0.5f * float(x)};
    });
    writeExr((m_dir / "a.exr").string(), {{"", a}});
    writeExr((m_dir / "b.exr").string(), {{"", b}});
    // The Figure 6 example, with its two photos replaced by the known images.
    std::string text;
    {
        std::ifstream in(fs::path(GRATIN_EXAMPLES_DIR) / "pipelines" / "figure6-max.gratin");
        text.assign(std::istreambuf_iterator<char>(in), {});
    }
    auto graph = parsePipeline(text, registry(), (m_dir / "figure6.gratin").string());
    dynamic_cast<nodes::ImageLoaderNode&>(*graph->findNode("img1")).setFile("a.exr");
    dynamic_cast<nodes::ImageLoaderNode&>(*graph->findNode("img2")).setFile("b.exr");
    EXPECT_EQ(graph->evaluate().failed, 0);
    const Image result = readOutput(*graph->findNode("max"));
    ASSERT_EQ(result.width, 5);
    ASSERT_EQ(result.height, 3);
    // texture() at texel centres with linear filtering: exact up to the rasteriser's filter
    // weights (llvmpipe's are off by ~1 ulp).
    for (std::size_t i = 0; i < result.pixels.size(); ++i)
        EXPECT_NEAR(result.pixels[i], std::max(a.pixels[i], b.pixels[i]), 1e-5)
            << "component " << i;
}

TEST_F(GenericImageNodeTest, GeneratedPatternSamplesPixelCentresTopRowFirst) {
    Graph graph;
    graph.setDefaultOutputSize({8, 4});
    GenericImageNode& node = addImageNode(
        graph, "uv", {}, {"uv"}, "void main() { uv = vec4(texcoord, gl_FragCoord.xy); }\n");
    graph.evaluate();
    ASSERT_EQ(node.error(), "");
    const Image out = readOutput(node);
    ASSERT_EQ(out.width, 8);
    ASSERT_EQ(out.height, 4);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 8; ++x) {
            const float* p = out.pixel(x, y);
            EXPECT_FLOAT_EQ(p[0], (float(x) + 0.5f) / 8.f);
            // Image row 0 is the top: texcoord.y close to 1 there.
            EXPECT_FLOAT_EQ(p[1], 1.f - (float(y) + 0.5f) / 4.f);
            EXPECT_FLOAT_EQ(p[2], float(x) + 0.5f);
            EXPECT_FLOAT_EQ(p[3], float(3 - y) + 0.5f);
        }
}

TEST_F(GenericImageNodeTest, SeveralOutputsAreRenderTargetsOfOnePass) {
    Graph graph;
    graph.setDefaultOutputSize({4, 4});
    GenericImageNode& node =
        addImageNode(graph, "mrt", {}, {"first", "second", "third"},
                     "void main() { first = vec4(1, 0, 0, 1);\n"
                     "  second = vec4(0, 2, 0, 1); third = vec4(texcoord, 3, 1); }\n");
    graph.evaluate();
    ASSERT_EQ(node.error(), "");
    EXPECT_EQ(readOutput(node, 0).pixel(1, 1)[0], 1.f);
    EXPECT_EQ(readOutput(node, 1).pixel(2, 3)[1], 2.f);
    EXPECT_EQ(readOutput(node, 2).pixel(0, 0)[2], 3.f);
}

TEST_F(GenericImageNodeTest, OutputPrecisionSetsTheFormatMemoryAndWhatIsKept) {
    Graph graph;
    graph.setDefaultOutputSize({16, 8});
    // 1.0009765625 = 1 + 2^-10 is exact in a half float; 1 + 2^-12 is not.
    GenericImageNode& source =
        addImageNode(graph, "values", {}, {"o"},
                     "void main() { o = vec4(1.0009765625, 1.000244140625, -3, 0.5); }\n");
    GenericImageNode& reader = addImageNode(graph, "reader", {"src"}, {"o"},
                                            "void main() { o = texture(src, texcoord) * 2.0; }\n");
    graph.connect(graph.findNode("values")->id(), 0, graph.findNode("reader")->id(), 0);
    struct Case {
        const char* name;
        GLenum format;
        std::size_t bytes;  // of one 16x8 output
        std::array<float, 4> value;
    };
    const float exact = 1.0009765625f, fine = 1.000244140625f;
    for (const Case& c : {Case{"rgba32f", GL_RGBA32F, 16 * 8 * 16, {exact, fine, -3.f, 0.5f}},
                          Case{"rgba16f", GL_RGBA16F, 16 * 8 * 8, {exact, 1.f, -3.f, 0.5f}},
                          Case{"rg32f", GL_RG32F, 16 * 8 * 8, {exact, fine, 0.f, 1.f}},
                          Case{"r32f", GL_R32F, 16 * 8 * 4, {exact, 0.f, 0.f, 1.f}}}) {
        SCOPED_TRACE(c.name);
        source.setSetting("precision", c.name);
        EXPECT_EQ(graph.evaluate().failed, 0);
        ASSERT_EQ(source.error(), "");
        EXPECT_EQ(source.outputTexture(0)->internalFormat(), c.format);
        EXPECT_EQ(source.outputTexture(0)->bytes(), c.bytes);
        const Image out = readOutput(source);
        for (int i = 0; i < 4; ++i) EXPECT_EQ(out.pixel(3, 2)[i], c.value[std::size_t(i)]) << i;
        // Its reader samples what was kept, and its own outputs stay RGBA32F.
        EXPECT_EQ(readOutput(reader).pixel(3, 2)[0], 2.f * exact);
        EXPECT_EQ(reader.outputTexture(0)->internalFormat(), GLenum(GL_RGBA32F));
    }
    // Files say it only when it is not the default, and read it back.
    source.setSetting("precision", "rgba16f");
    const std::string text = serializePipeline(graph);
    EXPECT_EQ(text.find("precision=\"rgba32f\""), std::string::npos);
    EXPECT_NE(text.find("precision=\"rgba16f\""), std::string::npos);
    auto reread = parsePipeline(text, registry());
    EXPECT_EQ(dynamic_cast<GenericImageNode&>(*reread->findNode("values")).outputPrecision(),
              OutputPrecision::Rgba16f);
    EXPECT_EQ(dynamic_cast<GenericImageNode&>(*reread->findNode("reader")).outputPrecision(),
              OutputPrecision::Rgba32f);
    EXPECT_THROW(source.setSetting("precision", "rgb8"), Error);
}

TEST_F(GenericImageNodeTest, ANodeTypeInHalfFloatsKeepsAnInstanceSetBackToFullFloats) {
    // A node type saved from a node in half floats: its instances start in half floats.
    auto node = registry().create(GenericImageNode::kTypeId, GenericImageNode::kVersion);
    node->setSetting("precision", "rgba16f");
    NodeTypeInfo info;
    info.id = "user.half";
    info.version = 1;
    info.name = "Half";
    const std::string file = (m_dir / "half.gratin-node").string();
    saveNodeFile(*node, info, file);
    NodeRegistry types;
    types.add(loadNodeFile(file, registry()));
    Graph graph;
    graph.addNode(types.create("user.half", 1), "h");
    EXPECT_EQ(graph.findNode("h")->settings().at("precision").text(), "rgba16f");
    // Set back to the default, the file omits it, and it reads back as the default.
    graph.findNode("h")->setSetting("precision", "rgba32f");
    const std::string text = serializePipeline(graph);
    EXPECT_EQ(text.find("precision="), std::string::npos);
    EXPECT_EQ(parsePipeline(text, types)->findNode("h")->settings().at("precision").text(),
              "rgba32f");
}

TEST_F(GenericImageNodeTest, EveryParameterTypeReachesItsUniform) {
    Graph graph;
    graph.setDefaultOutputSize({1, 1});
    GenericImageNode& node =
        addImageNode(graph, "params", {}, {"a", "b", "c", "d"},
                     "void main() {\n"
                     "    a = vec4(f, float(i), on ? 1.0 : 0.0, float(choice));\n"
                     "    b = vec4(v3, float(iv.x + iv.y));\n"
                     "    c = tint;\n"
                     "    d = m * vec4(1.0, 2.0, 3.0, 1.0);\n"
                     "}\n");
    auto add = [&](const char* name, ParameterType type, const std::string& value) {
        Parameter p(name, type);
        if (type == ParameterType::Enum) p.setEnumItems({"x", "y", "z"});
        p.setValue(p.parse(value));
        node.addUserParameter(p);
    };
    add("f", ParameterType::Float, "0.75");
    add("i", ParameterType::Int, "-3");
    add("on", ParameterType::Bool, "true");
    add("choice", ParameterType::Enum, "z");
    add("v3", ParameterType::Vec3, "1 2 3");
    add("iv", ParameterType::IVec2, "4 5");
    add("tint", ParameterType::Color, "0.5 0.25 0.125 1");
    // Column-major: a translation by (10, 20, 30).
    add("m", ParameterType::Mat4, "1 0 0 0 0 1 0 0 0 0 1 0 10 20 30 1");
    graph.evaluate();
    ASSERT_EQ(node.error(), "");
    auto expectPixel = [&](int port, std::array<float, 4> expected) {
        const Image out = readOutput(node, port);
        for (int c = 0; c < 4; ++c)
            EXPECT_FLOAT_EQ(out.pixel(0, 0)[c], expected[std::size_t(c)]) << port << "." << c;
    };
    expectPixel(0, {0.75f, -3.f, 1.f, 2.f});
    expectPixel(1, {1.f, 2.f, 3.f, 9.f});
    expectPixel(2, {0.5f, 0.25f, 0.125f, 1.f});
    expectPixel(3, {11.f, 22.f, 33.f, 1.f});
    // A change of value re-runs the node with the new uniform.
    node.parameters().setValueFromText("f", "0.125");
    EXPECT_EQ(graph.evaluate().executed, 1);
    EXPECT_FLOAT_EQ(readOutput(node, 0).pixel(0, 0)[0], 0.125f);
}

TEST_F(GenericImageNodeTest, OutputSizeFollowsFirstInputDefaultOrOverride) {
    Graph graph;
    graph.setDefaultOutputSize({32, 16});
    GenericImageNode& source =
        addImageNode(graph, "source", {}, {"o"}, "void main() { o = vec4(1); }\n");
    GenericImageNode& copy = addImageNode(graph, "copy", {"unused", "src"}, {"o"},
                                          "void main() { o = texture(src, texcoord); }\n");
    GenericImageNode& fixed = addImageNode(graph, "fixed", {"src"}, {"o"},
                                           "void main() { o = texture(src, texcoord); }\n");
    source.setSizeOverride(Size{7, 5});
    graph.connect(source.id(), 0, copy.id(), 1);
    graph.connect(source.id(), 0, fixed.id(), 0);
    fixed.setSizeOverride(Size{3, 2});
    graph.evaluate();
    EXPECT_EQ(source.outputSize(), (Size{7, 5})) << "override";
    EXPECT_EQ(copy.outputSize(), (Size{7, 5})) << "first connected input";
    EXPECT_EQ(fixed.outputSize(), (Size{3, 2}));
    source.setSizeOverride(std::nullopt);
    graph.evaluate();
    EXPECT_EQ(source.outputSize(), (Size{32, 16})) << "pipeline default";
    EXPECT_EQ(copy.outputSize(), (Size{32, 16})) << "follows its input";
    EXPECT_EQ(readOutput(copy).pixel(31, 15)[0], 1.f);
}

TEST_F(GenericImageNodeTest, UnconnectedInputReadsOpaqueBlack) {
    Graph graph;
    graph.setDefaultOutputSize({2, 2});
    GenericImageNode& node = addImageNode(graph, "n", {"nothing"}, {"o"},
                                          "void main() { o = texture(nothing, texcoord); }\n");
    graph.evaluate();
    const Image out = readOutput(node);
    EXPECT_EQ(out.pixel(1, 1)[0], 0.f);
    EXPECT_EQ(out.pixel(1, 1)[3], 1.f);
}

TEST_F(GenericImageNodeTest, CompileErrorNamesTheUsersLineAndKeepsTheLastGoodProgram) {
    Graph graph;
    graph.setDefaultOutputSize({4, 4});
    GenericImageNode& node =
        addImageNode(graph, "edit", {}, {"o"}, "void main() {\n    o = vec4(0.25);\n}\n");
    GenericImageNode& after = addImageNode(graph, "after", {"src"}, {"o"},
                                           "void main() { o = 2.0 * texture(src, texcoord); }\n");
    GenericImageNode& other =
        addImageNode(graph, "other", {}, {"o"}, "void main() { o = vec4(3.0); }\n");
    graph.connect(node.id(), 0, after.id(), 0);
    graph.evaluate();
    ASSERT_TRUE(node.hasProgram());
    EXPECT_FLOAT_EQ(readOutput(after).pixel(0, 0)[0], 0.5f);

    node.setSource(gl::ShaderStage::Fragment,
                   "void main() {\n    float x = 1.0;\n    o = vec4(undefinedThing);\n}\n");
    const EvaluationStats stats = graph.evaluate();
    EXPECT_EQ(stats.executed, 2) << "the edited node and its downstream still run";
    EXPECT_EQ(stats.failed, 1);
    ASSERT_FALSE(node.shaderMessages().empty());
    bool foundLine3 = false;
    for (const auto& m : node.shaderMessages())
        if (m.isError && m.line == 3) foundLine3 = true;
    EXPECT_TRUE(foundLine3) << "the error is on line 3 of the user's code";
    EXPECT_NE(node.error().find("fragment shader line 3"), std::string::npos) << node.error();
    EXPECT_FLOAT_EQ(readOutput(node).pixel(0, 0)[0], 0.25f) << "last good program still draws";
    EXPECT_FLOAT_EQ(readOutput(after).pixel(0, 0)[0], 0.5f);
    EXPECT_EQ(other.error(), "");
    EXPECT_FLOAT_EQ(readOutput(other).pixel(0, 0)[0], 3.f);

    // Fixing the code clears the error.
    node.setSource(gl::ShaderStage::Fragment, "void main() {\n    o = vec4(0.5);\n}\n");
    EXPECT_EQ(graph.evaluate().failed, 0);
    EXPECT_EQ(node.error(), "");
    EXPECT_FLOAT_EQ(readOutput(after).pixel(0, 0)[0], 1.f);
}

TEST_F(GenericImageNodeTest, NodeThatNeverCompiledOutputsZeroAndReportsIt) {
    Graph graph;
    graph.setDefaultOutputSize({2, 2});
    GenericImageNode& node = addImageNode(graph, "broken", {}, {"o"}, "void main() { o = ; }\n");
    EXPECT_EQ(graph.evaluate().failed, 1);
    EXPECT_FALSE(node.hasProgram());
    EXPECT_NE(node.error().find("fragment shader line 1"), std::string::npos) << node.error();
    EXPECT_EQ(readOutput(node).pixel(0, 0)[3], 0.f);
}

TEST_F(GenericImageNodeTest, ChainAccumulatesThroughTextures) {
    Graph graph;
    graph.setDefaultOutputSize({16, 16});
    GenericImageNode* previous =
        &addImageNode(graph, "n0", {}, {"o"}, "void main() { o = vec4(0.0); }\n");
    for (int i = 1; i <= 10; ++i) {
        GenericImageNode& next =
            addImageNode(graph, "n" + std::to_string(i), {"src"}, {"o"},
                         "void main() { o = texture(src, texcoord) + vec4(0.5); }\n");
        graph.connect(previous->id(), 0, next.id(), 0);
        previous = &next;
    }
    EXPECT_EQ(graph.evaluate().executed, 11);
    EXPECT_FLOAT_EQ(readOutput(*previous).pixel(7, 9)[2], 5.f);
}

TEST_F(GenericImageNodeTest, MissingImageFileIsANodeErrorNotACrash) {
    Graph graph;
    auto loader = registry().create(nodes::ImageLoaderNode::kTypeId, 1);
    dynamic_cast<nodes::ImageLoaderNode&>(*loader).setFile((m_dir / "nope.png").string());
    const NodeId id = graph.addNode(std::move(loader), "photo");
    EXPECT_EQ(graph.evaluate().failed, 1);
    EXPECT_NE(graph.node(id).error().find("nope.png"), std::string::npos) << graph.node(id).error();
}

TEST_F(GenericImageNodeTest, TimeAndFrameUniformsFollowTheGraph) {
    Graph graph;
    graph.setDefaultOutputSize({2, 2});
    graph.setTimeline({0, 100, 20.0});
    GenericImageNode& clock = addImageNode(graph, "clock", {}, {"o"},
                                           "void main() { o = vec4(time, float(frame), 0, 1); }\n");
    GenericImageNode& still =
        addImageNode(graph, "still", {}, {"o"}, "void main() { o = vec4(1); }\n");
    graph.evaluate();
    EXPECT_TRUE(clock.readsTime());
    EXPECT_FALSE(still.readsTime()) << "its compiled code has no time uniform";
    graph.setFrame(30);
    EXPECT_EQ(graph.evaluate().executed, 1) << "only the node that reads the time";
    const Image out = readOutput(clock);
    EXPECT_FLOAT_EQ(out.pixel(0, 0)[0], 1.5f);
    EXPECT_FLOAT_EQ(out.pixel(0, 0)[1], 30.f);
}

TEST_F(GenericImageNodeTest, KeyframedParameterDrivesTheShader) {
    Graph graph;
    graph.setDefaultOutputSize({1, 1});
    GenericImageNode& node =
        addImageNode(graph, "anim", {}, {"o"}, "void main() { o = vec4(level); }\n");
    Parameter level("level", ParameterType::Float);
    Keyframe a, b;
    b.time = 4.0;
    b.value = 2.0;
    level.setCurve(0, Curve({a, b}));
    node.addUserParameter(level);
    graph.setFrame(50);  // 2 s at the default 25 fps
    graph.evaluate();
    EXPECT_FLOAT_EQ(readOutput(node).pixel(0, 0)[0], 1.f);
    graph.setFrame(75);
    EXPECT_EQ(graph.evaluate().executed, 1);
    EXPECT_FLOAT_EQ(readOutput(node).pixel(0, 0)[0], 1.5f);
}
