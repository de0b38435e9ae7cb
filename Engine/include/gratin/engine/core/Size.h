#pragma once

#include <optional>
#include <string>

namespace gratin {

/** @brief Largest texture side the engine allocates (what OpenGL 4.5 guarantees at least). */
inline constexpr int kMaxTextureSize = 16384;

/** @brief Width and height of a texture, in pixels. */
struct Size {
    int width = 0;
    int height = 0;
    bool operator==(const Size&) const = default;
    bool empty() const { return width <= 0 || height <= 0; }
    /** @brief Positive and at most kMaxTextureSize on each side. */
    bool valid() const { return !empty() && width <= kMaxTextureSize && height <= kMaxTextureSize; }
    std::string toString() const { return std::to_string(width) + "x" + std::to_string(height); }
};

/** @brief Parses "WxH" ("1920x1080"); nullopt when malformed or not a valid size. */
std::optional<Size> parseSize(const std::string& text);

}  // namespace gratin
