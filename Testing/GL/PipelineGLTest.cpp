// The scripting API as a program uses it: a Pipeline that owns its context, built in code.
// Its own executable: every Pipeline makes (and leaves current) a context of its own.
#include <gtest/gtest.h>

#include <filesystem>

#include "gratin/Pipeline.h"
#include "gratin/engine/core/Log.h"
#include "gratin/engine/generic/GenericImageNode.h"
#include "gratin/engine/gl/GpuTransfer.h"
#include "gratin/engine/io/ImageFile.h"
#include "gratin/nodes/GenericObjectNode.h"
#include "gratin/nodes/ImageInputNode.h"

using namespace gratin;
namespace fs = std::filesystem;

namespace {

/** A tetrahedron, as a program would make one (no normals: the node computes them). */
MeshData tetrahedron() {
    MeshData mesh;
    mesh.positions = {{1, 1, 1}, {-1, -1, 1}, {-1, 1, -1}, {1, -1, -1}};
    mesh.indices = {0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2};
    return mesh;
}

Image gradient(int w, int h) {
    Image image(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float* p = image.pixel(x, y);
            p[0] = float(x) / float(w);
            p[1] = float(y) / float(h);
            p[2] = 0.25f;
            p[3] = 1.f;
        }
    return image;
}

/** A generic image node computing @p body from input "img" into output "shaded", with a
 *  float parameter "gain" (1 by default). */
GenericImageNode& addShading(Pipeline& p, const std::string& name, const std::string& body) {
    auto& shading = p.add<GenericImageNode>(name);
    shading.setPortNames({"img"}, {"shaded"});
    Parameter gain("gain", ParameterType::Float);
    gain.setDefault({1.0});
    shading.addUserParameter(gain);
    shading.setSource(gl::ShaderStage::Fragment, "void main() { shaded = " + body + "; }\n");
    return shading;
}

class PipelineTest : public ::testing::Test {
protected:
    void SetUp() override {
        m_dir = fs::temp_directory_path() / ("gratin-pipeline-" + std::to_string(::getpid()));
        fs::create_directories(m_dir);
    }
    void TearDown() override { fs::remove_all(m_dir); }
    fs::path m_dir;
};

TEST_F(PipelineTest, ACodeBuiltMeshPipelineRerunsOnlyWhatAnEditReaches) {
    Pipeline p;
    p.setSize({48, 48});
    p.addMesh("mesh", tetrahedron());
    addShading(p, "lambert",
               "vec4(vec3(max(dot(texture(img, texcoord).xyz * 2.0 - 1.0, "
               "normalize(vec3(0.3, 0.4, 1.0))), 0.0)) * gain, texture(img, texcoord).a)");
    p.connect("mesh", "lambert.img");
    const Image first = p.render("lambert");
    ASSERT_EQ(first.width, 48);
    int covered = 0;
    for (int i = 0; i < 48 * 48; ++i) covered += first.pixels[std::size_t(i) * 4 + 3] > 0.5f;
    EXPECT_GT(covered, 48 * 48 / 10) << "the framed tetrahedron covers part of the view";
    EXPECT_EQ(p.evaluate().executed, 0) << "nothing changed since the render";

    p.set("lambert.gain", "0.5");
    const EvaluationStats edit = p.evaluate();
    EXPECT_EQ(edit.executed, 1) << "the lighting edit re-runs the lighting pass only";
    const Image half = p.render("lambert");
    for (std::size_t i = 0; i < half.pixels.size(); i += 4)
        ASSERT_NEAR(half.pixels[i], first.pixels[i] * 0.5f, 1e-6f) << "pixel " << i / 4;
}

TEST_F(PipelineTest, AnImageFromMemoryGoesThroughAndComesBackTopRowFirst) {
    Pipeline p;
    const Image in = gradient(7, 5);
    p.addImage("photo", in);
    addShading(p, "tint", "texture(img, texcoord) * vec4(gain, 1.0, 1.0, 1.0)");
    p.connect("photo.image", "tint");
    p.set("tint.gain", "2");
    const Image out = p.render("tint", "shaded");
    ASSERT_EQ(out.width, 7);
    ASSERT_EQ(out.height, 5);
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 7; ++x) {
            EXPECT_FLOAT_EQ(out.pixel(x, y)[0], 2.f * in.pixel(x, y)[0]);
            EXPECT_FLOAT_EQ(out.pixel(x, y)[1], in.pixel(x, y)[1]);
        }
    // A new image of another size flows through at the next render.
    p.node<nodes::ImageInputNode>("photo").setImage(gradient(3, 2));
    EXPECT_EQ(p.render("tint").width, 3);
    EXPECT_THROW(p.node<nodes::ImageInputNode>("photo").setImage(Image()), Error);
}

TEST_F(PipelineTest, RenderedImagesComeBackTopRowFirst) {
    // Not a round trip (which a flip on both ways would pass): texcoord.y is 1 at the top.
    Pipeline p;
    p.setSize({3, 8});
    auto& height = p.add<GenericImageNode>("height");
    height.setPortNames({}, {"y"});
    height.setSource(gl::ShaderStage::Fragment, "void main() { y = vec4(texcoord.y); }\n");
    const Image out = p.render("height");
    EXPECT_NEAR(out.pixel(1, 0)[0], 15.f / 16.f, 1e-6f) << "row 0 is the top one";
    EXPECT_NEAR(out.pixel(1, 7)[0], 1.f / 16.f, 1e-6f);
}

TEST_F(PipelineTest, WithoutIntermediatesEachRenderHoldsOnlyTheNodeItReads) {
    // a -> b -> c; rendering c frees a and b; rendering a afterwards runs it again.
    Pipeline p;
    p.setSize({4, 4});
    p.setKeepIntermediates(false);
    const char* names[] = {"a", "b", "c"};
    for (int i = 0; i < 3; ++i) {
        auto& node = p.add<GenericImageNode>(names[i]);
        node.setPortNames(i == 0 ? std::vector<std::string>{} : std::vector<std::string>{"src"},
                          {"o"});
        node.setSource(gl::ShaderStage::Fragment,
                       i == 0 ? "void main() { o = vec4(0.25); }\n"
                              : "void main() { o = texture(src, texcoord) * 2.0; }\n");
        if (i > 0) p.connect(std::string(names[i - 1]) + ".o", std::string(names[i]) + ".src");
    }
    EXPECT_FLOAT_EQ(p.render("c").pixel(0, 0)[0], 1.f);
    EXPECT_EQ(p.graph().findNode("a")->outputTexture(0), nullptr);
    EXPECT_EQ(p.graph().findNode("b")->outputTexture(0), nullptr);
    EXPECT_FLOAT_EQ(p.render("a").pixel(0, 0)[0], 0.25f);
    EXPECT_EQ(p.graph().findNode("c")->outputTexture(0), nullptr);
    p.setKeepIntermediates(true);
    EXPECT_FLOAT_EQ(p.render("b").pixel(0, 0)[0], 0.5f);
    EXPECT_NE(p.graph().findNode("a")->outputTexture(0), nullptr);
}

TEST_F(PipelineTest, MistakesAreErrorsThatSayWhatAndWhere) {
    Pipeline p;
    p.addImage("photo", gradient(4, 4));
    addShading(p, "tint", "texture(img, texcoord) * gain");
    auto message = [](auto&& f) {
        try {
            f();
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message([&] {
                  p.connect("photo.colour", "tint.img");
              }).find("node 'photo' has no output 'colour' (its outputs: image)"),
              std::string::npos);
    EXPECT_NE(
        message([&] { p.connect("nobody.image", "tint.img"); }).find("no node named 'nobody'"),
        std::string::npos);
    EXPECT_NE(message([&] { p.set("tint.gian", "2"); }).find("gian"), std::string::npos);
    EXPECT_NE(message([&] {
                  p.add<nodes::GenericObjectNode>("tint");
              }).find("a node named 'tint' exists already"),
              std::string::npos);
    EXPECT_NE(message([&] {
                  p.node<nodes::GenericObjectNode>("photo");
              }).find("node 'photo' is a gratin.image.input node"),
              std::string::npos);
    EXPECT_NE(message([&] { p.addMesh("empty", MeshData()); }).find("needs vertices"),
              std::string::npos);
    EXPECT_EQ(p.graph().findNode("empty"), nullptr) << "a refused mesh leaves no node behind";

    // A shader that does not compile: evaluate() throws, naming the node and the line.
    p.connect("photo", "tint.img");
    p.node<GenericImageNode>("tint").setSource(gl::ShaderStage::Fragment,
                                               "void main() {\n  shaded = nonsense;\n}\n");
    try {
        p.evaluate();
        FAIL() << "a broken shader evaluated";
    } catch (const EvaluationError& e) {
        ASSERT_EQ(e.failures().size(), 1u);
        EXPECT_EQ(e.failures()[0].node, "tint");
        EXPECT_NE(e.failures()[0].message.find("nonsense"), std::string::npos)
            << e.failures()[0].message;
        EXPECT_NE(std::string(e.what()).find("node 'tint'"), std::string::npos) << e.what();
    }
}

TEST_F(PipelineTest, AFileLoadsRendersAndSavesWithTheSameResultAsBuiltInCode) {
    Pipeline loaded(std::string(GRATIN_EXAMPLES_DIR) + "/pipelines/pattern.gratin");
    const Image fromFile =
        loaded.render(loaded.graph().node(loaded.graph().sinks().front()).name());
    const fs::path copy = m_dir / "pattern-copy.gratin";
    loaded.save(copy.string());
    Pipeline again(copy.string());
    const Image reloaded = again.render(again.graph().node(again.graph().sinks().front()).name());
    ASSERT_EQ(reloaded.pixels.size(), fromFile.pixels.size());
    EXPECT_EQ(reloaded.pixels, fromFile.pixels);

    // Pixels handed in by code are not saved: the reloaded node says so.
    Pipeline built;
    built.addImage("photo", gradient(2, 2));
    built.save((m_dir / "input.gratin").string());
    Pipeline reopened((m_dir / "input.gratin").string());
    try {
        reopened.evaluate();
        FAIL() << "an image input without an image evaluated";
    } catch (const EvaluationError& e) {
        EXPECT_NE(std::string(e.what()).find("no image given"), std::string::npos) << e.what();
    }
}

TEST_F(PipelineTest, NodesInsideAGroupAreEditedInTheirOwnGraph) {
    Pipeline p(std::string(GRATIN_EXAMPLES_DIR) + "/pipelines/sharpen.gratin");
    const std::size_t outer = p.graph().nodeCount();
    EXPECT_NE(p.node("sharpen/unsharp").name(), "");
    // Across graphs is refused, naming why; nothing of the outer graph is touched.
    try {
        p.connect("photo", "sharpen/unsharp.image");
        FAIL() << "an edge from outside into a group connected";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("not in the same graph"), std::string::npos)
            << e.what();
    }
    // Inside the group: its own graph loses the node, the outer graph keeps all of its own.
    p.remove("sharpen/soften");
    EXPECT_EQ(p.graph().nodeCount(), outer);
    EXPECT_NE(p.graph().findNode("photo"), nullptr);
    EXPECT_THROW(p.node("sharpen/soften"), Error);
}

TEST_F(PipelineTest, AValueThatDoesNotFitLeavesTheKeyframes) {
    Pipeline p;
    p.addImage("photo", gradient(2, 2));
    auto& tint = addShading(p, "tint", "texture(img, texcoord) * gain");
    Keyframe a, b;
    a.time = 0.0;
    a.value = 0.0;
    b.time = 1.0;
    b.value = 2.0;
    tint.parameters().setCurve("gain", 0, Curve({a, b}));
    EXPECT_THROW(p.set("tint.gain", "lots"), Error);
    EXPECT_TRUE(tint.parameters().at("gain").isAnimated()) << "the curve survives a bad value";
    p.set("tint.gain", "3");
    EXPECT_FALSE(tint.parameters().at("gain").isAnimated()) << "a constant replaces it";
    EXPECT_EQ(tint.parameters().at("gain").component(0), 3.0);
}

TEST_F(PipelineTest, TwoPipelinesLiveSideBySideAndDieInAnyOrder) {
    auto a = std::make_unique<Pipeline>();
    auto b = std::make_unique<Pipeline>();
    a->addImage("in", gradient(4, 4));
    b->addImage("in", gradient(6, 6));
    addShading(*a, "s", "texture(img, texcoord) * gain");
    addShading(*b, "s", "texture(img, texcoord) * gain * 3.0");
    a->connect("in", "s");
    b->connect("in", "s");
    // Interleaved: each call makes its own context current.
    const Image ra = a->render("s");
    const Image rb = b->render("s");
    a->set("s.gain", "2");
    EXPECT_FLOAT_EQ(a->render("s").pixel(1, 1)[0], 2.f * ra.pixel(1, 1)[0]);
    EXPECT_FLOAT_EQ(rb.pixel(3, 3)[0], 3.f * gradient(6, 6).pixel(3, 3)[0]);
    a.reset();  // the first one made first dies first
    EXPECT_FLOAT_EQ(b->render("s").pixel(3, 3)[0], rb.pixel(3, 3)[0]);
    b->remove("s");
    EXPECT_EQ(b->graph().nodeCount(), 1u);
}

}  // namespace

namespace {

TEST(GlObjectLifetime, AnObjectThatOutlivesItsContextIsAWarningNotAnAbort) {
    // The raw API in the wrong order: a texture destroyed after its context.
    gl::Texture2D texture(gl::NoCreate);
    {
        auto context = gl::HeadlessContext::create();
        texture = gl::uploadImage(Image(2, 2));
        ASSERT_TRUE(texture);
    }
    ASSERT_FALSE(gl::hasCurrentContext());
    std::string warnings;
    const LogSink previous = setLogSink([&](LogLevel level, const std::string& message) {
        if (level == LogLevel::Warning) warnings += message;
    });
    texture = gl::Texture2D(gl::NoCreate);  // deletes the old one: no GL call, no abort
    setLogSink(previous);
    EXPECT_NE(warnings.find("destroyed with no GL context current"), std::string::npos) << warnings;
}

}  // namespace
