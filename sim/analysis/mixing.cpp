// DM and the Lacey index; see mixing.h.
#include "sim/analysis/mixing.h"

#include "sim/analysis/checks.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace sim {

using namespace analysis_detail;

namespace {

bool in_box(double y, double z, const SamplingBox& b, double width, double height) {
  return y >= b.y_lo * width && y < b.y_hi * width && z >= b.z_lo * height && z < b.z_hi * height;
}

}  // namespace

// --- Mixing ---

std::vector<SamplingBox> default_sampling_boxes() {
  return {{"A", 0.1, 0.4, 0.1, 0.4},
          {"B", 0.6, 0.9, 0.1, 0.4},
          {"C", 0.1, 0.4, 0.6, 0.9},
          {"D", 0.6, 0.9, 0.6, 0.9}};
}

MixingResult degree_of_mixing(const Snapshot& s, const std::vector<SamplingBox>& boxes,
                              double bed_height) {
  require_particles(s);
  require(s.group.size() == s.size(), "snapshot: group and positions of unequal size");
  require_positive(bed_height, "bed_height");
  require(!boxes.empty(), "sampling boxes: none given");
  for (const SamplingBox& b : boxes)
    require(b.y_lo < b.y_hi && b.z_lo < b.z_hi,
            "sampling box " + b.name + ": needs y_lo < y_hi and z_lo < z_hi");

  MixingResult r;
  r.boxes.resize(boxes.size());
  std::int64_t ones = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const bool one = s.group[i] == 1;
    ones += one ? 1 : 0;
    for (std::size_t b = 0; b < boxes.size(); ++b)
      if (in_box(s.y[i], s.z[i], boxes[b], s.box.ly, bed_height)) {
        ++r.boxes[b].particles;
        r.boxes[b].group1 += one ? 1 : 0;
      }
  }
  r.x_c = s.size() > 0 ? static_cast<double>(ones) / static_cast<double>(s.size()) : kNaN;
  double sum_sq = 0, sum_inv_n = 0;
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    BoxSample& box = r.boxes[b];
    box.name = boxes[b].name;
    if (box.particles == 0) {
      box.fraction = kNaN;
      continue;
    }
    box.fraction = static_cast<double>(box.group1) / static_cast<double>(box.particles);
    ++r.boxes_used;
    sum_sq += (box.fraction - r.x_c) * (box.fraction - r.x_c);
    sum_inv_n += 1.0 / static_cast<double>(box.particles);
  }
  const double s0 = r.x_c * (1 - r.x_c);
  if (r.boxes_used == 0 || !(s0 > 0)) {
    r.dm = r.dm_random = kNaN;
    return r;
  }
  r.dm = 1 - std::sqrt(sum_sq / r.boxes_used / s0);
  r.dm_random = 1 - std::sqrt(sum_inv_n / r.boxes_used);
  return r;
}

LaceyResult lacey_mixing(const Snapshot& s, int ny, int nz) {
  require_particles(s);
  require(s.group.size() == s.size(), "snapshot: group and positions of unequal size");
  require(ny >= 1 && nz >= 1, "lacey: ny, nz must be >= 1");
  LaceyResult r;
  std::vector<double> total(static_cast<std::size_t>(ny) * static_cast<std::size_t>(nz), 0.0);
  std::vector<double> ones(total.size(), 0.0);
  double n1 = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const int j = std::clamp(static_cast<int>(s.y[i] / s.box.ly * ny), 0, ny - 1);
    const int k = std::clamp(static_cast<int>(s.z[i] / s.box.lz * nz), 0, nz - 1);
    const std::size_t c = cell_index(j, k, ny);
    total[c] += 1;
    const double one = s.group[i] == 1 ? 1.0 : 0.0;
    ones[c] += one;
    n1 += one;
  }
  const double n = static_cast<double>(s.size());
  const double p = n > 0 ? n1 / n : kNaN;
  double var = 0;
  for (std::size_t c = 0; c < total.size(); ++c) {
    if (total[c] == 0) continue;
    ++r.occupied_cells;
    const double d = ones[c] / total[c] - p;
    var += total[c] * d * d;
  }
  r.particles_per_cell = r.occupied_cells > 0 ? n / r.occupied_cells : kNaN;
  if (!(p > 0 && p < 1)) {
    r.index = r.variance = r.segregated_variance = r.random_variance = kNaN;
    return r;
  }
  r.variance = var / n;
  r.segregated_variance = p * (1 - p);
  r.random_variance = r.segregated_variance / r.particles_per_cell;
  r.index = (r.segregated_variance - r.variance) / (r.segregated_variance - r.random_variance);
  return r;
}

double lacey_index(const Snapshot& s, int ny, int nz) { return lacey_mixing(s, ny, nz).index; }

}  // namespace sim
