#pragma once

#include <glm/vec4.hpp>
#include <optional>
#include <string>

#include "gratin/engine/core/EnumNames.h"
#include "gratin/engine/gl/Texture.h"

namespace gratin {

/** @brief How a generic node's draws combine with what the outputs hold. */
enum class Blend { None, Add, Alpha };
/** @brief The depth test of the kinds that draw meshes (Off draws in submission order). */
enum class DepthTest { Less, LessEqual, Greater, Always, Off };

/**
 * @brief The OpenGL settings every generic node carries (paper Figure 5): clear colour,
 *        blending, depth test, and how its outputs are filtered and wrapped when sampled.
 *        Saved as <settings> attributes when they differ from the kind's defaults.
 */
struct RenderSettings {
    glm::vec4 clear{0.f};
    Blend blend = Blend::None;
    DepthTest depth = DepthTest::Less;
    gl::Filter filter = gl::Filter::Linear;
    gl::Wrap wrap = gl::Wrap::ClampToEdge;
    bool operator==(const RenderSettings&) const = default;
};

/** @brief The names of the settings' values, as files write them. */
inline constexpr auto kBlendNames = enumNames<Blend>("none", "add", "alpha");
inline constexpr auto kDepthTestNames =
    enumNames<DepthTest>("less", "lequal", "greater", "always", "off");
inline constexpr auto kFilterNames = enumNames<gl::Filter>("nearest", "linear");
inline constexpr auto kWrapNames = enumNames<gl::Wrap>("clamp", "repeat", "mirror", "border");

inline const char* toString(Blend blend) {
    return kBlendNames(blend);
}
inline const char* toString(DepthTest depth) {
    return kDepthTestNames(depth);
}
inline const char* toString(gl::Filter filter) {
    return kFilterNames(filter);
}
inline const char* toString(gl::Wrap wrap) {
    return kWrapNames(wrap);
}

namespace gl {
/** @brief Sets the blend state of the current context for @p blend. */
void applyBlend(Blend blend);
/** @brief Sets the depth test of the current context for @p depth. */
void applyDepthTest(DepthTest depth);
/** @brief Sets filtering and wrapping of texture @p id (mipmapped when it has levels). */
void applySampling(const Texture2D& texture, Filter filter, Wrap wrap);
}  // namespace gl

}  // namespace gratin
