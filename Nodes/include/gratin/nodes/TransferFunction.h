#pragma once

#include <glm/vec4.hpp>
#include <string>
#include <vector>

namespace gratin::nodes {

/** @brief One control point of a transfer function: at a normalized value (0 = the volume's
 *         minimum, 1 its maximum), a linear RGB colour and an opacity per voxel spacing. */
struct TransferPoint {
    float position = 0.f;
    glm::vec4 color{0.f};

    bool operator==(const TransferPoint&) const = default;
};

/**
 * @brief Parses "position r g b a; position r g b a; ..." (two points or more, positions
 *        ascending in [0, 1], components in [0, 1]).
 * @throws Error saying which point is wrong and why.
 */
std::vector<TransferPoint> parseTransferPoints(const std::string& text);
/** @brief The text parseTransferPoints() reads, shortest exact numbers. */
std::string formatTransferPoints(const std::vector<TransferPoint>& points);

/** @brief The presets' names: "grey", "viridis", "ct-skin-bone". */
const std::vector<std::string>& transferPresetNames();
/** @brief The points of preset @p name (one of transferPresetNames(); throws Error otherwise). */
const std::vector<TransferPoint>& transferPreset(const std::string& name);

/** @brief The piecewise-linear value of @p points at @p position (clamped to the ends): the CPU
 *         reference of the transfer-function node's texture. */
glm::vec4 evaluateTransfer(const std::vector<TransferPoint>& points, float position);

}  // namespace gratin::nodes
