#include "viewer/ViewSettings.h"

#include <algorithm>
#include <cmath>

namespace gratin::workbench {

namespace {

float luminance(const Rgba& c) {
    return 0.2126f * c[0] + 0.7152f * c[1] + 0.0722f * c[2];  // Rec. 709 weights
}

float toneOperator(float x, ToneOperator op) {
    x = std::max(x, 0.f);
    switch (op) {
        case ToneOperator::Clamp:
            return std::min(x, 1.f);
        case ToneOperator::Reinhard:
            return x / (1.f + x);
        case ToneOperator::Aces:  // Narkowicz's fit of the ACES filmic curve
            return std::clamp((x * (2.51f * x + 0.03f)) / (x * (2.43f * x + 0.59f) + 0.14f), 0.f,
                              1.f);
    }
    return x;
}

float displayTransfer(float x, const ViewSettings& s) {
    if (s.srgb) return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.f / 2.4f) - 0.055f;
    return std::pow(x, 1.f / std::max(s.gamma, 1e-3f));
}

std::array<float, 3> colourMap(float t) {
    t = std::clamp(t, 0.f, 1.f) * float(kFalseColourStops.size() - 1);
    const int i = std::min(int(t), int(kFalseColourStops.size()) - 2);
    const float f = t - float(i);
    std::array<float, 3> out{};
    for (int c = 0; c < 3; ++c)
        out[std::size_t(c)] = kFalseColourStops[std::size_t(i)][std::size_t(c)] * (1.f - f) +
                              kFalseColourStops[std::size_t(i + 1)][std::size_t(c)] * f;
    return out;
}

}  // namespace

Rgba toneMap(const Rgba& texel, const ViewSettings& s) {
    const float channelValue = [&] {
        switch (s.channel) {
            case Channel::Red:
                return texel[0];
            case Channel::Green:
                return texel[1];
            case Channel::Blue:
                return texel[2];
            case Channel::Alpha:
                return texel[3];
            case Channel::Rgb:
            case Channel::Luminance:
                return luminance(texel);
        }
        return 0.f;
    }();
    if (s.falseColour) {
        const float t = (channelValue - s.rangeMin) / std::max(s.rangeMax - s.rangeMin, 1e-20f);
        const auto c = colourMap(t);
        return {c[0], c[1], c[2], 1.f};
    }
    const float scale = std::exp2(s.exposure);
    Rgba out{};
    for (int c = 0; c < 3; ++c) {
        const float v = s.channel == Channel::Rgb ? texel[std::size_t(c)] : channelValue;
        out[std::size_t(c)] = displayTransfer(toneOperator(v * scale, s.toneOperator), s);
    }
    out[3] = 1.f;
    return out;
}

ViewSettings thumbnailSettings(const RasterMetadata* metadata) {
    ViewSettings settings;
    if (!metadata || (metadata->minValue == 0.0 && metadata->maxValue == 1.0)) return settings;
    if (!(metadata->maxValue > metadata->minValue)) return settings;
    settings.channel = Channel::Red;
    settings.falseColour = true;
    settings.rangeMin = float(metadata->minValue);
    settings.rangeMax = float(metadata->maxValue);
    return settings;
}

QColor falseColourAt(float t) {
    const auto c = colourMap(t);
    return QColor::fromRgbF(c[0], c[1], c[2]);
}

}  // namespace gratin::workbench
