#include "sim/mixing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace sim {

double lacey_index(const Snapshot& s, int ny, int nz) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (s.size() == 0 || ny < 1 || nz < 1 || s.box.ly <= 0 || s.box.lz <= 0) return nan;
  std::vector<double> total(static_cast<std::size_t>(ny) * nz, 0.0), ones(total.size(), 0.0);
  double n1 = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const int j = std::clamp(static_cast<int>(s.y[i] / s.box.ly * ny), 0, ny - 1);
    const int k = std::clamp(static_cast<int>(s.z[i] / s.box.lz * nz), 0, nz - 1);
    const auto c = static_cast<std::size_t>(k) * ny + j;
    total[c] += 1;
    const double one = s.group[i] == 1 ? 1.0 : 0.0;
    ones[c] += one;
    n1 += one;
  }
  const double n = static_cast<double>(s.size());
  const double p = n1 / n;
  if (p <= 0 || p >= 1) return nan;
  double occupied = 0, var = 0;
  for (std::size_t c = 0; c < total.size(); ++c) {
    if (total[c] == 0) continue;
    occupied += 1;
    const double d = ones[c] / total[c] - p;
    var += total[c] * d * d;
  }
  var /= n;
  const double s0 = p * (1 - p), sr = s0 / (n / occupied);
  return (s0 - var) / (s0 - sr);
}

}  // namespace sim
