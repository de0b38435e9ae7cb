#pragma once

#include <optional>
#include <string>
#include <vector>

#include "gratin/engine/core/EnumNames.h"

namespace gratin {

/** @brief How a curve goes from one key to the next. */
enum class Interpolation {
    Step,     ///< holds the key's value until the next key
    Linear,   ///< straight line to the next key
    Hermite,  ///< cubic Hermite: this key's right tangent, the next key's left tangent (slopes)
    Bezier,   ///< cubic Bézier in (time, value) through this key's right and the next key's left
              ///< handle
};

/** @brief What a curve does before its first key or after its last one. */
enum class Extrapolation {
    Constant,          ///< the end key's value
    Linear,            ///< continues with the slope at the end key
    Repeat,            ///< the keyed range again and again
    RepeatWithOffset,  ///< repeats, shifted each cycle by (last value - first value)
    Mirror,            ///< the keyed range forward, then backward, and so on
};

/** @brief The names files write. */
inline constexpr auto kInterpolationNames =
    enumNames<Interpolation>("step", "linear", "hermite", "bezier");
inline constexpr auto kExtrapolationNames =
    enumNames<Extrapolation>("constant", "linear", "repeat", "repeat-offset", "mirror");
inline const char* toString(Interpolation interpolation) {
    return kInterpolationNames(interpolation);
}
inline const char* toString(Extrapolation extrapolation) {
    return kExtrapolationNames(extrapolation);
}

/** @brief A Bézier handle, relative to its key: (time offset, value offset). */
struct Handle {
    double dt = 0.0;
    double dv = 0.0;
    bool operator==(const Handle&) const = default;
};

/** @brief One key of a curve. The interpolation applies from this key to the next one. */
struct Keyframe {
    double time = 0.0;  ///< seconds
    double value = 0.0;
    Interpolation interpolation = Interpolation::Linear;
    double leftTangent = 0.0;   ///< Hermite slope arriving at this key (value per second)
    double rightTangent = 0.0;  ///< Hermite slope leaving this key
    Handle leftHandle{};        ///< Bézier handle before the key (dt <= 0)
    Handle rightHandle{};       ///< Bézier handle after the key (dt >= 0)
    bool operator==(const Keyframe&) const = default;
};

/**
 * @brief A keyframe curve of one scalar (one component of a parameter) over time in seconds.
 *        Keys stay sorted by time; two keys never share a time.
 */
class Curve {
public:
    Curve() = default;
    explicit Curve(std::vector<Keyframe> keys);

    /** @brief Inserts a key, replacing one at the same time. */
    void setKey(const Keyframe& key);
    /** @brief Removes the key at @p time, if there is one. */
    void removeKey(double time);
    const std::vector<Keyframe>& keys() const { return m_keys; }
    bool empty() const { return m_keys.empty(); }

    Extrapolation before() const { return m_before; }
    Extrapolation after() const { return m_after; }
    void setExtrapolation(Extrapolation before, Extrapolation after);

    /** @brief Value at @p time (0 for a curve without keys). */
    double evaluate(double time) const;

    /** @brief Sets every key's Hermite tangents to Catmull-Rom slopes (flat at the ends). */
    void makeSmooth();

    bool operator==(const Curve&) const = default;

private:
    double evaluateInside(double time) const;
    /** Slope at the first (@p atEnd false) or last key, for linear extrapolation. */
    double endSlope(bool atEnd) const;

    std::vector<Keyframe> m_keys;
    Extrapolation m_before = Extrapolation::Constant;
    Extrapolation m_after = Extrapolation::Constant;
};

}  // namespace gratin
