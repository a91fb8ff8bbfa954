#include "sim/analysis/spectrum.h"

#include "sim/angles.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace sim {

SpectralPeak dominant_frequency(const std::vector<double>& v, double sample_dt, double f_lo,
                                double f_hi, int bins) {
  if (!(sample_dt > 0)) throw std::invalid_argument("dominant_frequency: sample_dt must be > 0");
  if (bins < 2) throw std::invalid_argument("dominant_frequency: bins must be >= 2");
  if (!(f_lo >= 0 && f_lo < f_hi))
    throw std::invalid_argument("dominant_frequency: need 0 <= f_lo < f_hi");
  SpectralPeak out;
  out.frequency = out.power_share = std::numeric_limits<double>::quiet_NaN();
  const std::size_t n = v.size();
  const double span = static_cast<double>(n) * sample_dt;
  if (n < 4 || span * f_lo < 2) return out;
  double mean = 0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(n);
  std::vector<double> w(n);
  double spread = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double hann =
        0.5 - 0.5 * std::cos(2 * kPi * static_cast<double>(k) / static_cast<double>(n - 1));
    w[k] = hann * (v[k] - mean);
    spread += std::fabs(v[k] - mean);
  }
  if (!(spread > 0)) return out;
  double best = -1, total = 0;
  for (int b = 0; b < bins; ++b) {
    const double f = f_lo + (f_hi - f_lo) * b / (bins - 1);
    const double step = 2 * kPi * f * sample_dt;
    double re = 0, im = 0;
    for (std::size_t k = 0; k < n; ++k) {
      re += w[k] * std::cos(step * static_cast<double>(k));
      im += w[k] * std::sin(step * static_cast<double>(k));
    }
    const double power = re * re + im * im;
    total += power;
    if (power > best) best = power, out.frequency = f;
  }
  out.power_share = total > 0 ? best / total : out.power_share;
  return out;
}

}  // namespace sim
