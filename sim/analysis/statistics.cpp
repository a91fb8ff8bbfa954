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

namespace {

// correlated_mean trusts tau_int only from a series this many times longer (statistics.h).
constexpr double kMinLengthOverTau = 50;

}  // namespace

CorrelatedMean correlated_mean(const std::vector<double>& v, double c) {
  const double nan = std::nan("");
  const std::size_t n = v.size();
  CorrelatedMean out;
  double sd = nan;
  out.mean = mean_sd(v, &sd);
  out.sd = sd;
  if (n < 2) {
    out.se = out.tau_int = out.n_eff = nan;
    return out;
  }
  const double nd = static_cast<double>(n);
  double c0 = 0;
  for (double x : v) c0 += (x - out.mean) * (x - out.mean);
  if (!std::isfinite(c0)) {  // a non-finite sample: no error to quote
    out.se = out.tau_int = out.n_eff = nan;
    return out;
  }
  if (!(c0 > 0)) {  // constant: the mean is exact
    out.se = 0;
    out.tau_int = 0.5;
    out.n_eff = nd;
    out.reliable = true;
    return out;
  }
  const std::size_t max_window = n / 4;
  double tau = 0.5;
  std::size_t m = 0;
  while (m < max_window) {
    ++m;
    double ck = 0;
    for (std::size_t i = 0; i + m < n; ++i) ck += (v[i] - out.mean) * (v[i + m] - out.mean);
    tau += ck / c0;
    if (static_cast<double>(m) >= c * tau) {
      out.reliable = nd >= kMinLengthOverTau * tau;
      break;
    }
  }
  out.window = m;
  if (out.reliable) {
    out.tau_int = std::max(0.5, tau);
    out.se = sd * std::sqrt(2 * out.tau_int / nd);
  } else {
    out.tau_int = std::max({0.5, tau, static_cast<double>(max_window) / c});  // n_eff <= 2 c
    const double halves =
        std::abs(mean_of(v, 0, n / 2) - mean_of(v, n / 2, n)) / 2;  // n >= 2: both halves non-empty
    out.se = std::max(sd * std::sqrt(2 * out.tau_int / nd), halves);
  }
  out.n_eff = nd / (2 * out.tau_int);
  return out;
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
