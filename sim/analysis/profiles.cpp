// Velocity bins, profile and field; see profiles.h.
#include "sim/analysis/profiles.h"

#include "sim/analysis/checks.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace sim {

using namespace analysis_detail;

// --- Velocity bins, profile and field ---

void VelocityBins::Component::add(double v_sum, double n) {
  if (n == 0) return;  // V = 0, n = 0: adds nothing to any sum
  if (!has_shift) {
    shift = v_sum / n;
    has_shift = true;
  }
  const double v = v_sum - shift * n;
  sum += v;
  sum_sq += v * v;
  sum_cross += v * n;
}

void VelocityBins::add_snapshot(const std::vector<std::int64_t>& count,
                                const std::vector<double>& sum_vy,
                                const std::vector<double>& sum_vz) {
  require(count.size() == bins_.size() && sum_vy.size() == bins_.size() &&
              sum_vz.size() == bins_.size(),
          "velocity bins: one count and two sums per bin");
  for (std::size_t b = 0; b < bins_.size(); ++b) {
    const auto n = static_cast<double>(count[b]);
    bins_[b].count += n;
    bins_[b].count_sq += n * n;
    bins_[b].vy.add(sum_vy[b], n);
    bins_[b].vz.add(sum_vz[b], n);
  }
  ++snapshots_;
}

BinStats VelocityBins::stats(std::size_t bin) const {
  const Bin& b = bins_.at(bin);
  BinStats st;
  st.count = static_cast<std::int64_t>(b.count);
  const auto one = [&](const Component& c, double& mean, double& se) {
    if (b.count == 0) {
      mean = se = kNaN;
      return;
    }
    const double m = c.sum / b.count;  // mean - shift
    mean = c.shift + m;
    if (snapshots_ < 2) {
      se = kNaN;
      return;
    }
    const double resid = c.sum_sq - 2 * m * c.sum_cross + m * m * b.count_sq;
    const double s = static_cast<double>(snapshots_);
    se = std::sqrt(std::max(0.0, resid) * s / (s - 1)) / b.count;
  };
  one(b.vy, st.mean_vy, st.se_vy);
  one(b.vz, st.mean_vz, st.se_vz);
  return st;
}

VelocityProfile::VelocityProfile(double height, double half_thickness, int bins)
    : height_(height), half_thickness_(half_thickness), bins_(bins) {
  require(std::isfinite(height), "velocity profile: height must be finite");
  require_positive(half_thickness, "velocity profile: half_thickness");
  require(bins >= 1, "velocity profile: bins must be >= 1 (got " + std::to_string(bins) + ")");
  acc_ = VelocityBins(static_cast<std::size_t>(bins));
}

void VelocityProfile::add(const Snapshot& s) {
  require_particles(s);
  require(s.vy.size() == s.size() && s.vz.size() == s.size(),
          "snapshot: velocities and positions of unequal size");
  if (acc_.snapshots() == 0) width_ = s.box.ly;
  require(same_length(s.box.ly, width_), "velocity profile: the column width changed");
  const auto nb = static_cast<std::size_t>(bins_);
  std::vector<std::int64_t> count(nb, 0);
  std::vector<double> vy(nb, 0.0), vz(nb, 0.0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (std::abs(s.z[i] - height_) > half_thickness_) continue;
    const auto j = static_cast<std::size_t>(
        std::clamp(static_cast<int>(s.y[i] / width_ * bins_), 0, bins_ - 1));
    ++count[j];
    vy[j] += s.vy[i];
    vz[j] += s.vz[i];
  }
  acc_.add_snapshot(count, vy, vz);
}

std::vector<ProfileBin> VelocityProfile::bins() const {
  std::vector<ProfileBin> out(static_cast<std::size_t>(bins_));
  for (int j = 0; j < bins_; ++j) {
    const auto jj = static_cast<std::size_t>(j);
    out[jj].y = (j + 0.5) * width_ / bins_;
    out[jj].stats = acc_.stats(jj);
  }
  return out;
}

VelocityField::VelocityField(int ny, int nz) : ny_(ny), nz_(nz) {
  require(ny >= 1 && nz >= 1, "velocity field: ny, nz must be >= 1");
  acc_ = VelocityBins(static_cast<std::size_t>(ny) * static_cast<std::size_t>(nz));
}

void VelocityField::add(const Snapshot& s) {
  require_particles(s);
  require(s.vy.size() == s.size() && s.vz.size() == s.size(),
          "snapshot: velocities and positions of unequal size");
  if (acc_.snapshots() == 0) {
    ly_ = s.box.ly;
    lz_ = s.box.lz;
  }
  require(same_length(s.box.ly, ly_) && same_length(s.box.lz, lz_),
          "velocity field: the column changed");
  std::vector<std::int64_t> count(acc_.size(), 0);
  std::vector<double> vy(acc_.size(), 0.0), vz(acc_.size(), 0.0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const int j = std::clamp(static_cast<int>(s.y[i] / ly_ * ny_), 0, ny_ - 1);
    const int k = std::clamp(static_cast<int>(s.z[i] / lz_ * nz_), 0, nz_ - 1);
    const std::size_t c = cell_index(j, k, ny_);
    ++count[c];
    vy[c] += s.vy[i];
    vz[c] += s.vz[i];
  }
  acc_.add_snapshot(count, vy, vz);
}

std::vector<FieldCell> VelocityField::cells() const {
  std::vector<FieldCell> out(acc_.size());
  for (int k = 0; k < nz_; ++k)
    for (int j = 0; j < ny_; ++j) {
      const std::size_t c = cell_index(j, k, ny_);
      out[c].y = (j + 0.5) * ly_ / ny_;
      out[c].z = (k + 0.5) * lz_ / nz_;
      out[c].stats = acc_.stats(c);
    }
  return out;
}

}  // namespace sim
