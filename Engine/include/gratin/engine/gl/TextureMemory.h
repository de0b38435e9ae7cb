#pragma once

#include <epoxy/gl.h>

#include <cstddef>
#include <optional>
#include <string>
#include <utility>

namespace gratin::gl {

/** @brief Bytes of @p levels mipmap levels of a width x height x depth texture of
 *         @p internalFormat. */
std::size_t textureBytes(int width, int height, int depth, GLenum internalFormat, int levels = 1);

/** @brief Bytes of texture storage the texture wrappers hold now, in the whole process. */
std::size_t liveTextureBytes();
/** @brief The most liveTextureBytes() has been since the last resetPeakTextureBytes(). */
std::size_t peakTextureBytes();
void resetPeakTextureBytes();

/**
 * @brief The most texture storage the process may hold: an allocation past it is refused with
 *        an error, rather than ending in the OOM killer (a software renderer such as llvmpipe
 *        takes textures from the machine's memory and may never report GL_OUT_OF_MEMORY).
 *        nullopt restores the default: half the machine's memory for a software renderer, the
 *        GPU's memory where the driver tells it (GL_NVX_gpu_memory_info), none otherwise.
 */
void setTextureBudget(std::optional<std::size_t> bytes);
/** @brief The budget in force (the default is found with the current context), nullopt = none. */
std::optional<std::size_t> textureBudget();

/** @brief "--memory-budget"'s forms: "512M", "2G", "1.5G", "800000000" (bytes); nullopt when
 *         @p text is none of them. */
std::optional<std::size_t> parseByteSize(const std::string& text);

/**
 * @brief The bytes of one texture counted against the budget while it lives: what
 *        Texture2D and Texture3D hold. Move-only; a move hands the bytes over.
 */
class TextureReservation {
public:
    TextureReservation() = default;
    /** @throws Error naming @p what, the bytes asked for, those held and the budget, when the
     *          texture would pass the budget. */
    TextureReservation(std::size_t bytes, const std::string& what);
    TextureReservation(TextureReservation&& other) noexcept
        : m_bytes(std::exchange(other.m_bytes, 0)) {}
    TextureReservation& operator=(TextureReservation&& other) noexcept;
    TextureReservation(const TextureReservation&) = delete;
    TextureReservation& operator=(const TextureReservation&) = delete;
    ~TextureReservation();

    std::size_t bytes() const { return m_bytes; }

private:
    std::size_t m_bytes = 0;
};

/** @brief Throws Error naming @p what and @p bytes when GL reported an error since the last
 *         call (an allocation the driver refused: GL_OUT_OF_MEMORY). */
void checkAllocation(std::size_t bytes, const std::string& what);
/** @brief Clears GL's pending errors (earlier ones are not the next allocation's). */
void clearGlErrors();

}  // namespace gratin::gl
