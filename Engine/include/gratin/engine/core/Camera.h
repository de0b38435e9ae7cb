#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string>

namespace gratin {

/**
 * @brief A trackball camera orbiting a target, z up (height fields and terrain stand on the
 *        xy plane). It belongs to a node and is saved with it; the headless render uses it.
 */
struct Camera {
    /** @brief The largest |pitch|: pi/2 - 0.01, so the view never flips over the pole. */
    static constexpr float kMaxPitch = 1.5607964f;

    glm::vec3 target{0.f};
    float distance = 3.f;
    float yaw = 0.6f;    ///< radians around z, 0 = looking along -x
    float pitch = 0.5f;  ///< radians above the xy plane, clamped to just under +-pi/2
    float fovY = 45.f;   ///< vertical field of view, degrees

    glm::vec3 eye() const;
    glm::mat4 view() const;
    /** @brief Perspective for @p aspect (width / height); near and far follow the distance. */
    glm::mat4 projection(float aspect) const;

    /** @brief Turns around the target (radians). */
    void orbit(float dYaw, float dPitch);
    /** @brief Moves the target in the view plane by fractions of the visible height. */
    void pan(float dx, float dy);
    /** @brief Multiplies the distance (< 1 comes closer). */
    void zoom(float factor);
    /** @brief Frames the box [@p lo, @p hi]: target its centre, distance so it fits the view. */
    void fit(glm::vec3 lo, glm::vec3 hi);

    /** @brief "tx ty tz distance yaw pitch fov", shortest exact text. */
    std::string format() const;
    /** @brief Parses format()'s text; nullopt when it is not 7 finite numbers with distance > 0. */
    static std::optional<Camera> parse(const std::string& text);

    bool operator==(const Camera&) const = default;
};

}  // namespace gratin
