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

double student_t_975(int dof) {
  if (dof < 1) return std::nan("");
  static constexpr double kTable[30] = {
      12.7062, 4.3027, 3.1824, 2.7764, 2.5706, 2.4469, 2.3646, 2.3060, 2.2622, 2.2281,
      2.2010,  2.1788, 2.1604, 2.1448, 2.1314, 2.1199, 2.1098, 2.1009, 2.0930, 2.0860,
      2.0796,  2.0739, 2.0687, 2.0639, 2.0595, 2.0555, 2.0518, 2.0484, 2.0452, 2.0423};
  if (dof <= 30) return kTable[dof - 1];
  // Cornish-Fisher: t = z + g1 / v + g2 / v^2 + g3 / v^3, z the normal 97.5% quantile.
  const double z = 1.959963985, z2 = z * z, v = dof;
  const double g1 = (z2 + 1) * z / 4;
  const double g2 = ((5 * z2 + 16) * z2 + 3) * z / 96;
  const double g3 = (((3 * z2 + 19) * z2 + 17) * z2 - 15) * z / 384;
  return z + g1 / v + g2 / (v * v) + g3 / (v * v * v);
}

}  // namespace sim
