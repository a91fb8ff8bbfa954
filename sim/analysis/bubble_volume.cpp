#include "sim/analysis/bubble_volume.h"

#include "sim/analysis/regions.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace sim {

void measure_volumes(std::vector<Bubble>& bubbles, const GasField3& g, double bubble_eps) {
  const std::size_t n = static_cast<std::size_t>(g.nx) * g.ny * g.nz;
  if (g.nx <= 0 || g.ny <= 0 || g.nz <= 0 || g.eps.size() != n || !(g.dx > 0) || !(g.dy > 0) ||
      !(g.dz > 0) || g.slice >= g.nx)
    throw std::invalid_argument("measure_volumes: a 3-D gas field whose sizes do not match");
  if (bubbles.empty()) return;
  std::vector<std::uint8_t> in_void(n);
  for (std::size_t c = 0; c < n; ++c) in_void[c] = g.eps[c] >= bubble_eps;
  const CellRegions3 voids = label_regions_3d(g.nx, g.ny, g.nz, in_void);
  const int i0 = g.slice >= 0 ? g.slice : 0, i1 = g.slice >= 0 ? g.slice + 1 : g.nx;
  const double cell = g.dx * g.dy * g.dz;
  std::vector<bool> holds(voids.cells.size());  // per void: a seed of this bubble lies in it
  for (Bubble& b : bubbles) {
    const double r = 0.5 * b.diameter;
    std::fill(holds.begin(), holds.end(), false);
    for (int k = 0; k < g.nz; ++k)
      for (int j = 0; j < g.ny; ++j) {
        if (std::hypot((j + 0.5) * g.dy - b.y, (k + 0.5) * g.dz - b.z) > r) continue;
        for (int i = i0; i < i1; ++i) {
          const int id = voids.label[static_cast<std::size_t>((k * g.ny + j) * g.nx + i)];
          if (id >= 0) holds[static_cast<std::size_t>(id)] = true;
        }
      }
    double volume = 0;
    for (std::size_t id = 0; id < holds.size(); ++id) {
      if (!holds[id]) continue;
      if (voids.top[id]) {
        volume = std::numeric_limits<double>::quiet_NaN();
        break;
      }
      volume += static_cast<double>(voids.cells[id]) * cell;
    }
    b.volume = volume;
  }
}

double volume_diameter(double v) { return std::cbrt(6.0 * v / std::numbers::pi); }

}  // namespace sim
