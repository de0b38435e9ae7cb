// Tests for gratin/engine/core/ImageCompare.h.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/ImageCompare.h"

namespace gratin {
namespace {

Image makeImage(int width, int height) {
    Image image(width, height);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = float(i % 17) / 16.f;
    return image;
}

TEST(ImageCompare, IdenticalImages) {
    const Image a = makeImage(8, 5);
    const ImageDifference d = compareImages(a, a);
    EXPECT_EQ(d.rmse, 0.0);
    EXPECT_EQ(d.maxAbs, 0.0);
    EXPECT_EQ(d.maxX, 0);
    EXPECT_EQ(d.maxY, 0);
    EXPECT_EQ(d.maxChannel, 0);
    EXPECT_TRUE(std::isinf(d.psnr));
    EXPECT_GT(d.psnr, 0.0);
}

TEST(ImageCompare, ASmallBlockFarOffIsCountedThoughTheRmseIsSmall) {
    Image a(64, 64);
    Image b = a;
    for (int y = 10; y < 14; ++y)
        for (int x = 20; x < 24; ++x)
            b.pixel(x, y)[0] = 0.75f;  // 4x4 pixels, red only (exact in float)
    b.pixel(40, 40)[2] = 0.2f;         // one pixel off by less than the outlier threshold
    const ImageDifference d = compareImages(a, b);
    EXPECT_EQ(d.outliers, 16);
    EXPECT_DOUBLE_EQ(d.channelRmse[0], std::sqrt(16 * 0.5625 / 4096.0));
    EXPECT_NEAR(d.channelRmse[2], std::sqrt(0.04 / 4096.0), 1e-9);
    EXPECT_EQ(d.channelRmse[1], 0.0);
    EXPECT_DOUBLE_EQ(d.worstChannelRmse(), d.channelRmse[0]);
    EXPECT_LT(d.rmse, d.worstChannelRmse()) << "the average over RGBA hides the red block";
    EXPECT_EQ(compareImages(a, b, 0.1).outliers, 17) << "a lower threshold counts the blue pixel";
}

TEST(ImageCompare, OneKnownPixelDifference) {
    const Image a = makeImage(4, 3);
    Image b = a;
    b.pixel(2, 1)[1] += 0.5f;  // exact in float: the values are multiples of 1/16
    const ImageDifference d = compareImages(a, b);
    const double rmse = std::sqrt(0.25 / 48.0);  // one squared 0.5 among 4 x 3 x 4 components
    EXPECT_DOUBLE_EQ(d.rmse, rmse);
    EXPECT_DOUBLE_EQ(d.psnr, 20.0 * std::log10(1.0 / rmse));
    EXPECT_EQ(d.maxAbs, 0.5);
    EXPECT_EQ(d.maxX, 2);
    EXPECT_EQ(d.maxY, 1);
    EXPECT_EQ(d.maxChannel, 1);
    // Symmetric.
    const ImageDifference e = compareImages(b, a);
    EXPECT_EQ(e.rmse, d.rmse);
    EXPECT_EQ(e.maxX, 2);
}

TEST(ImageCompare, AlphaCountsAndLargestWins) {
    const Image a = makeImage(3, 3);
    Image b = a;
    b.pixel(0, 0)[0] -= 0.25f;
    b.pixel(1, 2)[3] += 0.75f;  // alpha, bottom row
    b.pixel(2, 2)[2] += 0.75f;  // a tie after it in reading order: the first one wins
    const ImageDifference d = compareImages(a, b);
    EXPECT_DOUBLE_EQ(d.rmse, std::sqrt((0.0625 + 0.5625 + 0.5625) / 36.0));
    EXPECT_EQ(d.maxAbs, 0.75);
    EXPECT_EQ(d.maxX, 1);
    EXPECT_EQ(d.maxY, 2);
    EXPECT_EQ(d.maxChannel, 3);
}

TEST(ImageCompare, SizeMismatchThrowsGivingBothSizes) {
    try {
        compareImages(Image(64, 32), Image(32, 32));
        ADD_FAILURE() << "no Error for different sizes";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("image sizes differ: 64x32 vs 32x32"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_THROW(differenceImage(Image(2, 3), Image(3, 2)), Error);
}

TEST(ImageCompare, NanAndInfinity) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    Image a(2, 1);
    Image b(2, 1);
    a.pixel(0, 0)[0] = b.pixel(0, 0)[0] = nan;  // both NaN: no difference
    a.pixel(0, 0)[1] = b.pixel(0, 0)[1] = inf;  // equal infinities: no difference
    EXPECT_EQ(compareImages(a, b).rmse, 0.0);

    b.pixel(1, 0)[2] = nan;  // NaN against 0: 1e30, fails any threshold, stays finite
    const ImageDifference d = compareImages(a, b);
    EXPECT_EQ(d.maxAbs, 1.0e30);
    EXPECT_EQ(d.maxX, 1);
    EXPECT_EQ(d.maxChannel, 2);
    EXPECT_DOUBLE_EQ(d.rmse, 1.0e30 / std::sqrt(8.0));
    EXPECT_TRUE(std::isfinite(d.psnr));
    EXPECT_LT(d.psnr, -500.0);
}

TEST(ImageCompare, DifferenceImage) {
    Image a(2, 2);
    Image b(2, 2);
    a.pixel(1, 0)[0] = 0.25f;
    b.pixel(1, 0)[0] = 0.75f;
    b.pixel(0, 1)[2] = -0.125f;
    a.pixel(1, 1)[3] = 0.5f;  // alpha differences do not show
    const Image d = differenceImage(a, b, 4.f);
    ASSERT_EQ(d.width, 2);
    ASSERT_EQ(d.height, 2);
    EXPECT_EQ(d.pixel(1, 0)[0], 2.f);
    EXPECT_EQ(d.pixel(0, 1)[2], 0.5f);
    EXPECT_EQ(d.pixel(0, 0)[1], 0.f);
    for (std::size_t i = 3; i < d.pixels.size(); i += 4) EXPECT_EQ(d.pixels[i], 1.f);
    EXPECT_EQ(differenceImage(a, b).pixel(1, 0)[0], 0.5f);
}

TEST(ImageCompare, AMaskLimitsTheComparisonAndEveryChannelHasItsMeanAndMax) {
    Image a(4, 2), b(4, 2), mask(4, 2);
    for (float& v : a.pixels) v = 0.5f;
    b = a;
    b.pixel(3, 1)[1] = 0.9f;  // one green component far off, outside the mask
    b.pixel(0, 0)[0] = 0.6f;  // one red component a little off, inside it
    for (int x = 0; x < 3; ++x) mask.pixel(x, 0)[0] = mask.pixel(x, 1)[0] = 0.2f;  // any grey
    const ImageDifference all = compareImages(a, b);
    EXPECT_EQ(all.pixels, 8);
    EXPECT_NEAR(all.channelMax[1], 0.4, 1e-6);
    EXPECT_NEAR(all.channelMean[0], 0.1 / 8, 1e-6);
    const ImageDifference masked = compareImages(a, b, kDefaultOutlierThreshold, &mask);
    EXPECT_EQ(masked.pixels, 6);
    EXPECT_EQ(masked.channelMax[1], 0.0) << "the green difference is outside the mask";
    EXPECT_EQ(masked.outliers, 0);
    EXPECT_NEAR(masked.channelMax[0], 0.1, 1e-6);
    EXPECT_NEAR(masked.channelMean[0], 0.1 / 6, 1e-6);
    EXPECT_NEAR(masked.maxAbs, 0.1, 1e-6);
    const Image small(2, 2);
    EXPECT_THROW(compareImages(a, b, kDefaultOutlierThreshold, &small), Error);
}

}  // namespace
}  // namespace gratin
