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

CellRegions3 label_regions_3d(int nx, int ny, int nz, const std::vector<std::uint8_t>& selected) {
  checks::require(nx >= 0 && ny >= 0 && nz >= 0 &&
                      selected.size() == static_cast<std::size_t>(nx) *
                                             static_cast<std::size_t>(ny) *
                                             static_cast<std::size_t>(nz),
                  "label_regions_3d: the mask must hold nx * ny * nz cells");
  const auto sx = static_cast<std::size_t>(nx), sy = static_cast<std::size_t>(ny),
             sz = static_cast<std::size_t>(nz);
  CellRegions3 out;
  out.label.assign(selected.size(), -1);
  std::vector<std::size_t> stack;
  for (std::size_t c0 = 0; c0 < selected.size(); ++c0) {
    if (out.label[c0] >= 0 || !selected[c0]) continue;
    const int id = static_cast<int>(out.cells.size());
    std::size_t count = 0;
    bool top = false;
    stack.assign(1, c0);
    out.label[c0] = id;
    while (!stack.empty()) {
      const std::size_t q = stack.back();
      stack.pop_back();
      ++count;
      const std::size_t i = q % sx, j = (q / sx) % sy, k = q / (sx * sy);
      top = top || k + 1 == sz;
      const auto visit = [&](std::size_t n) {
        if (out.label[n] < 0 && selected[n]) {
          out.label[n] = id;
          stack.push_back(n);
        }
      };
      if (i > 0) visit(q - 1);
      if (i + 1 < sx) visit(q + 1);
      if (j > 0) visit(q - sx);
      if (j + 1 < sy) visit(q + sx);
      if (k > 0) visit(q - sx * sy);
      if (k + 1 < sz) visit(q + sx * sy);
    }
    out.cells.push_back(count);
    out.top.push_back(top);
  }
  return out;
}

}  // namespace sim
