// The void classifier (classify_voids); see voids.h.
#include "sim/analysis/voids.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <utility>
#include <vector>

namespace sim {

VoidKind classify_voids(const GasField& g, double bed_height, double angle_deg, double width,
                        double bubble_eps) {
  if (g.empty()) return VoidKind::none;
  const double tan_t = std::tan(angle_deg * std::numbers::pi / 180.0);
  // In the bed: below the naturally level surface z = h + (y - W/2) tan(theta).
  const auto in_bed = [&](int j, int k) {
    const double y = (j + 0.5) * g.dy, z = (k + 0.5) * g.dz;
    return z < bed_height + (y - 0.5 * width) * tan_t;
  };
  const auto idx = [&](int j, int k) { return static_cast<std::size_t>(k) * g.ny + j; };
  std::vector<int> label(g.cells(), -1);
  VoidKind worst = VoidKind::none;
  int regions = 0;
  std::vector<std::pair<int, int>> stack;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j) {
      if (label[idx(j, k)] >= 0 || g.eps[idx(j, k)] < bubble_eps || !in_bed(j, k)) continue;
      // Flood fill one region (4-neighbours).
      std::vector<bool> columns(static_cast<std::size_t>(g.ny), false);
      bool touches_bottom = false;
      stack.assign(1, {j, k});
      label[idx(j, k)] = regions;
      while (!stack.empty()) {
        const auto [a, b] = stack.back();
        stack.pop_back();
        columns[static_cast<std::size_t>(a)] = true;
        touches_bottom = touches_bottom || b == 0;
        const std::pair<int, int> next[4] = {{a + 1, b}, {a - 1, b}, {a, b + 1}, {a, b - 1}};
        for (const auto& [c, d] : next) {
          if (c < 0 || d < 0 || c >= g.ny || d >= g.nz) continue;
          if (label[idx(c, d)] >= 0 || g.eps[idx(c, d)] < bubble_eps || !in_bed(c, d)) continue;
          label[idx(c, d)] = regions;
          stack.push_back({c, d});
        }
      }
      ++regions;
      const double span = static_cast<double>(std::count(columns.begin(), columns.end(), true)) /
                          static_cast<double>(g.ny);
      const VoidKind kind = span >= 0.9 && touches_bottom ? VoidKind::plug
                            : span >= 0.6                 ? VoidKind::slug
                                                          : VoidKind::bubbles;
      worst = std::max(worst, kind);
    }
  return worst;
}

}  // namespace sim
