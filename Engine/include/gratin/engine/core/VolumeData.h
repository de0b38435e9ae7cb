#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <utility>
#include <vector>

#include "gratin/engine/core/EnumNames.h"

namespace gratin {

/** @brief The scalar type of a volume's voxels, as the file stores them. */
enum class VoxelType { UInt8, Int8, UInt16, Int16, UInt32, Int32, Float32, Float64 };
inline constexpr auto kVoxelTypeNames = enumNames<VoxelType>(
    "uint8", "int8", "uint16", "int16", "uint32", "int32", "float32", "float64");
inline const char* toString(VoxelType type) {
    return kVoxelTypeNames(type);
}
/** @brief Bytes of one component of @p type. */
std::size_t byteSize(VoxelType type);

/**
 * @brief A volume on the CPU (a regular grid of voxels with 1 to 4 components): what the volume
 *        reader produces and the volume kind uploads once into a 3D texture. No GL here.
 *
 * Voxel (i, j, k), its centre, lies at `origin + direction * (spacing * (i, j, k))` in world
 * units (VTK's convention: the box spans the voxel centres, see indexBox()). Voxels are stored i
 * fastest, then j, then k, components interleaved, in the machine's byte order.
 */
struct VolumeData {
    std::array<int, 3> dims{0, 0, 0};
    int components = 1;
    VoxelType type = VoxelType::UInt8;
    std::vector<std::uint8_t> voxels;
    glm::vec3 spacing{1.f};
    glm::vec3 origin{0.f};
    glm::mat3 direction{1.f};  ///< columns: the world directions of i, j and k (orthonormal)
    std::string arrayName;     ///< the array these voxels are (a file may hold several)
    std::vector<std::string> arrayNames;  ///< every array of the file, to choose another
    /** @brief The original (min, max) of each component, as the file's values; see
     *         computeRanges(). */
    std::vector<glm::dvec2> ranges;

    std::size_t voxelCount() const {
        return std::size_t(dims[0]) * std::size_t(dims[1]) * std::size_t(dims[2]);
    }
    /** @brief The bytes voxels must hold for the dimensions, components and type. */
    std::size_t expectedBytes() const {
        return voxelCount() * std::size_t(components) * byteSize(type);
    }
    /** @brief Component @p component of voxel number @p voxel (i + dims[0] * (j + dims[1] * k)),
     *         as the original value. */
    double value(std::size_t voxel, int component = 0) const {
        return element(voxel * std::size_t(components) + std::size_t(component));
    }
    /** @brief The @p index-th stored value (components interleaved), as the original value. */
    double element(std::size_t index) const;
    /** @brief Voxel index (i, j, k) to world position (homogeneous). */
    glm::mat4 indexToWorld() const;
};

/** @brief Throws Error unless @p volume can be drawn: positive dimensions, 1 to 4 components,
 *         voxels of exactly the expected size, positive finite spacing, an invertible
 *         direction. */
void checkVolume(const VolumeData& volume);

/** @brief Fills @p volume.ranges with each component's smallest and largest value (NaNs
 *         skipped; (0, 0) when every value is NaN). */
void computeRanges(VolumeData& volume);

/** @brief The box drawn, in voxel indices: the voxel centres, 0 to n - 1 on each axis (VTK's
 *         convention), except an axis of one voxel, which is that voxel's thickness (-0.5 to
 *         0.5) so that a single slice is still drawn. */
std::pair<glm::vec3, glm::vec3> indexBox(const VolumeData& volume);

/** @brief The axis-aligned world bounds of indexBox(). */
std::pair<glm::vec3, glm::vec3> bounds(const VolumeData& volume);

/** @brief "64x64x93 int16, 1 component, spacing (3.2, 3.2, 1.5), range 0 to 3926". */
std::string describeVolume(const VolumeData& volume);

}  // namespace gratin
