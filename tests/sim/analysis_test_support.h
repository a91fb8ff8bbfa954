// Helpers of the analysis tests: a portable normal deviate and what a refusal says.
#pragma once

#include "sim/random.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace fbtest {

// Standard normal deviate (Box-Muller) from the portable generator.
inline double normal(sim::Random& rng) {
  const double u1 = 1.0 - rng.uniform();  // (0, 1]
  const double u2 = rng.uniform();
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * std::numbers::pi * u2);
}

// Calls f and returns what its std::invalid_argument says ("" when it does not throw).
template <class F>
std::string refusal(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace fbtest
