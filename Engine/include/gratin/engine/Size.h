#pragma once

#include <string>

namespace gratin {

/** @brief Width and height of a texture, in pixels. */
struct Size {
    int width = 0;
    int height = 0;
    bool operator==(const Size&) const = default;
    bool empty() const { return width <= 0 || height <= 0; }
    std::string toString() const { return std::to_string(width) + "x" + std::to_string(height); }
};

}  // namespace gratin
