#pragma once

#include <array>

#include "gratin/engine/core/Image.h"

namespace gratin {

/** @brief How two images differ, over all four channels of every pixel compared. */
struct ImageDifference {
    double rmse = 0.0;    ///< root mean square of the per-component differences
    double maxAbs = 0.0;  ///< largest absolute per-component difference
    int maxX = 0;         ///< pixel (column) of that largest difference
    int maxY = 0;         ///< pixel (row, 0 = top) of that largest difference
    int maxChannel = 0;   ///< channel (0 R, 1 G, 2 B, 3 A) of that largest difference
    double psnr = 0.0;    ///< 20 log10(1 / rmse) in dB (peak 1.0); +infinity when identical
    std::array<double, 4> channelRmse{};  ///< RMSE of R, G, B and A alone
    std::array<double, 4> channelMean{};  ///< mean absolute difference of R, G, B and A alone
    std::array<double, 4> channelMax{};   ///< largest absolute difference of R, G, B and A alone
    double mean = 0.0;                    ///< mean absolute difference over every component
    int pixels = 0;                       ///< pixels compared (all, or the mask's)
    /** @brief Pixels where some component differs by more than the outlier threshold: a small
     *         block far off, which an RMSE over the whole image averages away. */
    int outliers = 0;
    /** @brief The largest of channelRmse. */
    double worstChannelRmse() const;
};

/** @brief The outlier threshold compareImages() uses unless told otherwise. */
inline constexpr double kDefaultOutlierThreshold = 0.25;

/**
 * @brief Compares two images of the same size.
 *
 * Per component, equal values (equal infinities included) and two NaNs differ by 0; a NaN
 * against anything that is not NaN differs by 1e30, so that it fails any threshold while the
 * RMSE and PSNR stay finite. Ties for the largest difference go to the first in reading order
 * (top row first, then x, then channel). With @p mask (of the same size), only the pixels
 * where its red channel is not 0 (black) are compared; every figure is over them (0 when there
 * are none: see ImageDifference::pixels).
 * @throws Error when the sizes differ (the message gives both sizes).
 */
ImageDifference compareImages(const Image& a, const Image& b,
                              double outlierThreshold = kDefaultOutlierThreshold,
                              const Image* mask = nullptr);

/**
 * @brief |a - b| per component, multiplied by @p scale, alpha set to 1, for looking at where
 *        two images differ. Same size required (throws Error otherwise). Colour components
 *        follow compareImages()' NaN rule (NaN against a number is 1e30 before scaling).
 */
Image differenceImage(const Image& a, const Image& b, float scale = 1.f);

}  // namespace gratin
