#include "gratin/nodes/VolumeProbe.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "gratin/engine/core/Graph.h"
#include "gratin/nodes/TransferFunctionNode.h"
#include "gratin/nodes/VolumeNode.h"

namespace gratin::nodes {

std::optional<VolumeHit> firstVisibleSample(const VolumeNode& node, glm::vec2 texcoord, Size size,
                                            const std::function<float(float)>& opacity) {
    const VolumeData* volume = node.volumeData();
    if (!volume || size.empty() || volume->ranges.empty()) return std::nullopt;
    // The ray as pixelRay() makes it, in index space, where the box is indexBox().
    const Camera& camera = node.camera();
    const glm::mat4 inverse =
        glm::inverse(camera.projection(float(size.width) / float(size.height)) * camera.view());
    const glm::vec2 ndc = texcoord * 2.f - 1.f;
    const glm::vec4 n = inverse * glm::vec4(ndc, -1.f, 1.f), f = inverse * glm::vec4(ndc, 1.f, 1.f);
    const glm::vec3 direction = glm::normalize(glm::vec3(f) / f.w - glm::vec3(n) / n.w);
    const glm::mat4 toIndex = glm::inverse(volume->indexToWorld());
    const glm::vec3 o = glm::vec3(toIndex * glm::vec4(camera.eye(), 1.f));
    const glm::vec3 d = glm::mat3(toIndex) * direction;
    const auto [lo, hi] = indexBox(*volume);
    float enter = 0.f, exit = 1e30f;
    for (int axis = 0; axis < 3; ++axis) {
        if (std::abs(d[axis]) < 1e-20f) {
            if (o[axis] < lo[axis] || o[axis] > hi[axis]) return std::nullopt;
            continue;
        }
        float t0 = (lo[axis] - o[axis]) / d[axis], t1 = (hi[axis] - o[axis]) / d[axis];
        if (t0 > t1) std::swap(t0, t1);
        enter = std::max(enter, t0);
        exit = std::min(exit, t1);
    }
    if (enter >= exit) return std::nullopt;
    const float voxel = std::min({volume->spacing.x, volume->spacing.y, volume->spacing.z});
    const float step = voxel / float(node.samplesPerVoxel());
    const double lowest = volume->ranges[0].x;
    const double span = std::max(volume->ranges[0].y - lowest, 1e-30);
    // An integer count, as the header's raySteps(): t += step would stall far from the eye.
    const int steps = int(std::min(std::ceil((exit - enter) / step), 100000.f));
    for (int i = 0; i <= steps; ++i) {
        const float t = enter + float(i) * step;
        const glm::vec3 index = o + t * d;
        glm::ivec3 nearest;
        for (int axis = 0; axis < 3; ++axis)
            nearest[axis] =
                std::clamp(int(std::lround(index[axis])), 0, volume->dims[std::size_t(axis)] - 1);
        const std::size_t at =
            std::size_t(nearest.x) +
            std::size_t(volume->dims[0]) *
                (std::size_t(nearest.y) + std::size_t(volume->dims[1]) * std::size_t(nearest.z));
        const double value = volume->value(at, 0);
        if (!(opacity(float((value - lowest) / span)) > 0.f)) continue;
        VolumeHit hit;
        hit.voxel = nearest;
        hit.world = camera.eye() + t * direction;
        hit.components = volume->components;
        for (int c = 0; c < volume->components; ++c) hit.values[c] = float(volume->value(at, c));
        return hit;
    }
    return std::nullopt;
}

std::function<float(float)> transferOpacity(const VolumeNode& node) {
    const auto& inputs = node.inputNames();
    const auto port = std::find(inputs.begin(), inputs.end(), "transfer");
    const Graph* graph = node.graph();
    if (graph && port != inputs.end())
        if (const auto source = graph->source(node.id(), int(port - inputs.begin())))
            if (auto* ramp =
                    dynamic_cast<const TransferFunctionNode*>(&graph->node(source->node))) {
                const std::vector<TransferPoint> points = ramp->points();
                const Parameter& window = ramp->parameters().at("window");
                const float lo = float(window.component(0)), hi = float(window.component(1));
                const float scale = float(ramp->parameters().at("opacity").component(0));
                return [=](float v) {
                    const float u =
                        std::abs(hi - lo) > 1e-12f ? (v - lo) / (hi - lo) : (v < lo ? 0.f : 1.f);
                    return evaluateTransfer(points, u).a * scale;
                };
            }
    return [](float v) { return v > 0.f ? 1.f : 0.f; };
}

}  // namespace gratin::nodes
