#pragma once

#include <array>
#include <cstdint>

#include "gratin/engine/core/Image.h"
#include "gratin/engine/gl/Texture.h"

namespace gratin::gl {

/** @brief How many CPU<->GPU image transfers happened, and their size. */
struct TransferStats {
    std::uint64_t uploads = 0;
    std::uint64_t readbacks = 0;
    std::uint64_t bytes = 0;
};

/**
 * @name The one place where images cross between CPU and GPU.
 * Every upload and readback of the engine goes through these functions, which count them, so
 * tests can prove that steady-state evaluation transfers nothing.
 * Images are stored top row first; textures bottom row first (GL's convention), so rows are
 * flipped on the way.
 * @{
 */
/** @brief Creates an RGBA32F texture holding @p image. */
Texture2D uploadImage(const Image& image);
/** @brief Replaces the contents of level 0 of @p texture (same size required). */
void uploadImage(Texture2D& texture, const Image& image);
/** @brief Puts @p image in @p texture: into its storage when the size is the same, else into a
 *         new texture of the image's size (an input given again, a scene drawn again). */
void replaceImage(Texture2D& texture, const Image& image);
/** @brief Reads level @p level of an RGBA32F texture back to the CPU. */
Image readbackImage(const Texture2D& texture, int level = 0);
/** @brief Reads one texel of level @p level (texel (0, 0) is the bottom-left one, GL's
 *         convention): what a pixel probe shows. Coordinates must be inside the level. */
std::array<float, 4> readbackTexel(const Texture2D& texture, int x, int y, int level = 0);

TransferStats transferStats();
void resetTransferStats();
/** @} */

}  // namespace gratin::gl
