#pragma once

#include <string>
#include <vector>

#include "gratin/engine/core/Image.h"

namespace gratin::cli {

/** @brief The font of the sheets' labels (Debian's fonts-dejavu-core). */
inline constexpr const char* kLabelFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

/**
 * @brief A contact sheet: @p cells laid out @p columns to a row, in order, each on a dark
 *        background (its transparent parts show it) with its label above it (one line for each
 *        '\n'), rendered with a real font through FreeType (kLabelFont, 14 pixels). A line wider
 *        than its cell is cut with an ellipsis.
 *        Cells of different sizes each take the largest cell's room.
 * @throws Error when there are no cells, or the font cannot be read.
 */
/** @brief Throws the Error contactSheet() would if the labels' font cannot be read. */
void checkLabelFont();

Image contactSheet(const std::vector<Image>& cells, const std::vector<std::string>& labels,
                   int columns);

}  // namespace gratin::cli
