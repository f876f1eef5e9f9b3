// Display-unit helpers used at the descriptor boundary (physics sees SI only,
// except angles entered in degrees, which reach the forms in degrees so that
// their trigonometry below is exact at multiples of 90°).
#pragma once

#include <cmath>
#include <limits>
#include <numbers>

namespace crashspeed::units {

// The one factor from degrees to radians of the core.
inline constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;

constexpr double kmh(double metresPerSecond) { return metresPerSecond * 3.6; }
constexpr double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }
constexpr double radians(double degrees) { return degrees * kRadiansPerDegree; }

namespace detail {

// d = r + 90°·quadrant (mod 360°) with |r| ≤ 45°, exactly: fmod is exact,
// and r = m − 90°·q subtracts two numbers within a factor of 2 of each other
// (Sterbenz), so no rounding happens before r is converted to radians.
struct ReducedAngle {
    double r;      // degrees, in [−45, 45]
    int quadrant;  // 0..3
};
inline ReducedAngle reduceDegrees(double d) {
    const double m = std::fmod(d, 360.0);
    const double q = std::nearbyint(m / 90.0);  // −4 … 4
    const int quadrant = (static_cast<int>(q) % 4 + 4) % 4;
    return {m - q * 90.0, quadrant};
}

// sin(x + 90°·quadrant) for |x| ≤ 45° in radians. (+ 0.0 turns a negated 0 into 0.)
inline double sinOfQuadrant(double x, int quadrant) {
    switch (quadrant) {
    case 0: return std::sin(x);
    case 1: return std::cos(x);
    case 2: return -std::sin(x) + 0.0;
    default: return -std::cos(x) + 0.0;
    }
}

} // namespace detail

// sin, cos and tan of an angle in degrees, by a reduced argument: exact at
// every multiple of 90° (sin 180° = 0 and cos 90° = 0, not 1.2e-16 and
// 6.1e-17; tan 180° = 0), and for |d| ≤ 45° the very values of
// std::sin(radians(d)) etc. Beyond 45° the value comes from the
// complementary function of the reduced angle (it may differ from
// std::sin(radians(d)) in the last bit). tanDeg at an odd multiple of 90° is
// ±infinity. A non-finite angle gives NaN. (+ 0.0 turns a negated 0 into 0.)
inline double sinDeg(double d) {
    if (!std::isfinite(d)) {
        return std::numeric_limits<double>::quiet_NaN();
    }
    const auto [r, quadrant] = detail::reduceDegrees(d);
    return detail::sinOfQuadrant(radians(r), quadrant);
}
// cos d = sin(d + 90°): the next quadrant of the same reduced angle.
inline double cosDeg(double d) {
    if (!std::isfinite(d)) {
        return std::numeric_limits<double>::quiet_NaN();
    }
    const auto [r, quadrant] = detail::reduceDegrees(d);
    return detail::sinOfQuadrant(radians(r), (quadrant + 1) % 4);
}
inline double tanDeg(double d) {
    if (!std::isfinite(d)) {
        return std::numeric_limits<double>::quiet_NaN();
    }
    const auto [r, quadrant] = detail::reduceDegrees(d);
    const double t = std::tan(radians(r));
    return quadrant % 2 == 0 ? t : -1.0 / t;
}

} // namespace crashspeed::units
