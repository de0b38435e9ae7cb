#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace gratin {

/**
 * @brief A CPU-side RGBA 32-bit float image, rows stored top to bottom, 4 floats per pixel.
 *        Only used at the edges of the engine (loading, saving, tests); evaluation keeps
 *        everything on the GPU.
 */
struct Image {
    int width = 0;
    int height = 0;
    std::vector<float> pixels;  ///< width * height * 4 floats, row 0 is the top row

    Image() = default;
    Image(int w, int h) : width(w), height(h), pixels(std::size_t(w) * std::size_t(h) * 4, 0.f) {}

    bool empty() const { return width == 0 || height == 0; }
    float* pixel(int x, int y) {
        return &pixels[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4];
    }
    const float* pixel(int x, int y) const {
        return &pixels[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4];
    }
};

/** @brief One named image of a multi-layer file (a node's several outputs). */
struct ImageLayer {
    std::string name;
    Image image;
};

}  // namespace gratin
