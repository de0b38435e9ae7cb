#include "gratin/engine/gl/GpuTransfer.h"

#include <algorithm>
#include <atomic>

#include "gratin/engine/core/Error.h"

namespace gratin::gl {
namespace {

std::atomic<std::uint64_t> g_uploads{0};
std::atomic<std::uint64_t> g_readbacks{0};
std::atomic<std::uint64_t> g_bytes{0};

/** Rows in reverse order: top-first (images) <-> bottom-first (GL). */
std::vector<float> flipRows(const std::vector<float>& pixels, int width, int height) {
    std::vector<float> out(pixels.size());
    const std::size_t row = std::size_t(width) * 4;
    for (int y = 0; y < height; ++y)
        std::copy_n(pixels.begin() + std::ptrdiff_t(std::size_t(y) * row), row,
                    out.begin() + std::ptrdiff_t(std::size_t(height - 1 - y) * row));
    return out;
}

}  // namespace

Texture2D uploadImage(const Image& image) {
    Texture2D texture(image.width, image.height);
    uploadImage(texture, image);
    return texture;
}

void uploadImage(Texture2D& texture, const Image& image) {
    if (texture.width() != image.width || texture.height() != image.height)
        throw Error("upload of a " + std::to_string(image.width) + "x" +
                    std::to_string(image.height) + " image into a " +
                    std::to_string(texture.width()) + "x" + std::to_string(texture.height()) +
                    " texture");
    const std::vector<float> rows = flipRows(image.pixels, image.width, image.height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTextureSubImage2D(texture.id(), 0, 0, 0, image.width, image.height, GL_RGBA, GL_FLOAT,
                        rows.data());
    if (texture.levels() > 1) glGenerateTextureMipmap(texture.id());
    ++g_uploads;
    g_bytes += rows.size() * sizeof(float);
}

void replaceImage(Texture2D& texture, const Image& image) {
    if (texture && texture.width() == image.width && texture.height() == image.height)
        uploadImage(texture, image);
    else
        texture = uploadImage(image);
}

Image readbackImage(const Texture2D& texture, int level) {
    const int width = std::max(1, texture.width() >> level);
    const int height = std::max(1, texture.height() >> level);
    std::vector<float> rows(std::size_t(width) * std::size_t(height) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glGetTextureImage(texture.id(), level, GL_RGBA, GL_FLOAT, GLsizei(rows.size() * sizeof(float)),
                      rows.data());
    Image image;
    image.width = width;
    image.height = height;
    image.pixels = flipRows(rows, width, height);
    ++g_readbacks;
    g_bytes += rows.size() * sizeof(float);
    return image;
}

std::array<float, 4> readbackTexel(const Texture2D& texture, int x, int y, int level) {
    std::array<float, 4> texel{};
    glGetTextureSubImage(texture.id(), level, x, y, 0, 1, 1, 1, GL_RGBA, GL_FLOAT,
                         GLsizei(sizeof texel), texel.data());
    ++g_readbacks;
    g_bytes += sizeof texel;
    return texel;
}

TransferStats transferStats() {
    return {g_uploads.load(), g_readbacks.load(), g_bytes.load()};
}

void resetTransferStats() {
    g_uploads = 0;
    g_readbacks = 0;
    g_bytes = 0;
}

}  // namespace gratin::gl
