// Leaks under long use: thousands of edits and reloads leave as many live GL objects as there
// were before (the RAII wrappers count them, see gl::liveGlObjects()), and the resident memory
// within a stated bound (Documentation/reliability.md).

#include <gtest/gtest.h>

#include "BuiltinRegistry.h"
#include "GlTestContext.h"
#include "ProcessMemory.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Grouping.h"
#include "gratin/engine/generic/GenericImageNode.h"
#include "gratin/engine/gl/GlObject.h"
#include "gratin/engine/gl/Texture.h"
#include "gratin/engine/io/PipelineFile.h"

using namespace gratin;
using gratin::testing::residentMiB;

namespace {

std::unique_ptr<Node> generic(const std::string& body, std::vector<std::string> inputs) {
    auto node = gratin::testing::builtinRegistry().create(GenericImageNode::kTypeId, 1);
    auto& image = dynamic_cast<GenericImageNode&>(*node);
    image.setPortNames(std::move(inputs), {"o"});
    image.setSource(gl::ShaderStage::Fragment, body);
    return node;
}

std::string liveObjects() {
    using gl::GlObjectKind;
    return std::to_string(gl::liveGlObjects(GlObjectKind::Texture)) + " textures, " +
           std::to_string(gl::liveGlObjects(GlObjectKind::Program)) + " programs, " +
           std::to_string(gl::liveGlObjects(GlObjectKind::Framebuffer)) + " framebuffers, " +
           std::to_string(gl::liveGlObjects(GlObjectKind::Buffer)) + " buffers, " +
           std::to_string(gl::liveGlObjects(GlObjectKind::VertexArray)) + " vertex arrays";
}

// The bound on growth: the driver's and the allocator's caches, not the graph's size; a leak of
// one 16x16 RGBA32F texture and one program per iteration would pass it within a few thousand.
// AddressSanitizer keeps freed memory in quarantine (256 MiB), so under it only the GL objects
// are compared.
constexpr double kResidentGrowthMiB = 64.0;
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kResidentMemoryMeaningful = false;
#else
constexpr bool kResidentMemoryMeaningful = true;
#endif

}  // namespace

TEST(LeakSoak, TheWrappersCountWhatTheyOwn) {
    GRATIN_REQUIRE_CONTEXT();
    const long textures = gl::liveGlObjects(gl::GlObjectKind::Texture);
    const std::size_t bytes = gl::liveTextureBytes();
    auto leaked = std::make_unique<gl::Texture2D>(8, 4);
    EXPECT_EQ(gl::liveGlObjects(gl::GlObjectKind::Texture), textures + 1);
    EXPECT_EQ(gl::liveTextureBytes(), bytes + 8 * 4 * 16);
    gl::Texture2D moved = std::move(*leaked);  // a move hands the count over
    leaked.reset();
    EXPECT_EQ(gl::liveGlObjects(gl::GlObjectKind::Texture), textures + 1);
    EXPECT_EQ(gl::liveTextureBytes(), bytes + 8 * 4 * 16);
    moved = gl::Texture2D(gl::NoCreate);
    EXPECT_EQ(gl::liveGlObjects(gl::GlObjectKind::Texture), textures);
    EXPECT_EQ(gl::liveTextureBytes(), bytes);
}

TEST(LeakSoak, APastTheBudgetTextureIsRefusedWithTheBytesAskedFor) {
    GRATIN_REQUIRE_CONTEXT();
    gl::setTextureBudget(gl::liveTextureBytes() + 1024 * 1024);
    try {
        gl::Texture2D big(1024, 1024);
        ADD_FAILURE() << "16 MiB allocated past a budget of 1 MiB";
    } catch (const Error& e) {
        EXPECT_NE(
            std::string(e.what()).find("cannot allocate 16 MiB for a 1024x1024 RGBA32F texture"),
            std::string::npos)
            << e.what();
    }
    gl::Texture2D fits(256, 256);  // 1 MiB
    gl::setTextureBudget(std::nullopt);
}

TEST(LeakSoak, TenThousandEditsOfNodesEdgesAndGroupsLeaveNoGlObjectBehind) {
    GRATIN_REQUIRE_CONTEXT();
    Graph graph;
    graph.setDefaultOutputSize({16, 16});
    const NodeId gen =
        graph.addNode(generic("void main() { o = vec4(texcoord, 0, 1); }\n", {}), "gen");
    const NodeId out =
        graph.addNode(generic("void main() { o = texture(s, texcoord) * 0.5; }\n", {"s"}), "out");
    graph.connect(gen, 0, out, 0);
    ASSERT_EQ(graph.evaluate().failed, 0);
    const std::string before = liveObjects();
    const long objectsBefore = gl::liveGlObjects();
    const double residentBefore = residentMiB();

    for (int i = 0; i < 10000; ++i) {
        // A node between the two, its edges, now and then a group around it; then all undone.
        NodeId middle = graph.addNode(generic("void main() { o = texture(s, texcoord) + vec4(" +
                                                  std::to_string(i % 7) + ".0); }\n",
                                              {"s"}),
                                      "middle");
        graph.connect(gen, 0, middle, 0);
        graph.disconnect({out, 0});
        graph.connect(middle, 0, out, 0);
        if (i % 10 == 0) {
            ASSERT_EQ(graph.evaluate().failed, 0) << i;
            ASSERT_GT(gl::liveGlObjects(), objectsBefore) << i;  // the middle node's
        }
        if (i % 50 == 0) {
            middle = groupNodes(graph, {middle}, "group");
            if (i % 100 == 0) {
                ASSERT_EQ(graph.evaluate().failed, 0) << i;
            }
            middle = ungroupNode(graph, middle).front();
        }
        graph.removeNode(middle);  // and its edges
        graph.connect(gen, 0, out, 0);
    }
    ASSERT_EQ(graph.evaluate().failed, 0);
    EXPECT_EQ(gl::liveGlObjects(), objectsBefore)
        << "before: " << before << "\nafter: " << liveObjects();
    ::testing::Test::RecordProperty("resident_growth_kib",
                                    int((residentMiB() - residentBefore) * 1024));
    if (kResidentMemoryMeaningful) {
        EXPECT_LT(residentMiB() - residentBefore, kResidentGrowthMiB)
            << residentBefore << " MiB before, " << residentMiB() << " MiB after";
    }
}

TEST(LeakSoak, AThousandReloadsOfAPipelineLeaveNoGlObjectBehind) {
    GRATIN_REQUIRE_CONTEXT();
    const std::string path = std::string(GRATIN_EXAMPLES_DIR) + "/pipelines/blend.gratin";
    const long objectsBefore = gl::liveGlObjects();
    double residentAfterFirst = 0.0;
    for (int i = 0; i < 1000; ++i) {
        auto graph = loadPipeline(path, gratin::testing::builtinRegistry());
        graph->setDefaultOutputSize({16, 16});
        ASSERT_EQ(graph->evaluate().failed, 0) << i;
        ASSERT_GT(gl::liveGlObjects(), objectsBefore);
        graph.reset();
        ASSERT_EQ(gl::liveGlObjects(), objectsBefore) << "reload " << i << ": " << liveObjects();
        if (i == 0) residentAfterFirst = residentMiB();
    }
    ::testing::Test::RecordProperty("resident_growth_kib",
                                    int((residentMiB() - residentAfterFirst) * 1024));
    if (kResidentMemoryMeaningful) {
        EXPECT_LT(residentMiB() - residentAfterFirst, kResidentGrowthMiB)
            << residentAfterFirst << " MiB after the first load, " << residentMiB() << " MiB after";
    }
}
