#include <gtest/gtest.h>

#include <cmath>

#include "gratin/engine/core/Curve.h"
#include "gratin/engine/core/Error.h"

using namespace gratin;

namespace {

Keyframe key(double t, double v, Interpolation i = Interpolation::Linear) {
    Keyframe k;
    k.time = t;
    k.value = v;
    k.interpolation = i;
    return k;
}

/** Keys (0, 1) -> (2, 5) -> (3, 2), linear. */
Curve threeKeys(Interpolation i = Interpolation::Linear) {
    return Curve({key(0, 1, i), key(2, 5, i), key(3, 2, i)});
}

}  // namespace

TEST(Curve, ValuesAtTheKeysAreExactForEveryInterpolation) {
    for (auto i : {Interpolation::Step, Interpolation::Linear, Interpolation::Hermite,
                   Interpolation::Bezier}) {
        const Curve c = threeKeys(i);
        EXPECT_EQ(c.evaluate(0), 1) << toString(i);
        EXPECT_EQ(c.evaluate(2), 5) << toString(i);
        EXPECT_EQ(c.evaluate(3), 2) << toString(i);
    }
}

TEST(Curve, Step) {
    const Curve c = threeKeys(Interpolation::Step);
    EXPECT_EQ(c.evaluate(0.5), 1);
    EXPECT_EQ(c.evaluate(1.999), 1);
    EXPECT_EQ(c.evaluate(2.5), 5);
}

TEST(Curve, Linear) {
    const Curve c = threeKeys();
    EXPECT_DOUBLE_EQ(c.evaluate(0.5), 2.0);
    EXPECT_DOUBLE_EQ(c.evaluate(1.0), 3.0);
    EXPECT_DOUBLE_EQ(c.evaluate(2.5), 3.5);
}

TEST(Curve, HermiteUsesTheTangents) {
    Keyframe a = key(0, 0, Interpolation::Hermite);
    Keyframe b = key(2, 4, Interpolation::Hermite);
    // Tangents equal to the chord's slope: the Hermite cubic is the straight line.
    a.rightTangent = b.leftTangent = 2.0;
    Curve straight({a, b});
    EXPECT_NEAR(straight.evaluate(0.5), 1.0, 1e-12);
    EXPECT_NEAR(straight.evaluate(1.5), 3.0, 1e-12);
    // Flat tangents: smoothstep, symmetric around the middle.
    a.rightTangent = b.leftTangent = 0.0;
    Curve flat({a, b});
    EXPECT_NEAR(flat.evaluate(1.0), 2.0, 1e-12);
    EXPECT_NEAR(flat.evaluate(0.5), 4.0 * (3 * 0.0625 - 2 * 0.015625),
                1e-12);  // 4 * smoothstep(0.25)
    // The slope at the start follows the right tangent.
    a.rightTangent = 10.0;
    Curve steep({a, b});
    EXPECT_NEAR((steep.evaluate(1e-6) - steep.evaluate(0)) / 1e-6, 10.0, 1e-3);
}

TEST(Curve, BezierWithHandlesOnTheChordIsLinear) {
    Keyframe a = key(0, 0, Interpolation::Bezier);
    Keyframe b = key(3, 6, Interpolation::Bezier);
    a.rightHandle = {1.0, 2.0};
    b.leftHandle = {-1.0, -2.0};
    Curve c({a, b});
    for (double t : {0.3, 1.0, 1.7, 2.9}) EXPECT_NEAR(c.evaluate(t), 2.0 * t, 1e-9) << t;
}

TEST(Curve, BezierEaseInOut) {
    Keyframe a = key(0, 0, Interpolation::Bezier);
    Keyframe b = key(1, 1, Interpolation::Bezier);
    a.rightHandle = {0.5, 0.0};
    b.leftHandle = {-0.5, 0.0};
    Curve c({a, b});
    EXPECT_NEAR(c.evaluate(0.5), 0.5, 1e-9) << "symmetric";
    EXPECT_LT(c.evaluate(0.1), 0.1) << "slow start";
    EXPECT_GT(c.evaluate(0.9), 0.9) << "slow end";
    // Monotonic in between.
    double previous = -1;
    for (double t = 0; t <= 1.0; t += 0.01) {
        const double v = c.evaluate(t);
        EXPECT_GE(v, previous);
        previous = v;
    }
}

TEST(Curve, ConstantExtrapolation) {
    const Curve c = threeKeys();
    EXPECT_EQ(c.evaluate(-10), 1);
    EXPECT_EQ(c.evaluate(10), 2);
}

TEST(Curve, LinearExtrapolationContinuesTheEndSlopes) {
    Curve c = threeKeys();
    c.setExtrapolation(Extrapolation::Linear, Extrapolation::Linear);
    EXPECT_DOUBLE_EQ(c.evaluate(-1), -1.0);  // slope 2 before the first key
    EXPECT_DOUBLE_EQ(c.evaluate(4), -1.0);   // slope -3 after the last key
    Curve s = threeKeys(Interpolation::Step);
    s.setExtrapolation(Extrapolation::Linear, Extrapolation::Linear);
    EXPECT_EQ(s.evaluate(-1), 1) << "a step has no slope";
}

TEST(Curve, RepeatExtrapolation) {
    Curve c = threeKeys();
    c.setExtrapolation(Extrapolation::Repeat, Extrapolation::Repeat);
    EXPECT_DOUBLE_EQ(c.evaluate(3.5), c.evaluate(0.5));
    EXPECT_DOUBLE_EQ(c.evaluate(7.0), c.evaluate(1.0));
    EXPECT_DOUBLE_EQ(c.evaluate(-0.5), c.evaluate(2.5));
    EXPECT_DOUBLE_EQ(c.evaluate(-3.0), c.evaluate(0.0));
}

TEST(Curve, RepeatWithOffsetShiftsEachCycle) {
    Curve c = threeKeys();  // last - first = 1
    c.setExtrapolation(Extrapolation::RepeatWithOffset, Extrapolation::RepeatWithOffset);
    EXPECT_DOUBLE_EQ(c.evaluate(3.5), c.evaluate(0.5) + 1.0);
    EXPECT_DOUBLE_EQ(c.evaluate(6.5), c.evaluate(0.5) + 2.0);
    EXPECT_DOUBLE_EQ(c.evaluate(-0.5), c.evaluate(2.5) - 1.0);
}

TEST(Curve, MirrorExtrapolation) {
    Curve c = threeKeys();
    c.setExtrapolation(Extrapolation::Mirror, Extrapolation::Mirror);
    EXPECT_DOUBLE_EQ(c.evaluate(3.5), c.evaluate(2.5));
    EXPECT_DOUBLE_EQ(c.evaluate(5.0), c.evaluate(1.0));
    EXPECT_DOUBLE_EQ(c.evaluate(6.5), c.evaluate(0.5)) << "second cycle forward again";
    EXPECT_DOUBLE_EQ(c.evaluate(-0.5), c.evaluate(0.5));
    EXPECT_DOUBLE_EQ(c.evaluate(-3.5), c.evaluate(2.5));
}

TEST(Curve, KeysStaySortedAndUnique) {
    Curve c;
    c.setKey(key(2, 20));
    c.setKey(key(0, 0));
    c.setKey(key(1, 10));
    c.setKey(key(1, 11));  // replaces
    ASSERT_EQ(c.keys().size(), 3u);
    EXPECT_EQ(c.keys()[1].value, 11);
    c.removeKey(1);
    EXPECT_DOUBLE_EQ(c.evaluate(1), 10.0);
    EXPECT_THROW(c.setKey(key(std::nan(""), 1)), Error);
    EXPECT_EQ(Curve().evaluate(3), 0.0);
    Curve single({key(5, 7)});
    EXPECT_EQ(single.evaluate(-100), 7);
    EXPECT_EQ(single.evaluate(100), 7);
}

TEST(Curve, MakeSmoothGivesCatmullRomTangents) {
    Curve c = threeKeys();
    c.makeSmooth();
    EXPECT_EQ(c.keys()[0].rightTangent, 0.0);
    EXPECT_DOUBLE_EQ(c.keys()[1].leftTangent, (2.0 - 1.0) / 3.0);
    EXPECT_EQ(c.keys()[1].interpolation, Interpolation::Hermite);
}

TEST(Curve, NamesRoundTrip) {
    for (auto i : {Interpolation::Step, Interpolation::Linear, Interpolation::Hermite,
                   Interpolation::Bezier})
        EXPECT_EQ(kInterpolationNames.parse(toString(i)), i);
    for (auto e : {Extrapolation::Constant, Extrapolation::Linear, Extrapolation::Repeat,
                   Extrapolation::RepeatWithOffset, Extrapolation::Mirror})
        EXPECT_EQ(kExtrapolationNames.parse(toString(e)), e);
    EXPECT_FALSE(kInterpolationNames.parse("cubic"));
}
