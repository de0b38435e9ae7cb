#pragma once

#include <QColor>
#include <array>

#include "gratin/engine/core/EnumNames.h"
#include "gratin/engine/core/RasterMetadata.h"

namespace gratin::workbench {

/** @brief What the viewer shows of a texture's four channels. */
enum class Channel { Rgb, Red, Green, Blue, Alpha, Luminance };
/** @brief How scene-referred values are brought into [0, 1] before the display transfer. */
enum class ToneOperator { Clamp, Reinhard, Aces };

/**
 * @brief How a texture is turned into display pixels: exposure, tone operator, then sRGB or a
 *        gamma; or, for scalar data, false colour over a value range. The viewer's shader
 *        (textureDisplay.glsl) and toneMap() below compute the same thing.
 */
struct ViewSettings {
    Channel channel = Channel::Rgb;
    ToneOperator toneOperator = ToneOperator::Clamp;
    float exposure = 0.f;  ///< stops: values are multiplied by 2^exposure
    bool srgb = true;      ///< sRGB transfer; else 1/gamma
    float gamma = 2.2f;
    bool falseColour = false;  ///< the selected channel (luminance for RGB) through a colour map
    float rangeMin = 0.f;      ///< value shown at the bottom of the colour map
    float rangeMax = 1.f;      ///< value shown at the top
    int level = 0;             ///< mipmap level shown (pyramid outputs)
    bool operator==(const ViewSettings&) const = default;
};

using Rgba = std::array<float, 4>;

/** @brief The display value of a texel (what the viewer draws), each channel in [0, 1]. */
Rgba toneMap(const Rgba& texel, const ViewSettings& settings);

/**
 * @brief How a node's thumbnail shows an output: the defaults, except for data whose valid range
 *        is not [0, 1] (a DEM's elevations in metres, which would be a white square), shown in
 *        false colour over that range.
 */
ViewSettings thumbnailSettings(const RasterMetadata* metadata);

/** @brief The colour map of false colour (dark blue, blue, cyan, yellow, red) at t in [0, 1]. */
QColor falseColourAt(float t);
/** @brief Stops of the colour map, evenly spaced: the shader and the colour bar use the same. */
inline constexpr std::array<std::array<float, 3>, 5> kFalseColourStops{{
    {0.05f, 0.03f, 0.30f},
    {0.10f, 0.35f, 0.95f},
    {0.15f, 0.85f, 0.80f},
    {0.98f, 0.90f, 0.15f},
    {0.80f, 0.08f, 0.05f},
}};

/** @brief The names the viewer's menus show. */
inline constexpr auto kChannelNames = enumNames<Channel>("RGB", "R", "G", "B", "A", "Luminance");
inline constexpr auto kToneOperatorNames =
    enumNames<ToneOperator>("Clamp", "Reinhard", "Filmic (ACES fit)");
inline const char* toString(Channel channel) {
    return kChannelNames(channel);
}
inline const char* toString(ToneOperator op) {
    return kToneOperatorNames(op);
}

}  // namespace gratin::workbench
