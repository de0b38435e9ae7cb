// The paper's Figure 1 (bottom) as shipped in Examples/pipelines/figure1-color-transfer.gratin:
// its statistics pyramids against the same statistics computed on the CPU, and its transfer
// against what the transfer has to achieve (the source's statistics).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "BuiltinRegistry.h"
#include "GlTestContext.h"
#include "gratin/engine/core/Graph.h"
#include "gratin/engine/generic/GenericPyramidNode.h"
#include "gratin/engine/gl/GpuTransfer.h"
#include "gratin/engine/io/PipelineFile.h"

using namespace gratin;

namespace {

using Vec3 = std::array<double, 3>;

/** @brief Reinhard's l-alpha-beta of a linear RGB colour, as the example's toLab(). */
Vec3 toLab(const float* rgb) {
    const double m[3][3] = {
        {0.3811, 0.5783, 0.0402}, {0.1967, 0.7244, 0.0782}, {0.0241, 0.1288, 0.8444}};
    double lms[3];
    for (int i = 0; i < 3; ++i)
        lms[i] = std::log10(std::max(m[i][0] * rgb[0] + m[i][1] * rgb[1] + m[i][2] * rgb[2], 1e-4));
    return {(lms[0] + lms[1] + lms[2]) / std::sqrt(3.0),
            (lms[0] + lms[1] - 2.0 * lms[2]) / std::sqrt(6.0), (lms[0] - lms[1]) / std::sqrt(2.0)};
}

/** @brief The linear RGB colour of an l-alpha-beta one, as the example's fromLab(). */
Vec3 fromLab(const Vec3& lab) {
    const double a = lab[0] / std::sqrt(3.0), b = lab[1] / std::sqrt(6.0),
                 c = lab[2] / std::sqrt(2.0);
    const double lms[3] = {std::pow(10.0, a + b + c), std::pow(10.0, a + b - c),
                           std::pow(10.0, a - 2.0 * b)};
    // The inverse of toLab()'s RGB to LMS matrix.
    const glm::dmat3 toLms = glm::transpose(
        glm::dmat3(0.3811, 0.5783, 0.0402, 0.1967, 0.7244, 0.0782, 0.0241, 0.1288, 0.8444));
    const glm::dvec3 rgb = glm::inverse(toLms) * glm::dvec3(lms[0], lms[1], lms[2]);
    return {rgb.x, rgb.y, rgb.z};
}

struct Statistics {
    Vec3 mean{}, variance{};
};

Statistics labStatistics(const Image& image) {
    Statistics s;
    const double n = double(image.width) * image.height;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const Vec3 lab = toLab(image.pixel(x, y));
            for (int c = 0; c < 3; ++c) s.mean[c] += lab[c] / n;
        }
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const Vec3 lab = toLab(image.pixel(x, y));
            for (int c = 0; c < 3; ++c)
                s.variance[c] += (lab[c] - s.mean[c]) * (lab[c] - s.mean[c]) / n;
        }
    return s;
}

class ColorTransferPyramidTest : public ::testing::Test {
protected:
    void SetUp() override {
        GRATIN_REQUIRE_CONTEXT();
        m_graph = loadPipeline(
            std::string(GRATIN_EXAMPLES_DIR) + "/pipelines/figure1-color-transfer.gratin",
            gratin::testing::builtinRegistry());
        ASSERT_EQ(m_graph->evaluate().failed, 0);
    }
    Image output(const std::string& node, int port = 0, int level = 0) const {
        return gl::readbackImage(*m_graph->findNode(node)->outputTexture(port), level);
    }
    std::unique_ptr<Graph> m_graph;
};

}  // namespace

TEST_F(ColorTransferPyramidTest, CoarsestLevelsHoldTheGlobalMeanAndVarianceOfEachImage) {
    for (const char* which : {"target", "source"}) {
        const Image image = output(which);
        ASSERT_EQ(image.width, 240);
        ASSERT_EQ(image.height, 160);  // odd levels on the way down: 15x10, 7x5, 3x2
        const Statistics cpu = labStatistics(image);
        const int coarsest = GenericPyramidNode::levelCount({240, 160}) - 1;
        const std::string pyramid = std::string(which) + "Stats";
        const Image mean = output(pyramid, 0, coarsest);
        const Image variance = output(pyramid, 1, coarsest);
        ASSERT_EQ(mean.width, 1);
        EXPECT_EQ(mean.pixel(0, 0)[3], 240.f * 160.f) << which << ": every pixel counted once";
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(mean.pixel(0, 0)[c], cpu.mean[c], 1e-5) << which << " channel " << c;
            EXPECT_NEAR(variance.pixel(0, 0)[c], cpu.variance[c], 1e-4 * cpu.variance[c] + 1e-7)
                << which << " channel " << c;
        }
    }
}

TEST_F(ColorTransferPyramidTest, EveryPixelMovesAsTheTransferFunctionSays) {
    const Statistics source = labStatistics(output("source"));
    const Image targetImage = output("target");
    const Statistics target = labStatistics(targetImage);
    const Image result = output("transfer");
    ASSERT_EQ(result.width, targetImage.width);
    double worst = 0.0;
    int moved = 0;
    for (int y = 0; y < result.height; ++y)
        for (int x = 0; x < result.width; ++x) {
            const Vec3 lab = toLab(targetImage.pixel(x, y));
            Vec3 expected;
            for (int c = 0; c < 3; ++c)
                expected[c] =
                    (lab[c] - target.mean[c]) * std::sqrt(source.variance[c] / target.variance[c]) +
                    source.mean[c];
            const Vec3 rgb = fromLab(expected);
            for (int c = 0; c < 3; ++c) {
                const double error =
                    std::abs(result.pixel(x, y)[c] - rgb[c]) / std::max(1.0, std::abs(rgb[c]));
                worst = std::max(worst, error);
                moved += std::abs(rgb[c] - targetImage.pixel(x, y)[c]) > 0.02;
            }
        }
    EXPECT_LT(worst, 1e-3) << "(x - meanT) * sdS / sdT + meanS, back to RGB";
    EXPECT_GT(moved, result.width * result.height) << "the colours changed";
}
