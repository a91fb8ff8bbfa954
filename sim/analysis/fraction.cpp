// Fractional fluidization; see fraction.h.
#include "sim/analysis/fraction.h"

#include "sim/analysis/checks.h"
#include "sim/angles.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace sim {

using namespace analysis_detail;

// --- Fractional fluidization ---

std::vector<double> vertical_superficial_velocity(const GasField& gas, double angle_deg) {
  require_gas(gas);
  require_angle(angle_deg);
  const double theta = sim::radians(angle_deg);
  const double c = std::cos(theta), sn = std::sin(theta);
  std::vector<double> v(gas.cells());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = gas.eps[i] * (gas.uz[i] * c - gas.uy[i] * sn);
  return v;
}

VerticalGasProfile::VerticalGasProfile(double z_lo, double z_hi) : z_lo_(z_lo), z_hi_(z_hi) {
  require(z_lo >= 0 && z_lo <= z_hi && std::isfinite(z_hi),
          "vertical gas profile: needs 0 <= z_lo <= z_hi (got " + number(z_lo) + ", " +
              number(z_hi) + ")");
}

void VerticalGasProfile::add(const GasField& gas, double angle_deg) {
  const std::vector<double> v = vertical_superficial_velocity(gas, angle_deg);
  if (snapshots_ == 0) {
    ny_ = gas.ny;
    nz_ = gas.nz;
    dy_ = gas.dy;
    dz_ = gas.dz;
    mean_.assign(static_cast<std::size_t>(ny_), 0.0);
    m2_.assign(static_cast<std::size_t>(ny_), 0.0);
  }
  require(gas.ny == ny_ && gas.nz == nz_ && same_length(gas.dy, dy_) && same_length(gas.dz, dz_),
          "vertical gas profile: the gas grid changed between snapshots");
  std::vector<int> band;
  for (int k = 0; k < nz_; ++k) {
    const double zc = (k + 0.5) * dz_;
    if (zc >= z_lo_ && zc <= z_hi_) band.push_back(k);
  }
  require(!band.empty(), "vertical gas profile: no gas cell centre in z = [" + number(z_lo_) +
                             ", " + number(z_hi_) + "] m");
  // Welford: mean_ holds the running mean, m2_ the sum of squared deviations.
  ++snapshots_;
  for (int j = 0; j < ny_; ++j) {
    double column = 0;
    for (const int k : band) column += v[cell_index(j, k, ny_)];
    column /= static_cast<double>(band.size());
    const auto jj = static_cast<std::size_t>(j);
    const double delta = column - mean_[jj];
    mean_[jj] += delta / snapshots_;
    m2_[jj] += delta * (column - mean_[jj]);
  }
}

void VerticalGasProfile::add(const Snapshot& s) { add(s.gas, s.angle_deg); }

std::vector<double> VerticalGasProfile::y() const {
  std::vector<double> y(static_cast<std::size_t>(ny_));
  for (int j = 0; j < ny_; ++j) y[static_cast<std::size_t>(j)] = (j + 0.5) * dy_;
  return y;
}

std::vector<double> VerticalGasProfile::mean() const {
  if (snapshots_ == 0) return std::vector<double>(mean_.size(), kNaN);
  return mean_;
}

std::vector<double> VerticalGasProfile::standard_error() const {
  std::vector<double> se(m2_.size(), kNaN);
  if (snapshots_ < 2) return se;
  for (std::size_t j = 0; j < se.size(); ++j)
    se[j] = std::sqrt(m2_[j] / (snapshots_ - 1) / snapshots_);
  return se;
}

double fluidized_fraction(const std::vector<double>& y, const std::vector<double>& u, double width,
                          double umf) {
  require_positive(width, "width");
  require(std::isfinite(umf), "umf: must be finite (got " + number(umf) + ")");
  require(!y.empty() && y.size() == u.size(),
          "fluidized fraction: y and u must be non-empty and of equal size");
  for (std::size_t j = 0; j < y.size(); ++j) {
    require(y[j] >= 0 && y[j] <= width && (j == 0 || y[j] > y[j - 1]),
            "fluidized fraction: y must increase within [0, width]");
    require(std::isfinite(u[j]), "fluidized fraction: u must be finite");
  }
  const std::size_t last = y.size() - 1;
  double length = 0;
  if (u[0] >= umf) length += y[0];
  if (u[last] >= umf) length += width - y[last];
  for (std::size_t j = 0; j < last; ++j) {
    const double span = y[j + 1] - y[j];
    const bool lo = u[j] >= umf, hi = u[j + 1] >= umf;
    if (lo && hi) {
      length += span;
    } else if (lo != hi) {
      const double t = (umf - u[j]) / (u[j + 1] - u[j]);  // crossing, in [0, 1]
      length += lo ? t * span : (1 - t) * span;
    }
  }
  return std::clamp(length / width, 0.0, 1.0);
}

double fluidized_fraction(const VerticalGasProfile& profile, double umf) {
  require(profile.snapshots() > 0, "fluidized fraction: the profile has no snapshot");
  return fluidized_fraction(profile.y(), profile.mean(), profile.width(), umf);
}

}  // namespace sim
