// Region labelling by flood fill; see regions.h.
#include "sim/analysis/regions.h"

#include "sim/analysis/checks.h"

#include <algorithm>
#include <utility>

namespace sim {

CellRegions label_regions(int ny, int nz, const std::vector<std::uint8_t>& selected) {
  checks::require(
      ny >= 0 && nz >= 0 &&
          selected.size() == static_cast<std::size_t>(ny) * static_cast<std::size_t>(nz),
      "label_regions: the mask must hold ny * nz cells");
  const auto idx = [&](int j, int k) { return analysis_detail::cell_index(j, k, ny); };
  CellRegions out;
  out.label.assign(selected.size(), -1);
  std::vector<std::pair<int, int>> stack;
  std::vector<std::uint8_t> column(static_cast<std::size_t>(ny), 0);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j) {
      if (out.label[idx(j, k)] >= 0 || !selected[idx(j, k)]) continue;
      const int id = static_cast<int>(out.regions.size());
      CellRegion r;
      r.j_min = r.j_max = j;
      r.k_min = r.k_max = k;
      std::fill(column.begin(), column.end(), 0);
      stack.assign(1, {j, k});
      out.label[idx(j, k)] = id;
      while (!stack.empty()) {
        const auto [a, b] = stack.back();
        stack.pop_back();
        r.cells.push_back(idx(a, b));
        r.j_min = std::min(r.j_min, a);
        r.j_max = std::max(r.j_max, a);
        r.k_min = std::min(r.k_min, b);
        r.k_max = std::max(r.k_max, b);
        column[static_cast<std::size_t>(a)] = 1;
        const std::pair<int, int> next[4] = {{a + 1, b}, {a - 1, b}, {a, b + 1}, {a, b - 1}};
        for (const auto& [c, d] : next) {
          if (c < 0 || d < 0 || c >= ny || d >= nz) continue;
          if (out.label[idx(c, d)] >= 0 || !selected[idx(c, d)]) continue;
          out.label[idx(c, d)] = id;
          stack.push_back({c, d});
        }
      }
      r.columns = static_cast<int>(std::count(column.begin(), column.end(), 1));
      out.regions.push_back(std::move(r));
    }
  return out;
}

}  // namespace sim
