// pi and degrees to radians, once for the whole tree.
#pragma once

#include <numbers>

namespace sim {

inline constexpr double kPi = std::numbers::pi;

// Degrees to radians, evaluated as deg * pi / 180 (left to right, as every caller did before).
constexpr double radians(double deg) { return deg * kPi / 180.0; }

}  // namespace sim
