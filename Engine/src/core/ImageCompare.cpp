#include "gratin/engine/core/ImageCompare.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "gratin/engine/core/Error.h"

namespace gratin {

namespace {

// Stands for "NaN against a number": large enough to fail any threshold, still finite so the
// RMSE and PSNR stay numbers (and its square, 1e60, fits in a double).
constexpr double kNanDifference = 1.0e30;

std::string sizeText(const Image& image) {
    return std::to_string(image.width) + "x" + std::to_string(image.height);
}

void checkComparable(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height)
        throw Error("image sizes differ: " + sizeText(a) + " vs " + sizeText(b));
    const std::size_t expected = std::size_t(a.width) * std::size_t(a.height) * 4;
    if (a.pixels.size() != expected || b.pixels.size() != expected)
        throw Error("image of " + sizeText(a) + " does not hold " + std::to_string(expected) +
                    " floats");
}

// |a - b|, defined for every input: equal values (infinities included) and two NaNs differ by 0,
// a NaN against anything else by kNanDifference.
double componentDifference(float a, float b) {
    const bool nanA = std::isnan(a);
    const bool nanB = std::isnan(b);
    if (nanA || nanB) return nanA && nanB ? 0.0 : kNanDifference;
    if (a == b) return 0.0;
    return std::fabs(double(a) - double(b));
}

// double to float without the undefined behaviour of an out-of-range conversion.
float toFloat(double v) {
    constexpr double kMax = std::numeric_limits<float>::max();
    if (v > kMax) return std::numeric_limits<float>::infinity();
    if (v < -kMax) return -std::numeric_limits<float>::infinity();
    return float(v);
}

}  // namespace

double ImageDifference::worstChannelRmse() const {
    return *std::max_element(channelRmse.begin(), channelRmse.end());
}

ImageDifference compareImages(const Image& a, const Image& b, double outlierThreshold,
                              const Image* mask) {
    checkComparable(a, b);
    if (mask) checkComparable(a, *mask);
    ImageDifference result;
    double sumOfSquares = 0.0, sum = 0.0;
    std::array<double, 4> channelSums{}, channelAbs{};
    for (int y = 0; y < a.height; ++y) {
        const float* pa = a.pixel(0, y);
        const float* pb = b.pixel(0, y);
        for (int x = 0; x < a.width; ++x) {
            if (mask && !(mask->pixel(x, y)[0] > 0.f)) {
                pa += 4;
                pb += 4;
                continue;
            }
            ++result.pixels;
            bool outlier = false;
            for (int c = 0; c < 4; ++c, ++pa, ++pb) {
                const double d = componentDifference(*pa, *pb);
                sumOfSquares += d * d;
                sum += d;
                channelSums[std::size_t(c)] += d * d;
                channelAbs[std::size_t(c)] += d;
                result.channelMax[std::size_t(c)] = std::max(result.channelMax[std::size_t(c)], d);
                outlier = outlier || d > outlierThreshold;
                // Strictly greater: the first pixel in reading order wins ties.
                if (d > result.maxAbs) {
                    result.maxAbs = d;
                    result.maxX = x;
                    result.maxY = y;
                    result.maxChannel = c;
                }
            }
            result.outliers += outlier ? 1 : 0;
        }
    }
    const double count = 4.0 * result.pixels;
    result.rmse = count > 0 ? std::sqrt(sumOfSquares / count) : 0.0;
    result.mean = count > 0 ? sum / count : 0.0;
    for (std::size_t c = 0; c < 4; ++c) {
        result.channelRmse[c] = count > 0 ? std::sqrt(channelSums[c] / (count / 4)) : 0.0;
        result.channelMean[c] = count > 0 ? channelAbs[c] / (count / 4) : 0.0;
    }
    result.psnr = result.rmse > 0 ? 20.0 * std::log10(1.0 / result.rmse)
                                  : std::numeric_limits<double>::infinity();
    return result;
}

Image differenceImage(const Image& a, const Image& b, float scale) {
    checkComparable(a, b);
    Image result(a.width, a.height);
    for (std::size_t i = 0; i < result.pixels.size(); i += 4) {
        for (std::size_t c = 0; c < 3; ++c)
            result.pixels[i + c] =
                toFloat(componentDifference(a.pixels[i + c], b.pixels[i + c]) * double(scale));
        result.pixels[i + 3] = 1.f;
    }
    return result;
}

}  // namespace gratin
