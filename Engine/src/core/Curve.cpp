#include "gratin/engine/core/Curve.h"

#include <algorithm>
#include <cmath>

#include "gratin/engine/core/Error.h"

namespace gratin {
namespace {

double cubicBezier(double p0, double p1, double p2, double p3, double s) {
    const double u = 1.0 - s;
    return u * u * u * p0 + 3.0 * u * u * s * p1 + 3.0 * u * s * s * p2 + s * s * s * p3;
}

/** Value of the Bézier segment between @p a and @p b at @p time: solves x(s) = time for s. */
double evaluateBezier(const Keyframe& a, const Keyframe& b, double time) {
    const double span = b.time - a.time;
    // Handles are kept inside the segment in time, so x(s) is monotonic and s is unique.
    const double x1 = a.time + std::clamp(a.rightHandle.dt, 0.0, span);
    const double x2 = b.time + std::clamp(b.leftHandle.dt, -span, 0.0);
    double lo = 0.0, hi = 1.0, s = (time - a.time) / span;
    for (int i = 0; i < 60; ++i) {
        const double x = cubicBezier(a.time, x1, x2, b.time, s);
        if (std::abs(x - time) < 1e-12 * std::max(1.0, std::abs(time))) break;
        (x < time ? lo : hi) = s;
        s = 0.5 * (lo + hi);
    }
    return cubicBezier(a.value, a.value + a.rightHandle.dv, b.value + b.leftHandle.dv, b.value, s);
}

double evaluateHermite(const Keyframe& a, const Keyframe& b, double time) {
    const double span = b.time - a.time;
    const double s = (time - a.time) / span;
    const double s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * a.value + (s3 - 2 * s2 + s) * span * a.rightTangent +
           (-2 * s3 + 3 * s2) * b.value + (s3 - s2) * span * b.leftTangent;
}

}  // namespace

Curve::Curve(std::vector<Keyframe> keys) {
    for (const Keyframe& k : keys) setKey(k);
}

void Curve::setKey(const Keyframe& key) {
    if (!std::isfinite(key.time) || !std::isfinite(key.value))
        throw Error("a key needs a finite time and value");
    auto it = std::lower_bound(m_keys.begin(), m_keys.end(), key.time,
                               [](const Keyframe& k, double t) { return k.time < t; });
    if (it != m_keys.end() && it->time == key.time)
        *it = key;
    else
        m_keys.insert(it, key);
}

void Curve::removeKey(double time) {
    std::erase_if(m_keys, [time](const Keyframe& k) { return k.time == time; });
}

void Curve::setExtrapolation(Extrapolation before, Extrapolation after) {
    m_before = before;
    m_after = after;
}

double Curve::evaluateInside(double time) const {
    // The segment [k, k+1] holding time; the last key's time returns its value exactly.
    auto next = std::upper_bound(m_keys.begin(), m_keys.end(), time,
                                 [](double t, const Keyframe& k) { return t < k.time; });
    if (next == m_keys.begin()) return m_keys.front().value;
    if (next == m_keys.end()) return m_keys.back().value;
    const Keyframe& a = *(next - 1);
    const Keyframe& b = *next;
    switch (a.interpolation) {
        case Interpolation::Step:
            return a.value;
        case Interpolation::Linear:
            return a.value + (b.value - a.value) * (time - a.time) / (b.time - a.time);
        case Interpolation::Hermite:
            return evaluateHermite(a, b, time);
        case Interpolation::Bezier:
            return evaluateBezier(a, b, time);
    }
    return a.value;
}

double Curve::endSlope(bool atEnd) const {
    if (m_keys.size() < 2) return 0.0;
    const Keyframe& a = atEnd ? m_keys[m_keys.size() - 2] : m_keys[0];
    const Keyframe& b = atEnd ? m_keys.back() : m_keys[1];
    switch (a.interpolation) {
        case Interpolation::Step:
            return 0.0;
        case Interpolation::Linear:
            return (b.value - a.value) / (b.time - a.time);
        case Interpolation::Hermite:
            return atEnd ? b.leftTangent : a.rightTangent;
        case Interpolation::Bezier: {
            const Handle& h = atEnd ? b.leftHandle : a.rightHandle;
            if (h.dt == 0.0) return 0.0;
            return h.dv / h.dt;
        }
    }
    return 0.0;
}

double Curve::evaluate(double time) const {
    if (m_keys.empty()) return 0.0;
    const double first = m_keys.front().time, last = m_keys.back().time;
    if (m_keys.size() == 1 || (time >= first && time <= last)) return evaluateInside(time);
    const bool isBefore = time < first;
    const Extrapolation mode = isBefore ? m_before : m_after;
    const double span = last - first;
    switch (mode) {
        case Extrapolation::Constant:
            return isBefore ? m_keys.front().value : m_keys.back().value;
        case Extrapolation::Linear:
            return isBefore ? m_keys.front().value + (time - first) * endSlope(false)
                            : m_keys.back().value + (time - last) * endSlope(true);
        case Extrapolation::Repeat:
        case Extrapolation::RepeatWithOffset: {
            const double cycles = std::floor((time - first) / span);
            const double local = time - cycles * span;
            const double offset = mode == Extrapolation::RepeatWithOffset
                                      ? cycles * (m_keys.back().value - m_keys.front().value)
                                      : 0.0;
            return evaluateInside(std::clamp(local, first, last)) + offset;
        }
        case Extrapolation::Mirror: {
            const double cycles = std::floor((time - first) / span);
            double local = time - cycles * span - first;  // in [0, span)
            if (std::fmod(std::abs(cycles), 2.0) == 1.0) local = span - local;
            return evaluateInside(first + local);
        }
    }
    return 0.0;
}

void Curve::makeSmooth() {
    const std::size_t n = m_keys.size();
    for (std::size_t i = 0; i < n; ++i) {
        double slope = 0.0;
        if (i > 0 && i + 1 < n)
            slope = (m_keys[i + 1].value - m_keys[i - 1].value) /
                    (m_keys[i + 1].time - m_keys[i - 1].time);
        m_keys[i].leftTangent = m_keys[i].rightTangent = slope;
        m_keys[i].interpolation = Interpolation::Hermite;
    }
}

}  // namespace gratin
