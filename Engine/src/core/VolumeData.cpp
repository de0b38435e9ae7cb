#include "gratin/engine/core/VolumeData.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <limits>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Text.h"

namespace gratin {
namespace {

template <class T>
double read(const std::uint8_t* bytes) {
    T value;
    std::memcpy(&value, bytes, sizeof value);
    return double(value);
}

std::string vectorText(const glm::vec3& v) {
    return "(" + formatFloat(v.x) + ", " + formatFloat(v.y) + ", " + formatFloat(v.z) + ")";
}

}  // namespace

std::size_t byteSize(VoxelType type) {
    switch (type) {
        case VoxelType::UInt8:
        case VoxelType::Int8:
            return 1;
        case VoxelType::UInt16:
        case VoxelType::Int16:
            return 2;
        case VoxelType::UInt32:
        case VoxelType::Int32:
        case VoxelType::Float32:
            return 4;
        case VoxelType::Float64:
            return 8;
    }
    return 1;
}

double VolumeData::element(std::size_t index) const {
    const std::uint8_t* at = voxels.data() + index * byteSize(type);
    switch (type) {
        case VoxelType::UInt8:
            return read<std::uint8_t>(at);
        case VoxelType::Int8:
            return read<std::int8_t>(at);
        case VoxelType::UInt16:
            return read<std::uint16_t>(at);
        case VoxelType::Int16:
            return read<std::int16_t>(at);
        case VoxelType::UInt32:
            return read<std::uint32_t>(at);
        case VoxelType::Int32:
            return read<std::int32_t>(at);
        case VoxelType::Float32:
            return read<float>(at);
        case VoxelType::Float64:
            return read<double>(at);
    }
    return 0.0;
}

glm::mat4 VolumeData::indexToWorld() const {
    glm::mat4 m(1.f);
    for (int axis = 0; axis < 3; ++axis) m[axis] = glm::vec4(direction[axis] * spacing[axis], 0.f);
    m[3] = glm::vec4(origin, 1.f);
    return m;
}

void checkVolume(const VolumeData& volume) {
    const auto& d = volume.dims;
    if (d[0] <= 0 || d[1] <= 0 || d[2] <= 0)
        throw Error("volume dimensions " + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" +
                    std::to_string(d[2]) + " are not all positive");
    std::size_t bytes = byteSize(volume.type);
    for (int n : {d[0], d[1], d[2], volume.components})
        if (__builtin_mul_overflow(bytes, std::size_t(n), &bytes))
            throw Error("volume " + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" +
                        std::to_string(d[2]) + " is too large to address");
    if (volume.components < 1 || volume.components > 4)
        throw Error("a volume has 1 to 4 components, not " + std::to_string(volume.components));
    if (volume.voxels.size() != volume.expectedBytes())
        throw Error("volume " + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" +
                    std::to_string(d[2]) + " of " + std::to_string(volume.components) + " " +
                    toString(volume.type) + " needs " + std::to_string(volume.expectedBytes()) +
                    " bytes, has " + std::to_string(volume.voxels.size()));
    for (int axis = 0; axis < 3; ++axis)
        if (!(volume.spacing[axis] > 0.f) || !std::isfinite(volume.spacing[axis]))
            throw Error("volume spacing " + vectorText(volume.spacing) +
                        " is not positive and finite");
    const float det = glm::determinant(volume.direction);
    if (!std::isfinite(det) || std::abs(det) < 1e-6f)
        throw Error("the volume's direction matrix is not invertible");
}

void computeRanges(VolumeData& volume) {
    volume.ranges.assign(std::size_t(volume.components), glm::dvec2(0.0));
    const std::size_t count = volume.voxelCount();
    for (int c = 0; c < volume.components; ++c) {
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (std::size_t v = 0; v < count; ++v) {
            const double x = volume.value(v, c);
            if (std::isnan(x)) continue;
            lo = std::min(lo, x);
            hi = std::max(hi, x);
        }
        if (lo <= hi) volume.ranges[std::size_t(c)] = {lo, hi};
    }
}

std::pair<glm::vec3, glm::vec3> indexBox(const VolumeData& volume) {
    glm::vec3 lo, hi;
    for (int axis = 0; axis < 3; ++axis) {
        const int n = volume.dims[std::size_t(axis)];
        lo[axis] = n > 1 ? 0.f : -0.5f;
        hi[axis] = n > 1 ? float(n - 1) : 0.5f;
    }
    return {lo, hi};
}

std::pair<glm::vec3, glm::vec3> bounds(const VolumeData& volume) {
    const glm::mat4 toWorld = volume.indexToWorld();
    const auto [first, last] = indexBox(volume);
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-lo);
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 index((corner & 1) ? last.x : first.x, (corner & 2) ? last.y : first.y,
                              (corner & 4) ? last.z : first.z);
        const glm::vec3 p = glm::vec3(toWorld * glm::vec4(index, 1.f));
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    return {lo, hi};
}

std::string describeVolume(const VolumeData& volume) {
    const auto& d = volume.dims;
    std::string text = std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" +
                       std::to_string(d[2]) + " " + toString(volume.type) + ", " +
                       std::to_string(volume.components) +
                       (volume.components == 1 ? " component" : " components");
    if (!volume.arrayName.empty()) text += " '" + volume.arrayName + "'";
    text += ", spacing " + vectorText(volume.spacing);
    for (std::size_t c = 0; c < volume.ranges.size(); ++c)
        text += (c == 0 ? ", range " : ", ") + formatFloat(volume.ranges[c].x) + " to " +
                formatFloat(volume.ranges[c].y);
    return text;
}

}  // namespace gratin
