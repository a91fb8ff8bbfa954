// The wall clock every timer of the tree reads, and the seconds since a moment of it.
#pragma once

#include <chrono>

namespace sim {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace sim
