#include <gtest/gtest.h>

#include <filesystem>

#include "BuiltinRegistry.h"
#include "GlTestContext.h"
#include "gratin/engine/generic/GenericNode.h"
#include "gratin/engine/gl/GpuTransfer.h"
#include "gratin/engine/io/PipelineFile.h"

using namespace gratin;

TEST(GpuTransfer, UploadThenReadbackIsExactAndCounted) {
    GRATIN_REQUIRE_CONTEXT();
    Image image(3, 2);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = float(i) * 0.5f - 2.f;
    gl::resetTransferStats();
    gl::Texture2D texture = gl::uploadImage(image);
    const Image back = gl::readbackImage(texture);
    EXPECT_EQ(back.pixels, image.pixels);
    EXPECT_EQ(gl::transferStats().uploads, 1u);
    EXPECT_EQ(gl::transferStats().readbacks, 1u);
    EXPECT_EQ(gl::transferStats().bytes, 2u * 3 * 2 * 4 * sizeof(float));
}

TEST(GpuTransfer, TexelReadbackCountsFromTheBottomRowAndIsCounted) {
    GRATIN_REQUIRE_CONTEXT();
    Image image(3, 2);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = float(i);
    gl::Texture2D texture = gl::uploadImage(image);
    gl::resetTransferStats();
    // Texel (2, 0) is the last pixel of the image's bottom row (row 1, top row first).
    const std::array<float, 4> texel = gl::readbackTexel(texture, 2, 0);
    const std::size_t first = (1 * 3 + 2) * 4;
    for (int c = 0; c < 4; ++c)
        EXPECT_EQ(texel[std::size_t(c)], image.pixels[first + std::size_t(c)]);
    EXPECT_EQ(gl::transferStats().readbacks, 1u);
    EXPECT_EQ(gl::transferStats().bytes, 4 * sizeof(float));
}

TEST(GpuTransfer, SteadyStateEvaluationTransfersNothing) {
    GRATIN_REQUIRE_CONTEXT();
    auto graph = loadPipeline(std::string(GRATIN_EXAMPLES_DIR) + "/pipelines/figure6-max.gratin",
                              gratin::testing::builtinRegistry());
    gl::resetTransferStats();
    EXPECT_EQ(graph->evaluate().failed, 0);
    EXPECT_EQ(gl::transferStats().uploads, 2u) << "the two photos, once";
    gl::resetTransferStats();
    // Edits of the shader and re-evaluations of everything: all on the GPU.
    auto& max = dynamic_cast<GenericNode&>(*graph->findNode("max"));
    for (int i = 0; i < 5; ++i) {
        max.setSource(gl::ShaderStage::Fragment,
                      "void main() { maxColor = min(texture(img1, texcoord), "
                      "texture(img2, texcoord)) * " +
                          std::to_string(i) + ".0; }\n");
        graph->evaluate();
        graph->markAllDirty();
        graph->evaluate();
    }
    glFinish();
    EXPECT_EQ(gl::transferStats().uploads, 0u);
    EXPECT_EQ(gl::transferStats().readbacks, 0u);
    EXPECT_EQ(max.error(), "");
}
