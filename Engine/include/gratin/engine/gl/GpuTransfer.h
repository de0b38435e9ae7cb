#pragma once

#include <array>
#include <cstdint>

#include "gratin/engine/core/Image.h"
#include "gratin/engine/core/VolumeData.h"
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

/**
 * @brief How a volume's voxels are stored in a 3D texture: the smallest format that gives back
 *        every value exactly. 8 and 16 bits are normalized (R8, R16, and R8_SNORM / R16_SNORM
 *        for signed data that does not reach -128 / -32768, which SNORM cannot tell from the
 *        next value); float32 stays R32F. 32-bit integers, float64, and signed data that reaches
 *        the type's minimum are converted to float32 on the way (exact up to 2^24). Two, three and
 *        four components use the RG, RGB and RGBA formats of the same kind. Whether signed data
 *        reaches its minimum is read from volume.ranges when they are filled (computeRanges()),
 *        else from the voxels.
 */
struct VolumeFormat {
    GLenum internalFormat = 0;      ///< GL_R8, GL_RG16_SNORM, GL_R32F ...
    GLenum pixelFormat = 0;         ///< GL_RED ... GL_RGBA: what the upload gives
    GLenum pixelType = 0;           ///< GL_UNSIGNED_BYTE ... GL_FLOAT
    float valueScale = 1.f;         ///< original value = sampled value * valueScale
    bool converted = false;         ///< uploaded as float32, converted on the CPU
    std::size_t bytesPerVoxel = 0;  ///< on the GPU, all components
};
VolumeFormat volumeFormat(const VolumeData& volume);
/** @brief GL's name of @p internalFormat: "R16", "R32F" ... (for logs and docs). */
const char* formatName(GLenum internalFormat);
/**
 * @brief Creates the 3D texture of @p volume in @p format (volumeFormat() of it, which the
 *        caller keeps for its uniforms); counted as one upload.
 * @throws Error when a side exceeds GL_MAX_3D_TEXTURE_SIZE, or the GPU cannot allocate it,
 *         saying what was asked and what the limit is.
 */
Texture3D uploadVolume(const VolumeData& volume, const VolumeFormat& format);

TransferStats transferStats();
void resetTransferStats();
/** @} */

}  // namespace gratin::gl
