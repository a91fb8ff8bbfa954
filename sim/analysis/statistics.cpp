#include "sim/analysis/statistics.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>

namespace sim {

double mean_of(const std::vector<double>& v, std::size_t a, std::size_t b) {
  if (b <= a) return std::nan("");
  return std::accumulate(v.begin() + static_cast<std::ptrdiff_t>(a),
                         v.begin() + static_cast<std::ptrdiff_t>(b), 0.0) /
         static_cast<double>(b - a);
}

double finite_mean(const std::vector<double>& v, std::size_t a, std::size_t b) {
  double sum = 0;
  int count = 0;
  for (std::size_t i = a; i < b; ++i)
    if (std::isfinite(v[i])) sum += v[i], ++count;
  return count > 0 ? sum / count : std::nan("");
}

double batch_se(const std::vector<double>& v, int batches) {
  const std::size_t n = v.size();
  const auto b = static_cast<std::size_t>(std::max(2, batches));
  if (n < 2 * b) return std::nan("");
  std::vector<double> means;
  for (std::size_t k = 0; k < b; ++k) means.push_back(mean_of(v, k * n / b, (k + 1) * n / b));
  const double m = mean_of(means, 0, means.size());
  double s2 = 0;
  for (double x : means) s2 += (x - m) * (x - m);
  return std::sqrt(s2 / static_cast<double>(b - 1) / static_cast<double>(b));
}

double mean_sd(const std::vector<double>& v, double* sd) {
  double m = 0;
  for (double x : v) m += x;
  m /= static_cast<double>(std::max<std::size_t>(1, v.size()));
  double s2 = 0;
  for (double x : v) s2 += (x - m) * (x - m);
  if (sd) *sd = v.size() > 1 ? std::sqrt(s2 / static_cast<double>(v.size() - 1)) : std::nan("");
  return v.empty() ? std::nan("") : m;
}

}  // namespace sim
