// Snapshot: an immutable copy of what drawing and export need, in particle-id order, with no
// pointers into the State. Taken by the simulation thread between steps (a copy, no lock).
#pragma once

#include "sim/diagnostics.h"
#include "sim/state.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace sim {

struct Snapshot {
  double time = 0;            // s
  std::int64_t step = 0;      // -
  double angle_deg = 0;       // inclination when taken
  double inlet_velocity = 0;  // m/s
  Box box;
  std::vector<double> x, y, z;      // m
  std::vector<double> vx, vy, vz;   // m/s
  std::vector<double> wx, wy, wz;   // rad/s
  std::vector<double> radius;       // m
  std::vector<std::int32_t> group;  // tracer group
  Diagnostics diagnostics;
  std::size_t size() const { return x.size(); }
};

std::shared_ptr<const Snapshot> take_snapshot(const State& state);

}  // namespace sim
