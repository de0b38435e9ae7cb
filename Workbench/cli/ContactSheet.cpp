#include "ContactSheet.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <memory>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Text.h"

namespace gratin::cli {
namespace {

constexpr int kPadding = 8;
constexpr int kFontPixels = 14;
constexpr int kLineHeight = 17;        // a line of a label, above each cell
constexpr float kBackground = 0.015f;  // linear grey: about 0.13 in sRGB
constexpr float kInk = 0.9f;

/** UTF-8 to code points; a malformed byte reads as '?'. */
std::vector<char32_t> codePoints(const std::string& text) {
    std::vector<char32_t> out;
    for (std::size_t i = 0; i < text.size();) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        const int length = c < 0x80         ? 1
                           : (c >> 5) == 6  ? 2
                           : (c >> 4) == 14 ? 3
                           : (c >> 3) == 30 ? 4
                                            : 0;
        if (length == 0 || i + std::size_t(length) > text.size()) {
            out.push_back(U'?');
            ++i;
            continue;
        }
        char32_t code = length == 1 ? c : c & (0x7f >> length);
        for (int k = 1; k < length; ++k)
            code = (code << 6) | (static_cast<unsigned char>(text[i + std::size_t(k)]) & 0x3f);
        out.push_back(code);
        i += std::size_t(length);
    }
    return out;
}

/** FreeType's library and the label face, freed together. */
struct Font {
    FT_Library library = nullptr;
    FT_Face face = nullptr;
    Font() {
        if (FT_Init_FreeType(&library) != 0) throw Error("cannot start FreeType");
        if (FT_New_Face(library, kLabelFont, 0, &face) != 0) {
            FT_Done_FreeType(library);
            throw Error(std::string("cannot read the labels' font ") + kLabelFont +
                        " (Debian package fonts-dejavu-core)");
        }
        FT_Set_Pixel_Sizes(face, 0, kFontPixels);
    }
    ~Font() {
        FT_Done_Face(face);
        FT_Done_FreeType(library);
    }
    Font(const Font&) = delete;
    Font& operator=(const Font&) = delete;
};

/** The advance of each glyph of @p codes, in pixels. */
std::vector<int> advances(Font& font, const std::vector<char32_t>& codes) {
    std::vector<int> out;
    for (char32_t code : codes)
        out.push_back(FT_Load_Char(font.face, code, FT_LOAD_DEFAULT) == 0
                          ? int(font.face->glyph->advance.x >> 6)
                          : 0);
    return out;
}

/** @p line, cut with an ellipsis where it is wider than @p width pixels. */
std::vector<char32_t> fitted(Font& font, const std::string& line, int width) {
    std::vector<char32_t> codes = codePoints(line);
    std::vector<int> widths = advances(font, codes);
    int total = 0;
    for (int w : widths) total += w;
    if (total <= width) return codes;
    const int ellipsis = advances(font, {U'\u2026'}).front();
    while (!codes.empty() && total + ellipsis > width) {
        total -= widths.back();
        codes.pop_back();
        widths.pop_back();
    }
    codes.push_back(U'\u2026');
    return codes;
}

/** Draws @p codes with the baseline at (x, baseline), covering in kInk. */
void drawText(Image& image, Font& font, const std::vector<char32_t>& codes, int x, int baseline) {
    int pen = x;
    for (char32_t code : codes) {
        if (FT_Load_Char(font.face, code, FT_LOAD_RENDER) != 0) continue;
        const FT_GlyphSlot glyph = font.face->glyph;
        const FT_Bitmap& bitmap = glyph->bitmap;
        for (unsigned row = 0; row < bitmap.rows; ++row)
            for (unsigned column = 0; column < bitmap.width; ++column) {
                const int px = pen + glyph->bitmap_left + int(column);
                const int py = baseline - glyph->bitmap_top + int(row);
                if (px < 0 || py < 0 || px >= image.width || py >= image.height) continue;
                const float coverage = bitmap.buffer[row * unsigned(bitmap.pitch) + column] / 255.f;
                float* p = image.pixel(px, py);
                for (int c = 0; c < 3; ++c) p[c] += (kInk - p[c]) * coverage;
            }
        pen += int(glyph->advance.x >> 6);
    }
}

}  // namespace

void checkLabelFont() {
    const Font font;
}

Image contactSheet(const std::vector<Image>& cells, const std::vector<std::string>& labels,
                   int columns) {
    if (cells.empty()) throw Error("a contact sheet needs at least one image");
    columns = std::clamp(columns, 1, int(cells.size()));
    const int rows = (int(cells.size()) + columns - 1) / columns;
    int cellWidth = 0, cellHeight = 0;
    for (const Image& cell : cells) {
        cellWidth = std::max(cellWidth, cell.width);
        cellHeight = std::max(cellHeight, cell.height);
    }
    std::size_t lineCount = 1;
    for (const std::string& text : labels)
        lineCount = std::max(lineCount, split(text, '\n').size());
    const int band = int(lineCount) * kLineHeight + 4;
    const int pitchX = cellWidth + kPadding, pitchY = cellHeight + band + kPadding;
    Image sheet(kPadding + columns * pitchX, kPadding + rows * pitchY);
    for (std::size_t i = 0; i < sheet.pixels.size(); i += 4) {
        sheet.pixels[i] = sheet.pixels[i + 1] = sheet.pixels[i + 2] = kBackground;
        sheet.pixels[i + 3] = 1.f;
    }
    Font font;
    for (std::size_t n = 0; n < cells.size(); ++n) {
        const int x0 = kPadding + int(n) % columns * pitchX;
        const int y0 = kPadding + int(n) / columns * pitchY;
        const std::vector<std::string> lines =
            n < labels.size() ? split(labels[n], '\n') : std::vector<std::string>();
        for (std::size_t k = 0; k < lines.size(); ++k)
            drawText(sheet, font, fitted(font, lines[k], cellWidth), x0,
                     y0 + kFontPixels + int(k) * kLineHeight);
        const Image& cell = cells[n];
        for (int y = 0; y < cell.height; ++y)
            for (int x = 0; x < cell.width; ++x) {
                const float* in = cell.pixel(x, y);
                float* out = sheet.pixel(x0 + x, y0 + band + y);
                const float a = std::clamp(in[3], 0.f, 1.f);
                for (int c = 0; c < 3; ++c) out[c] = in[c] * a + out[c] * (1.f - a);
            }
    }
    return sheet;
}

}  // namespace gratin::cli
