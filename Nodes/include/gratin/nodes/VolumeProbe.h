#pragma once

#include <functional>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <optional>

#include "gratin/engine/core/Size.h"

namespace gratin::nodes {

class VolumeNode;

/** @brief Where a pixel's ray first meets something drawn, and the volume's values there. */
struct VolumeHit {
    glm::ivec3 voxel{0};  ///< the nearest voxel's index
    glm::vec3 world{0.f};
    glm::vec4 values{0.f};  ///< the voxel's original values, one per component
    int components = 1;
};

/**
 * @brief What a pixel probe shows of a volume node beside the composited colour: marching the
 *        ray of pixel @p texcoord ([0, 1]², as the header's pixelRay() for an output of @p size)
 *        through the node's voxels on the CPU, at the node's step, the first sample whose
 *        @p opacity (of the normalized value) is above zero. nullopt when the ray misses the
 *        box or nothing along it is visible, or the node has no volume yet.
 */
std::optional<VolumeHit> firstVisibleSample(const VolumeNode& node, glm::vec2 texcoord, Size size,
                                            const std::function<float(float)>& opacity);

/** @brief The opacity of the transfer-function node feeding @p node's "transfer" input (its
 *         window and opacity parameters included); with none, any value above the minimum. */
std::function<float(float)> transferOpacity(const VolumeNode& node);

}  // namespace gratin::nodes
