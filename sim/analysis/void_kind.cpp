// The void classifier (classify_voids); see voids.h. The regions come from label_regions
// (regions.h), shared with the bubble tracker.
#include "sim/analysis/regions.h"
#include "sim/analysis/voids.h"
#include "sim/angles.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <vector>

namespace sim {

VoidKind void_kind(const CellRegion& region, int ny) {
  const double span = static_cast<double>(region.columns) / static_cast<double>(ny);
  const bool touches_bottom = region.k_min == 0;
  return span >= 0.9 && touches_bottom ? VoidKind::plug
         : span >= 0.6                 ? VoidKind::slug
                                       : VoidKind::bubbles;
}

VoidKind classify_voids(const GasField& g, double bed_height, double angle_deg, double width,
                        double bubble_eps) {
  if (g.empty()) return VoidKind::none;
  const double tan_t = std::tan(sim::radians(angle_deg));
  // In the bed: below the naturally level surface z = h + (y - W/2) tan(theta).
  const auto in_bed = [&](int j, int k) {
    const double y = (j + 0.5) * g.dy, z = (k + 0.5) * g.dz;
    return z < bed_height + (y - 0.5 * width) * tan_t;
  };
  std::vector<std::uint8_t> selected(g.cells(), 0);
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j) {
      const std::size_t c = static_cast<std::size_t>(k) * static_cast<std::size_t>(g.ny) +
                            static_cast<std::size_t>(j);
      selected[c] = g.eps[c] >= bubble_eps && in_bed(j, k);
    }
  VoidKind worst = VoidKind::none;
  for (const CellRegion& r : label_regions(g.ny, g.nz, selected).regions)
    worst = std::max(worst, void_kind(r, g.ny));
  return worst;
}

}  // namespace sim
