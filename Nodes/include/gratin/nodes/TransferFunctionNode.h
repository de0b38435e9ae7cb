#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gratin/engine/library/PluginNode.h"
#include "gratin/nodes/TransferFunction.h"

namespace gratin::nodes {

/**
 * @brief A transfer function as an image: a piecewise-linear colour and opacity ramp drawn
 *        into a resolution x 1 RGBA32F texture, texel i holding the ramp at i / (resolution -
 *        1). It travels on an edge like every image, so one ramp may colour several volumes,
 *        the viewer shows it, and a generic image node may make or change one. The volume
 *        kind's `transferAt(sampler, v)` reads it exactly at the texel centres.
 *
 * The points come from a preset or the "points" setting (preset "custom"); the "window"
 * parameter (keyframable) places the ramp's [0, 1] at [window.x, window.y] of the volume's
 * normalized values, and "opacity" scales every point's opacity.
 */
class TransferFunctionNode final : public PluginNode {
public:
    static constexpr const char* kTypeId = "gratin.transfer-function";
    static constexpr int kVersion = 1;
    static constexpr int kMaxPoints = 64;
    static std::shared_ptr<NodeHandle> makeHandle();

    explicit TransferFunctionNode(const NodeHandle& handle);

    /** @brief The points drawn: the preset's, or the "points" setting's for "custom". */
    const std::vector<TransferPoint>& points() const;
    /** @brief "grey", "viridis", "ct-skin-bone" or "custom". */
    void setPreset(const std::string& preset);
    /** @brief Parses and keeps @p text (used when the preset is "custom"); throws Error. */
    void setPointsText(const std::string& text);
    void setResolution(int texels);

    void init() override;
    void apply() override;
    void clean() override;

private:
    std::string m_preset = "grey";
    std::vector<TransferPoint> m_points;  ///< the "points" setting
    int m_resolution = 256;
    gl::Program m_program{gl::NoCreate};
};

}  // namespace gratin::nodes
