// Fractional fluidization (docs/model.md section 5): the naturally vertical superficial gas
// velocity across the bed and the share of the width where it reaches u_mf. See sim/analysis.h.
#pragma once

#include "sim/snapshot.h"

#include <vector>

namespace sim {

// --- Fractional fluidization (docs/model.md section 5) ---

// Per gas cell, the naturally vertical superficial gas velocity eps (u_z cos(theta) - u_y
// sin(theta)), m/s (GasField's u is interstitial, hence the eps).
std::vector<double> vertical_superficial_velocity(const GasField& gas, double angle_deg);

// Time average, across W, of the naturally vertical superficial gas velocity, each snapshot's
// column value being the mean over the gas cells whose centre lies in [z_lo, z_hi] (the paper
// finds it "changes insignificantly with respect to the vertical distance", seed section 4.3;
// choose a band inside the bed, clear of the distributor and the surface). Fig. 6.
class VerticalGasProfile {
 public:
  VerticalGasProfile(double z_lo, double z_hi);
  void add(const GasField& gas, double angle_deg);  // the grid must not change between calls
  void add(const Snapshot& s);                      // s.gas at s.angle_deg
  int snapshots() const { return snapshots_; }
  std::vector<double> y() const;               // column centres, m
  std::vector<double> mean() const;            // m/s per column
  std::vector<double> standard_error() const;  // over snapshots, m/s (NaN below 2 snapshots)
  double width() const { return ny_ * dy_; }   // W, m

 private:
  double z_lo_, z_hi_;
  int ny_ = 0, nz_ = 0;
  double dy_ = 0, dz_ = 0;
  int snapshots_ = 0;
  std::vector<double> mean_, m2_;
};

// docs/model.md section 5: the fluidized fraction is the share of the bed cross-section whose local
// superficial vertical gas velocity is >= u_mf of the vertical bed (pass u_mf(0 deg), measured or
// Ergun). The cross-section is the width W; u(y) is taken piecewise linear between column
// centres and constant in the half cells at the walls, so the fraction resolves crossings inside
// a cell (counting whole cells instead moves it by at most 1/ny). In [0, 1].
double fluidized_fraction(const std::vector<double>& y, const std::vector<double>& u, double width,
                          double umf);
double fluidized_fraction(const VerticalGasProfile& profile, double umf);

}  // namespace sim
