#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>

#include "BuiltinRegistry.h"
#include "GlTestContext.h"
#include "gratin/engine/core/GroupNode.h"
#include "gratin/engine/core/Grouping.h"
#include "gratin/engine/generic/GenericImageNode.h"
#include "gratin/engine/gl/GpuTransfer.h"
#include "gratin/engine/io/PipelineFile.h"

using namespace gratin;

namespace {

std::unique_ptr<Graph> loadExample(const std::string& name) {
    return loadPipeline(std::string(GRATIN_EXAMPLES_DIR) + "/pipelines/" + name,
                        gratin::testing::builtinRegistry());
}

Image render(Graph& graph, const std::string& nodeName) {
    EXPECT_EQ(graph.evaluate().failed, 0);
    const Node* node = findNodeByPath(graph, nodeName);
    EXPECT_NE(node, nullptr) << nodeName;
    return gl::readbackImage(*node->outputTexture(0));
}

std::vector<NodeId> idsOf(Graph& graph, const std::vector<std::string>& names) {
    std::vector<NodeId> ids;
    for (const auto& n : names) ids.push_back(graph.findNode(n)->id());
    return ids;
}

/** A chain: gradient -> blur-ish -> tint -> gain, each a generic image node. */
std::unique_ptr<Graph> chainPipeline() {
    auto graph = std::make_unique<Graph>();
    graph->setDefaultOutputSize({32, 24});
    auto add = [&](const std::string& name, std::vector<std::string> inputs,
                   const std::string& body) {
        auto node = gratin::testing::builtinRegistry().create(GenericImageNode::kTypeId, 1);
        auto& image = dynamic_cast<GenericImageNode&>(*node);
        image.setPortNames(std::move(inputs), {"o"});
        image.setSource(gl::ShaderStage::Fragment, body);
        return graph->addNode(std::move(node), name);
    };
    const NodeId gen =
        add("gen", {}, "void main() { o = vec4(texcoord, sin(40.0 * texcoord.x), 1); }\n");
    const NodeId blur = add("blur", {"s"},
                            "void main() { vec2 d = 1.0 / vec2(textureSize(s, 0));\n"
                            "  o = 0.25 * (texture(s, texcoord + d) + texture(s, texcoord - d) +\n"
                            "      texture(s, texcoord + vec2(d.x, -d.y)) + texture(s, texcoord - "
                            "vec2(d.x, -d.y))); }\n");
    const NodeId tint = add("tint", {"s", "t"},
                            "void main() { o = texture(s, texcoord) * vec4(gain, 1, 0.5, 1) + 0.1 "
                            "* texture(t, texcoord); }\n");
    Parameter gain("gain", ParameterType::Float);
    gain.setDefault({2.0});
    graph->node(tint).addUserParameter(gain);
    const NodeId out = add("out", {"s"}, "void main() { o = sqrt(abs(texture(s, texcoord))); }\n");
    graph->connect(gen, 0, blur, 0);
    graph->connect(blur, 0, tint, 0);
    graph->connect(gen, 0, tint, 1);
    graph->connect(tint, 0, out, 0);
    return graph;
}

/** The chain's output at texel (i, j) computed on the CPU: the blur's four diagonal samples fall
 *  on texel centres, so no filtering is involved. */
std::array<float, 4> chainPixel(int i, int j, float gain) {
    auto gen = [](int x, int y) {
        const float u = (float(x) + 0.5f) / 32.f, v = (float(y) + 0.5f) / 24.f;
        return std::array<float, 4>{u, v, std::sin(40.f * u), 1.f};
    };
    const std::array<float, 4> weights{gain, 1.f, 0.5f, 1.f};
    std::array<float, 4> out{};
    for (int c = 0; c < 4; ++c) {
        const float blur =
            0.25f * (gen(i + 1, j + 1)[std::size_t(c)] + gen(i - 1, j - 1)[std::size_t(c)] +
                     gen(i + 1, j - 1)[std::size_t(c)] + gen(i - 1, j + 1)[std::size_t(c)]);
        const float tint = blur * weights[std::size_t(c)] + 0.1f * gen(i, j)[std::size_t(c)];
        out[std::size_t(c)] = std::sqrt(std::fabs(tint));
    }
    return out;
}

/** Expects the chain's render to hold the CPU's value at a few inner texels. */
void expectChainPixels(const Image& image, float gain) {
    for (auto [i, j] : {std::pair{10, 7}, std::pair{3, 19}, std::pair{27, 12}}) {
        const std::array<float, 4> expected = chainPixel(i, j, gain);
        const float* actual = image.pixel(i, image.height - 1 - j);  // images: top row first
        for (int c = 0; c < 4; ++c)
            EXPECT_NEAR(actual[c], expected[std::size_t(c)], 2e-4f)
                << "texel (" << i << ", " << j << ") channel " << c;
    }
}

}  // namespace

TEST(GroupGL, GroupingGivesPixelIdenticalResults) {
    GRATIN_REQUIRE_CONTEXT();
    struct Case {
        std::function<std::unique_ptr<Graph>()> make;
        std::vector<std::string> selection;
        std::string sink;
    };
    const std::vector<Case> cases = {
        {[] { return loadExample("figure6-max.gratin"); }, {"max"}, "max"},
        {[] { return loadExample("figure6-max.gratin"); }, {"img1", "img2"}, "max"},
        {[] { return loadExample("blend.gratin"); }, {"cat", "coffee", "blend"}, "blend"},
        {chainPipeline, {"blur", "tint"}, "out"},
        {chainPipeline, {"gen", "blur", "tint", "out"}, "out"},
    };
    for (const Case& c : cases) {
        auto plain = c.make();
        const Image expected = render(*plain, c.sink);
        auto grouped = c.make();
        groupNodes(*grouped, idsOf(*grouped, c.selection), "group");
        // A sink inside the selection is seen through the group's output.
        const bool inside =
            std::find(c.selection.begin(), c.selection.end(), c.sink) != c.selection.end();
        const Image actual = render(*grouped, inside ? "group" : c.sink);
        EXPECT_EQ(actual.pixels, expected.pixels) << c.selection.front() << "...";
    }
    // Both sides could be wrong the same way: the chain also matches a CPU computation.
    auto chain = chainPipeline();
    groupNodes(*chain, idsOf(*chain, {"blur", "tint"}), "group");
    expectChainPixels(render(*chain, "out"), 2.f);
}

TEST(GroupGL, NestedGroupsEditsInsideAndUngroupStayIdentical) {
    GRATIN_REQUIRE_CONTEXT();
    auto plain = chainPipeline();
    auto grouped = chainPipeline();
    const NodeId inner = groupNodes(*grouped, idsOf(*grouped, {"blur", "tint"}), "inner");
    groupNodes(*grouped, {inner, grouped->findNode("out")->id()}, "outer");
    EXPECT_EQ(render(*grouped, "outer").pixels, render(*plain, "out").pixels);
    // The same edit inside the nested group and in the plain pipeline.
    plain->findNode("tint")->parameters().setValue("gain", {0.5});
    findNodeByPath(*grouped, "outer/inner/tint")->parameters().setValue("gain", {0.5});
    const Image edited = render(*plain, "out");
    EXPECT_EQ(render(*grouped, "outer").pixels, edited.pixels);
    expectChainPixels(edited, 0.5f);  // the edit reached the pixels, as the CPU predicts
    // Saved and reloaded, then ungrouped twice: still the same image.
    auto reloaded = parsePipeline(serializePipeline(*grouped), gratin::testing::builtinRegistry());
    EXPECT_EQ(render(*reloaded, "outer").pixels, edited.pixels);
    ungroupNode(*reloaded, reloaded->findNode("outer")->id());
    ungroupNode(*reloaded, reloaded->findNode("inner")->id());
    EXPECT_EQ(reloaded->nodeCount(), 4u);
    EXPECT_EQ(render(*reloaded, "out").pixels, edited.pixels);
}

TEST(GroupGL, AnimationReachesInsideGroups) {
    GRATIN_REQUIRE_CONTEXT();
    auto plain = loadExample("flame.gratin");
    auto grouped = loadExample("flame.gratin");
    groupNodes(*grouped, idsOf(*grouped, {"flame"}), "g");
    std::vector<Image> frames;
    for (int frame : {0, 37}) {
        plain->setFrame(frame);
        grouped->setFrame(frame);
        frames.push_back(render(*grouped, "g"));
        EXPECT_EQ(frames.back().pixels, render(*plain, "flame").pixels) << frame;
    }
    EXPECT_NE(frames[0].pixels, frames[1].pixels) << "the flame moves between the two frames";
}
