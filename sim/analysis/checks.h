// The analysis' shared input checks and small helpers (internal to sim/analysis/*.cpp).
#pragma once

#include "sim/checks.h"
#include "sim/parameters.h"
#include "sim/snapshot.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

namespace sim::analysis_detail {

using checks::number;
using checks::require;
using checks::require_positive;

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kInf = std::numeric_limits<double>::infinity();

inline void require_angle(double angle_deg) {
  // The case's own range (sim/parameters.h): whatever `fluidbed check` accepts, the analysis takes.
  require(kAngleRange.contains(angle_deg),
          "angle_deg: must be " + kAngleRange.text() + " degrees (got " + number(angle_deg) + ")");
}

inline void require_gas(const GasField& gas) {
  const auto cells =
      static_cast<std::size_t>(std::max(gas.ny, 0)) * static_cast<std::size_t>(std::max(gas.nz, 0));
  require(gas.ny > 0 && gas.nz > 0 && !gas.empty(), "gas field: empty (the gas is off)");
  require(gas.eps.size() == cells && gas.uy.size() == cells && gas.uz.size() == cells,
          "gas field: eps, uy, uz must hold ny * nz = " + std::to_string(cells) + " cells");
  require(gas.dy > 0 && gas.dz > 0, "gas field: cell size dy, dz must be > 0");
}

inline void require_particles(const Snapshot& s) {
  require(s.y.size() == s.size() && s.z.size() == s.size(), "snapshot: x, y, z of unequal size");
  require(s.box.ly > 0 && s.box.lz > 0, "snapshot: box width and height must be > 0");
}

inline bool same_length(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(a, b); }

inline std::size_t cell_index(int j, int k, int ny) {
  return static_cast<std::size_t>(k) * static_cast<std::size_t>(ny) + static_cast<std::size_t>(j);
}

}  // namespace sim::analysis_detail
