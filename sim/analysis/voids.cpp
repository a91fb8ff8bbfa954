// Wall-side voidage; see voids.h (the void classifier is in void_kind.cpp).
#include "sim/analysis/voids.h"

#include "sim/analysis/checks.h"
#include "sim/angles.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

namespace sim {

using namespace analysis_detail;

namespace {

constexpr double kFaceSnap = 1e-9;  // cell fractions this close to 0 or 1 are rounding, -

}  // namespace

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
  const double tilt = surface_ == BedSurface::level ? std::tan(sim::radians(angle_deg)) : 0.0;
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
