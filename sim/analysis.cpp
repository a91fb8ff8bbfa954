// Analysis of runs (docs/model.md section 5): u_mf detection, DM and Lacey, fractional
// fluidization, velocity profiles and field, wall-side voidage. See analysis.h for the definitions.
//
// --- Index ---
// Checks · u_mf detection · Mixing · Fractional fluidization · Velocity bins,
// profile and field · Wall-side voidage
#include "sim/analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kFaceSnap = 1e-9;  // cell fractions this close to 0 or 1 are rounding, -

// --- Checks ---

std::string number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

void require_positive(double v, const char* name) {
  require(v > 0 && std::isfinite(v),
          std::string(name) + ": must be > 0 and finite (got " + number(v) + ")");
}

void require_angle(double angle_deg) {
  require(angle_deg >= 0 && angle_deg < 90,
          "angle_deg: must be in [0, 90) (got " + number(angle_deg) + ")");
}

void require_gas(const GasField& gas) {
  const auto cells =
      static_cast<std::size_t>(std::max(gas.ny, 0)) * static_cast<std::size_t>(std::max(gas.nz, 0));
  require(gas.ny > 0 && gas.nz > 0 && !gas.empty(), "gas field: empty (the gas is off)");
  require(gas.eps.size() == cells && gas.uy.size() == cells && gas.uz.size() == cells,
          "gas field: eps, uy, uz must hold ny * nz = " + std::to_string(cells) + " cells");
  require(gas.dy > 0 && gas.dz > 0, "gas field: cell size dy, dz must be > 0");
}

void require_particles(const Snapshot& s) {
  require(s.y.size() == s.size() && s.z.size() == s.size(), "snapshot: x, y, z of unequal size");
  require(s.box.ly > 0 && s.box.lz > 0, "snapshot: box width and height must be > 0");
}

bool same_length(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(a, b); }

std::size_t cell_index(int j, int k, int ny) {
  return static_cast<std::size_t>(k) * static_cast<std::size_t>(ny) + static_cast<std::size_t>(j);
}

// --- u_mf detection: the two branch fits ---

struct BranchFit {
  bool ok = false;
  double a = 0, b = 0;               // fixed bed: dP = a U + b U^2; plateau: a = mean
  double caa = 0, cab = 0, cbb = 0;  // (X^T W X)^-1, before any scaling
  double cost = 0;                   // weighted sum of squared residuals
  int dof = 0;
};

double weight(const PressureLevel& l, bool weighted) {
  return weighted ? 1 / (l.dp_se * l.dp_se) : 1.0;
}

// Weighted least squares through the origin over levels [0, n).
BranchFit fit_fixed_bed(const std::vector<PressureLevel>& lv, std::size_t n, FixedBedFit model,
                        bool weighted) {
  double s11 = 0, s12 = 0, s22 = 0, r1 = 0, r2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = weight(lv[i], weighted), u = lv[i].u, u2 = u * u;
    s11 += w * u2;
    s12 += w * u2 * u;
    s22 += w * u2 * u2;
    r1 += w * u * lv[i].dp;
    r2 += w * u2 * lv[i].dp;
  }
  BranchFit f;
  if (model == FixedBedFit::linear) {
    if (!(s11 > 0)) return f;
    f.a = r1 / s11;
    f.caa = 1 / s11;
    f.dof = static_cast<int>(n) - 1;
  } else {
    const double det = s11 * s22 - s12 * s12;
    // Fewer than two distinct U > 0 make the normal equations singular (det = 0 exactly in
    // exact arithmetic; the relative guard catches its rounding).
    if (!(det > 1e-12 * s11 * s22)) return f;
    f.a = (s22 * r1 - s12 * r2) / det;
    f.b = (s11 * r2 - s12 * r1) / det;
    f.caa = s22 / det;
    f.cab = -s12 / det;
    f.cbb = s11 / det;
    f.dof = static_cast<int>(n) - 2;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double r = lv[i].dp - f.a * lv[i].u - f.b * lv[i].u * lv[i].u;
    f.cost += weight(lv[i], weighted) * r * r;
  }
  f.ok = true;
  return f;
}

// Weighted mean over levels [first, end).
BranchFit fit_plateau(const std::vector<PressureLevel>& lv, std::size_t first, bool weighted) {
  double sw = 0, swd = 0;
  for (std::size_t i = first; i < lv.size(); ++i) {
    const double w = weight(lv[i], weighted);
    sw += w;
    swd += w * lv[i].dp;
  }
  BranchFit f;
  f.a = swd / sw;
  f.caa = 1 / sw;
  for (std::size_t i = first; i < lv.size(); ++i) {
    const double r = lv[i].dp - f.a;
    f.cost += weight(lv[i], weighted) * r * r;
  }
  f.dof = static_cast<int>(lv.size() - first) - 1;
  f.ok = true;
  return f;
}

// Smallest positive root of a U + b U^2 = p, or NaN. Written as 2p / (a + sqrt(a^2 + 4bp)) so
// that b -> 0 gives p/a without cancelling.
double crossing(double a, double b, double p) {
  if (!(p > 0)) return kNaN;
  const double disc = a * a + 4 * b * p;
  if (!(disc >= 0)) return kNaN;
  const double q = a + std::sqrt(disc);
  return q > 0 ? 2 * p / q : kNaN;
}

// --- Mixing ---

bool in_box(double y, double z, const SamplingBox& b, double width, double height) {
  return y >= b.y_lo * width && y < b.y_hi * width && z >= b.z_lo * height && z < b.z_hi * height;
}

}  // namespace

// --- u_mf detection ---

UmfFit detect_umf(std::vector<PressureLevel> levels, FixedBedFit model) {
  const std::size_t n = levels.size();
  require(n >= 4, "defluidization curve: " + std::to_string(n) +
                      " levels; need at least 2 on the fixed-bed branch and 2 on the plateau");
  std::size_t with_se = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const PressureLevel& l = levels[i];
    const std::string at = "defluidization curve level " + std::to_string(i) + ": ";
    require(l.u >= 0 && std::isfinite(l.u),
            at + "u must be >= 0 and finite (got " + number(l.u) + ")");
    require(std::isfinite(l.dp), at + "dp must be finite (got " + number(l.dp) + ")");
    require(l.dp_se >= 0 && std::isfinite(l.dp_se),
            at + "dp_se must be >= 0 and finite (got " + number(l.dp_se) + ")");
    if (l.dp_se > 0) ++with_se;
  }
  require(with_se == 0 || with_se == n,
          "defluidization curve: dp_se must be given (> 0) for every level or for none (" +
              std::to_string(with_se) + " of " + std::to_string(n) + " given)");
  const bool weighted = with_se == n;
  std::stable_sort(levels.begin(), levels.end(),
                   [](const PressureLevel& p, const PressureLevel& q) { return p.u < q.u; });

  UmfFit out;
  out.weighted = weighted;
  out.split_cost.assign(n + 1, kNaN);
  BranchFit best_fixed, best_plateau;
  double best_umf = kNaN;
  for (std::size_t m = 2; m + 2 <= n; ++m) {
    const BranchFit fixed = fit_fixed_bed(levels, m, model, weighted);
    if (!fixed.ok) continue;
    const BranchFit plateau = fit_plateau(levels, m, weighted);
    const double umf = crossing(fixed.a, fixed.b, plateau.a);
    if (!std::isfinite(umf)) continue;
    const double cost = fixed.cost + plateau.cost;
    out.split_cost[m] = cost;
    if (std::isfinite(best_umf) && !(cost < out.cost)) continue;
    out.cost = cost;
    out.break_index = m;
    best_fixed = fixed;
    best_plateau = plateau;
    best_umf = umf;
  }
  require(std::isfinite(best_umf),
          "defluidization curve: no break point gives a fixed-bed fit that meets the plateau at "
          "U > 0 (is the plateau dP > 0 and the low-U branch rising?)");

  // Error scaling (analysis.h): Birge ratio per branch (weighted) or one pooled noise level.
  double fixed_scale = 1, plateau_scale = 1;
  if (weighted) {
    out.fixed_chi2_dof = best_fixed.dof > 0 ? best_fixed.cost / best_fixed.dof : kNaN;
    out.plateau_chi2_dof = best_plateau.dof > 0 ? best_plateau.cost / best_plateau.dof : kNaN;
    if (best_fixed.dof > 0) fixed_scale = std::max(1.0, out.fixed_chi2_dof);
    if (best_plateau.dof > 0) plateau_scale = std::max(1.0, out.plateau_chi2_dof);
  } else {
    out.fixed_chi2_dof = out.plateau_chi2_dof = kNaN;
    const int dof = best_fixed.dof + best_plateau.dof;  // n - p - 1 >= 1 since n >= 4, p <= 2
    const double sigma2 = out.cost / dof;
    fixed_scale = plateau_scale = sigma2;
  }
  out.levels = levels;
  out.umf = best_umf;
  out.fixed_slope = best_fixed.a;
  out.fixed_quadratic = best_fixed.b;
  out.cov_aa = best_fixed.caa * fixed_scale;
  out.cov_ab = best_fixed.cab * fixed_scale;
  out.cov_bb = best_fixed.cbb * fixed_scale;
  out.plateau_dp = best_plateau.a;
  const double var_p = best_plateau.caa * plateau_scale;
  out.plateau_dp_uncertainty = std::sqrt(var_p);
  // F(U; a, b, P) = a U + b U^2 - P = 0: dU = -(U da + U^2 db - dP) / (a + 2 b U).
  const double u = best_umf, slope = out.fixed_slope + 2 * out.fixed_quadratic * u;
  const double var_fit =
      u * u * out.cov_aa + 2 * u * u * u * out.cov_ab + u * u * u * u * out.cov_bb;
  out.umf_uncertainty = std::sqrt(std::max(0.0, var_fit) + var_p) / slope;
  const std::size_t m = out.break_index;
  out.break_in_gap = levels[m - 1].u <= u && u <= levels[m].u;
  return out;
}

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

// --- Fractional fluidization ---

std::vector<double> vertical_superficial_velocity(const GasField& gas, double angle_deg) {
  require_gas(gas);
  require_angle(angle_deg);
  const double theta = angle_deg * std::numbers::pi / 180;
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

// --- Wall-side voidage ---

WallSideVoidageAccumulator::WallSideVoidageAccumulator(BedSurface surface, double bubble_eps)
    : surface_(surface), bubble_eps_(bubble_eps) {
  require(bubble_eps > 0 && bubble_eps <= 1,
          "wall-side voidage: bubble_eps must be in (0, 1] (got " + number(bubble_eps) + ")");
}

void WallSideVoidageAccumulator::add(const GasField& gas, double bed_height, double angle_deg) {
  require_gas(gas);
  require_angle(angle_deg);
  require(bed_height >= 0 && std::isfinite(bed_height),
          "wall-side voidage: bed_height must be >= 0 and finite (got " + number(bed_height) + ")");
  const double width = gas.ny * gas.dy, half = width / 2;
  const double tilt =
      surface_ == BedSurface::level ? std::tan(angle_deg * std::numbers::pi / 180) : 0.0;
  double w_up = 0, w_lo = 0, e_up = 0, e_lo = 0, b_up = 0, b_lo = 0;
  for (int j = 0; j < gas.ny; ++j) {
    const double yc = (j + 0.5) * gas.dy;
    // Share of the column in the upper-wall half: 1, 0, or 1/2 for the middle one of an odd ny
    // (from the index, so that rounding leaks nothing into the other half).
    const double up = std::clamp(0.5 * gas.ny - j, 0.0, 1.0);
    const double surface = bed_height + (yc - half) * tilt;
    for (int k = 0; k < gas.nz; ++k) {
      // Share of the cell's height below the surface; a surface on a cell face (to rounding,
      // 1e-9 of a cell) counts the cell whole or not at all.
      double in_bed = std::clamp((surface - k * gas.dz) / gas.dz, 0.0, 1.0);
      if (in_bed < kFaceSnap) break;  // the cells above are outside the bed too
      if (in_bed > 1 - kFaceSnap) in_bed = 1;
      const double area = gas.dy * gas.dz * in_bed, eps = gas.eps[cell_index(j, k, gas.ny)];
      const bool bubble = eps >= bubble_eps_;
      w_up += area * up;
      w_lo += area * (1 - up);
      e_up += area * up * eps;
      e_lo += area * (1 - up) * eps;
      b_up += bubble ? area * up : 0;
      b_lo += bubble ? area * (1 - up) : 0;
    }
  }
  if (!(w_up > 0 && w_lo > 0)) return;  // no bed on one side: nothing to compare
  upper_.push_back(e_up / w_up);
  lower_.push_back(e_lo / w_lo);
  upper_area_.push_back(b_up);
  lower_area_.push_back(b_lo);
}

void WallSideVoidageAccumulator::add(const Snapshot& s) {
  add(s.gas, s.diagnostics.bed_height, s.angle_deg);
}

WallSideVoidage WallSideVoidageAccumulator::result() const {
  WallSideVoidage r;
  r.snapshots = static_cast<int>(upper_.size());
  if (r.snapshots == 0) {
    r.upper_voidage = r.lower_voidage = r.ratio = r.ratio_se = kNaN;
    r.upper_bubble_area = r.lower_bubble_area = r.bubble_upper_share = kNaN;
    return r;
  }
  const double s = r.snapshots;
  for (int i = 0; i < r.snapshots; ++i) {
    const auto ii = static_cast<std::size_t>(i);
    r.upper_voidage += upper_[ii] / s;
    r.lower_voidage += lower_[ii] / s;
    r.upper_bubble_area += upper_area_[ii] / s;
    r.lower_bubble_area += lower_area_[ii] / s;
  }
  r.ratio = r.upper_voidage / r.lower_voidage;
  // Delta method for a ratio of means: var(R) = var(u_s - R l_s) / (S l^2); sum(u_s - R l_s) = 0.
  if (r.snapshots >= 2) {
    double ss = 0;
    for (std::size_t i = 0; i < upper_.size(); ++i) {
      const double d = upper_[i] - r.ratio * lower_[i];
      ss += d * d;
    }
    r.ratio_se = std::sqrt(ss / (s - 1) / s) / r.lower_voidage;
  } else {
    r.ratio_se = kNaN;
  }
  const double bubbles = r.upper_bubble_area + r.lower_bubble_area;
  r.bubble_upper_share = bubbles > 0 ? r.upper_bubble_area / bubbles : kNaN;
  return r;
}

}  // namespace sim
