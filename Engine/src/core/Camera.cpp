#include "gratin/engine/core/Camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <sstream>

#include "gratin/engine/core/Text.h"

namespace gratin {

glm::vec3 Camera::eye() const {
    const glm::vec3 direction(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                              std::sin(pitch));
    return target + distance * direction;
}

glm::mat4 Camera::view() const {
    return glm::lookAt(eye(), target, glm::vec3(0.f, 0.f, 1.f));
}

glm::mat4 Camera::projection(float aspect) const {
    return glm::perspective(glm::radians(fovY), aspect, distance * 0.01f, distance * 100.f);
}

void Camera::orbit(float dYaw, float dPitch) {
    yaw += dYaw;
    pitch = std::clamp(pitch + dPitch, -kMaxPitch, kMaxPitch);
}

void Camera::pan(float dx, float dy) {
    const float visible = 2.f * distance * std::tan(glm::radians(fovY) * 0.5f);
    const glm::mat4 v = view();
    const glm::vec3 right(v[0][0], v[1][0], v[2][0]);
    const glm::vec3 up(v[0][1], v[1][1], v[2][1]);
    target += visible * (dx * right + dy * up);
}

void Camera::zoom(float factor) {
    distance = std::max(distance * factor, 1e-4f);
}

void Camera::fit(glm::vec3 lo, glm::vec3 hi) {
    target = 0.5f * (lo + hi);
    const float radius = std::max(0.5f * glm::length(hi - lo), 1e-4f);
    distance = radius / std::sin(glm::radians(fovY) * 0.5f);
}

std::string Camera::format() const {
    return formatFloat(target.x) + " " + formatFloat(target.y) + " " + formatFloat(target.z) + " " +
           formatFloat(distance) + " " + formatFloat(yaw) + " " + formatFloat(pitch) + " " +
           formatFloat(fovY);
}

std::optional<Camera> Camera::parse(const std::string& text) {
    std::istringstream in(text);
    float v[7];
    std::string token;
    for (float& x : v)
        if (!(in >> token) || !parseFloat(token.c_str(), x)) return std::nullopt;
    if (in >> token || v[3] <= 0.f || v[6] <= 0.f || v[6] >= 180.f) return std::nullopt;
    Camera c;
    c.target = {v[0], v[1], v[2]};
    c.distance = v[3];
    c.yaw = v[4];
    c.pitch = std::clamp(v[5], -kMaxPitch, kMaxPitch);
    c.fovY = v[6];
    return c;
}

}  // namespace gratin
