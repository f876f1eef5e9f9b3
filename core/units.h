// Display-unit helpers used at the descriptor boundary (physics sees SI only).
#pragma once

#include <numbers>

namespace crashspeed::units {

constexpr double kmh(double metresPerSecond) { return metresPerSecond * 3.6; }
constexpr double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

} // namespace crashspeed::units
