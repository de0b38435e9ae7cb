#include "gratin/nodes/TransferFunction.h"

#include <cmath>
#include <map>
#include <sstream>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Text.h"
#include "gratin/engine/io/ImageFile.h"

namespace gratin::nodes {
namespace {

/** An sRGB 8-bit colour (as colour maps are published) to linear RGB, the engine's space. */
glm::vec4 srgb(int r, int g, int b, float alpha) {
    return {srgbToLinear(float(r) / 255.f), srgbToLinear(float(g) / 255.f),
            srgbToLinear(float(b) / 255.f), alpha};
}

}  // namespace

std::vector<TransferPoint> parseTransferPoints(const std::string& text) {
    std::vector<TransferPoint> points;
    std::istringstream all(text);
    std::string item;
    while (std::getline(all, item, ';')) {
        std::istringstream words(item);
        std::string word;
        std::vector<float> values;
        const std::string which = "transfer point " + std::to_string(points.size() + 1);
        while (words >> word) {
            double v = 0.0;
            if (!parseDouble(word.c_str(), v) || !std::isfinite(v))
                throw Error(which + ": '" + word + "' is not a number");
            values.push_back(float(v));
        }
        if (values.empty()) continue;  // a blank item, as after a last ';'
        if (values.size() != 5)
            throw Error(which + " has " + std::to_string(values.size()) +
                        " numbers; each point is 'position r g b a'");
        for (float v : values)
            if (v < 0.f || v > 1.f)
                throw Error(which + ": every number is between 0 and 1, not " + formatFloat(v));
        if (!points.empty() && values[0] < points.back().position)
            throw Error(which + " is at " + formatFloat(values[0]) + ", before the point " +
                        "before it (" + formatFloat(points.back().position) + "): positions go up");
        points.push_back({values[0], {values[1], values[2], values[3], values[4]}});
    }
    if (points.size() < 2)
        throw Error("a transfer function needs two points or more ('position r g b a; ...')");
    return points;
}

std::string formatTransferPoints(const std::vector<TransferPoint>& points) {
    std::string text;
    for (const TransferPoint& p : points) {
        if (!text.empty()) text += "; ";
        text += formatFloat(p.position) + " " + formatFloat(p.color.r) + " " +
                formatFloat(p.color.g) + " " + formatFloat(p.color.b) + " " +
                formatFloat(p.color.a);
    }
    return text;
}

const std::vector<std::string>& transferPresetNames() {
    static const std::vector<std::string> names = {"grey", "viridis", "ct-skin-bone"};
    return names;
}

const std::vector<TransferPoint>& transferPreset(const std::string& name) {
    static const std::map<std::string, std::vector<TransferPoint>> presets = {
        // Brighter and more opaque with the value.
        {"grey", {{0.f, {0.f, 0.f, 0.f, 0.f}}, {1.f, {1.f, 1.f, 1.f, 0.25f}}}},
        // Matplotlib's viridis at 0, 1/4, 1/2, 3/4 and 1 (#440154, #3b528b, #21918c, #5ec962,
        // #fde725), linear between; opacity rising with the value.
        {"viridis",
         {{0.f, srgb(0x44, 0x01, 0x54, 0.f)},
          {0.25f, srgb(0x3b, 0x52, 0x8b, 0.05f)},
          {0.5f, srgb(0x21, 0x91, 0x8c, 0.1f)},
          {0.75f, srgb(0x5e, 0xc9, 0x62, 0.15f)},
          {1.f, srgb(0xfd, 0xe7, 0x25, 0.2f)}}},
        // CT: faint skin, opaque bone. Placed for the shared 'headsq' CT (0 to 3926; skin near
        // 500, bone from 1150, VTK's Medical examples' iso-values); 'window' moves them.
        {"ct-skin-bone",
         {{0.f, srgb(0, 0, 0, 0.f)},
          {0.1f, srgb(230, 160, 130, 0.f)},
          {0.13f, srgb(230, 160, 130, 0.06f)},
          {0.25f, srgb(230, 160, 130, 0.02f)},
          {0.28f, srgb(255, 250, 235, 0.f)},
          {0.32f, srgb(255, 250, 235, 0.7f)},
          {1.f, srgb(255, 255, 255, 0.9f)}}}};
    const auto it = presets.find(name);
    if (it == presets.end()) throw Error("no transfer-function preset '" + name + "'");
    return it->second;
}

glm::vec4 evaluateTransfer(const std::vector<TransferPoint>& points, float position) {
    if (points.empty()) return glm::vec4(0.f);
    // As the node's shader: the first colour up to the first point, the last from the last.
    if (position >= points.back().position) return points.back().color;
    if (position <= points.front().position) return points.front().color;
    for (std::size_t i = 1; i < points.size(); ++i) {
        const TransferPoint& a = points[i - 1];
        const TransferPoint& b = points[i];
        if (position > b.position) continue;
        const float span = b.position - a.position;
        const float t = span > 0.f ? (position - a.position) / span : 1.f;
        return a.color + (b.color - a.color) * t;
    }
    return points.back().color;
}

}  // namespace gratin::nodes
