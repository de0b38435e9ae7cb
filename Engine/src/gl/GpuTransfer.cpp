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

VolumeFormat volumeFormat(const VolumeData& volume) {
    static constexpr GLenum kPixelFormats[] = {GL_RED, GL_RG, GL_RGB, GL_RGBA};
    // Per kind of storage, the 1- to 4-component internal formats.
    static constexpr GLenum kUnorm8[] = {GL_R8, GL_RG8, GL_RGB8, GL_RGBA8};
    static constexpr GLenum kSnorm8[] = {GL_R8_SNORM, GL_RG8_SNORM, GL_RGB8_SNORM, GL_RGBA8_SNORM};
    static constexpr GLenum kUnorm16[] = {GL_R16, GL_RG16, GL_RGB16, GL_RGBA16};
    static constexpr GLenum kSnorm16[] = {GL_R16_SNORM, GL_RG16_SNORM, GL_RGB16_SNORM,
                                          GL_RGBA16_SNORM};
    static constexpr GLenum kFloat32[] = {GL_R32F, GL_RG32F, GL_RGB32F, GL_RGBA32F};
    const int c = std::clamp(volume.components, 1, 4) - 1;
    VolumeFormat format;
    format.pixelFormat = kPixelFormats[c];
    auto reaches = [&](double lowest) {  // SNORM cannot tell the type's minimum from the next
        if (!volume.ranges.empty())
            return std::any_of(volume.ranges.begin(), volume.ranges.end(),
                               [&](const glm::dvec2& r) { return r.x == lowest; });
        const std::size_t count = volume.voxelCount() * std::size_t(volume.components);
        for (std::size_t i = 0; i < count; ++i)
            if (volume.element(i) == lowest) return true;
        return false;
    };
    auto normalized = [&](const GLenum* formats, GLenum type, float scale, std::size_t bytes) {
        format.internalFormat = formats[c];
        format.pixelType = type;
        format.valueScale = scale;
        format.bytesPerVoxel = bytes * std::size_t(c + 1);
    };
    switch (volume.type) {
        case VoxelType::UInt8:
            normalized(kUnorm8, GL_UNSIGNED_BYTE, 255.f, 1);
            return format;
        case VoxelType::UInt16:
            normalized(kUnorm16, GL_UNSIGNED_SHORT, 65535.f, 2);
            return format;
        case VoxelType::Int8:
            if (reaches(-128.0)) break;
            normalized(kSnorm8, GL_BYTE, 127.f, 1);
            return format;
        case VoxelType::Int16:
            if (reaches(-32768.0)) break;
            normalized(kSnorm16, GL_SHORT, 32767.f, 2);
            return format;
        case VoxelType::Float32:
            normalized(kFloat32, GL_FLOAT, 1.f, 4);
            return format;
        case VoxelType::UInt32:
        case VoxelType::Int32:
        case VoxelType::Float64:
            break;
    }
    normalized(kFloat32, GL_FLOAT, 1.f, 4);
    format.converted = true;
    return format;
}

const char* formatName(GLenum internalFormat) {
    switch (internalFormat) {
        case GL_R8:
            return "R8";
        case GL_RG8:
            return "RG8";
        case GL_RGB8:
            return "RGB8";
        case GL_RGBA8:
            return "RGBA8";
        case GL_R8_SNORM:
            return "R8_SNORM";
        case GL_RG8_SNORM:
            return "RG8_SNORM";
        case GL_RGB8_SNORM:
            return "RGB8_SNORM";
        case GL_RGBA8_SNORM:
            return "RGBA8_SNORM";
        case GL_R16:
            return "R16";
        case GL_RG16:
            return "RG16";
        case GL_RGB16:
            return "RGB16";
        case GL_RGBA16:
            return "RGBA16";
        case GL_R16_SNORM:
            return "R16_SNORM";
        case GL_RG16_SNORM:
            return "RG16_SNORM";
        case GL_RGB16_SNORM:
            return "RGB16_SNORM";
        case GL_RGBA16_SNORM:
            return "RGBA16_SNORM";
        case GL_R32F:
            return "R32F";
        case GL_RG32F:
            return "RG32F";
        case GL_RGB32F:
            return "RGB32F";
        case GL_RGBA32F:
            return "RGBA32F";
        default:
            return "?";
    }
}

Texture3D uploadVolume(const VolumeData& volume, const VolumeFormat& format) {
    checkVolume(volume);
    const auto& d = volume.dims;
    const int limit = max3DTextureSize();
    if (std::max({d[0], d[1], d[2]}) > limit)
        throw Error("volume " + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" +
                    std::to_string(d[2]) + " is larger than this GPU's 3D textures: " +
                    std::to_string(limit) + " voxels a side at most (GL_MAX_3D_TEXTURE_SIZE)");
    const std::size_t bytes = volume.voxelCount() * format.bytesPerVoxel;
    if (epoxy_has_gl_extension("GL_NVX_gpu_memory_info")) {
        GLint freeKiB = 0;  // NVIDIA says what is free; elsewhere the allocation itself tells
        glGetIntegerv(GL_GPU_MEMORY_INFO_CURRENT_AVAILABLE_VIDMEM_NVX, &freeKiB);
        if (freeKiB > 0 && bytes / 1024 > std::size_t(freeKiB))
            throw Error("volume " + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" +
                        std::to_string(d[2]) + " needs " + std::to_string(bytes >> 20) +
                        " MiB of GPU memory; " + std::to_string(freeKiB >> 10) + " MiB are free");
    }
    Texture3D texture(d[0], d[1], d[2], format.internalFormat, bytes);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (format.converted) {
        const std::size_t count = volume.voxelCount() * std::size_t(volume.components);
        std::vector<float> values(count);
        for (std::size_t i = 0; i < count; ++i) values[i] = float(volume.element(i));
        glTextureSubImage3D(texture.id(), 0, 0, 0, 0, d[0], d[1], d[2], format.pixelFormat,
                            GL_FLOAT, values.data());
    } else {
        glTextureSubImage3D(texture.id(), 0, 0, 0, 0, d[0], d[1], d[2], format.pixelFormat,
                            format.pixelType, volume.voxels.data());
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    ++g_uploads;
    g_bytes += bytes;
    return texture;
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
