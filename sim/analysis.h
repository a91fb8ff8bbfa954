// Analysis: the quantities the seed paper reports (docs/model.md section 5), as pure functions and
// accumulators over Snapshots and GasFields, for `fluidbed reproduce` (issue 6). No I/O, no
// threads.
//
// --- Index ---
// Minimum fluidization: Ergun and Wen-Yu u_mf (sim/correlations.h) · u_mf from a defluidization
// curve · Mixing: DM (seed Eq. 15) in sampling boxes, Lacey · Fractional fluidization · Particle
// velocity profiles and field · Where bubbles rise
//
// Conventions (docs/model.md section 1): Y = 0 is the upper wall, Y = W the lower wall; "naturally
// vertical" a_vert = a_z cos(theta) - a_y sin(theta). Accumulators take the snapshots fed to them
// as the independent samples of their standard errors: feed snapshots spaced further apart than
// the flow's correlation time (bubble period, ~0.1-0.5 s here) or the errors come out too small.
// Functions throw std::invalid_argument naming the problem when given inputs they cannot use.
#pragma once

#include "sim/correlations.h"
#include "sim/snapshot.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sim {

// --- u_mf from a defluidization curve (docs/model.md section 5, "Pressure drop vs U, u_mf") ---

// One held level of the sweep.
struct PressureLevel {
  double u = 0;      // superficial gas velocity, m/s (>= 0)
  double dp = 0;     // time-averaged bed pressure drop, Pa
  double dp_se = 0;  // standard error of dp, Pa; all > 0 (weighted fit) or all 0 (unweighted)
};

// The fixed-bed branch, fitted through the origin (no gas, no pressure drop):
//   ergun:  dP = a U + b U^2, Ergun's form (default). For 4 mm particles Re_p ~ 500 at u_mf,
//           where Ergun's inertial term is ~10x its viscous term: a straight line is the wrong
//           shape and puts u_mf where the chord, not the curve, meets the plateau (on the
//           test's Ergun-shaped curve: 3.06 m/s for a true 2.13 m/s).
//   linear: dP = a U, Darcy's law (fine powders, Re_p << 10; or too few low-U points).
enum class FixedBedFit { ergun, linear };

struct UmfFit {
  double umf = 0;                             // where the fixed-bed fit meets the plateau, m/s
  double umf_uncertainty = 0;                 // 1-sigma, propagated from the fits (below), m/s
  double plateau_dp = 0;                      // (weighted) mean dP of the plateau points, Pa
  double plateau_dp_uncertainty = 0;          // its 1-sigma, Pa
  std::size_t break_index = 0;                // levels[0, break_index) fixed bed, the rest plateau
  double fixed_slope = 0;                     // a, Pa s/m
  double fixed_quadratic = 0;                 // b, Pa s^2/m^2 (0 for FixedBedFit::linear)
  double cov_aa = 0, cov_ab = 0, cov_bb = 0;  // covariance of (a, b) as used for umf_uncertainty
  double cost = 0;              // chi^2 (weighted) or sum of squares (Pa^2) at the chosen split
  double fixed_chi2_dof = 0;    // chi^2 / dof of the fixed-bed fit (weighted; NaN with no dof)
  double plateau_chi2_dof = 0;  // ... of the plateau (weighted; NaN with one point)
  bool weighted = false;        // dp_se were given
  bool break_in_gap = false;    // levels[break-1].u <= umf <= levels[break].u (a clean knee)
  std::vector<PressureLevel> levels;  // the input, sorted by U
  std::vector<double> split_cost;     // cost of each break index (NaN where not tried/invalid)
};

// Fits the fixed-bed branch on the levels below a break and the plateau (a constant) on those at
// and above it, for every break with >= 2 points on each side; keeps the break of least total
// cost (chi^2 with weights 1/dp_se^2, else the plain sum of squares). u_mf solves
// a U + b U^2 = plateau_dp (smallest positive root). Errors: the covariance of (a, b) and the
// variance of the plateau mean are those of the weighted fits, each scaled by its chi^2/dof when
// that exceeds 1 (Birge ratio: scatter beyond the stated errors widens the band, never narrows
// it); unweighted, one noise level is estimated from both branches' residuals (n - p - 1 dof).
// They go to u_mf to first order: du = (dP - da U - db U^2) / (a + 2 b U). The choice of the
// break is not part of the error (with well-separated levels it is unambiguous).
// Throws std::invalid_argument for fewer than 2 points on either branch (n < 4), a non-finite
// or negative input, mixed zero/non-zero dp_se, or when no break gives a fit that meets the
// plateau at U > 0.
UmfFit detect_umf(std::vector<PressureLevel> levels, FixedBedFit model = FixedBedFit::ergun);

// --- Mixing (docs/model.md section 5, "Degree of mixedness") ---

// A sampling box in the column's Y-Z plane, through the whole depth X. y as fractions of the width
// W (0 = upper wall), z as fractions of a reference bed height (pass the settled bed height, so
// the boxes stay put while the bed expands). A particle belongs to a box when its centre lies in
// [lo, hi) both ways.
struct SamplingBox {
  std::string name;
  double y_lo = 0, y_hi = 0;  // fractions of W
  double z_lo = 0, z_hi = 0;  // fractions of the reference bed height
};

// The seed's Fig. 8 (where A-D sit) is missing from our copy and docs/model.md leaves the layout
// open. This one puts a box in each quadrant of the settled bed, 0.3 W x 0.3 h each, inset 0.1 from
// the walls, the distributor and the surface, and 0.2 apart:
//   A: y 0.1-0.4, z 0.1-0.4 (upper wall, bottom)   B: y 0.6-0.9, z 0.1-0.4 (lower wall, bottom)
//   C: y 0.1-0.4, z 0.6-0.9 (upper wall, top)      D: y 0.6-0.9, z 0.6-0.9 (lower wall, top)
// Either tracer layout of the case file (median split of the naturally vertical height, so
// x_c = 1/2, or left/right halves) then starts with two boxes all group 0 and two all group 1:
// DM = 0 at t = 0 (upright; for the default 0.4 m bed also at 30 deg, where the level interface
// and surface still clear the box corners by >= 5 mm). For the default bed a box holds ~1900
// particles, so a random mixture scores DM ~ 1 - 1/sqrt(1900) = 0.977.
std::vector<SamplingBox> default_sampling_boxes();

struct BoxSample {
  std::string name;
  std::int64_t particles = 0;  // n_i, particles in the box
  std::int64_t group1 = 0;     // of which group 1
  double fraction = 0;         // x_i = group1 / particles (NaN when empty)
};

struct MixingResult {
  double dm = 0;         // seed Eq. 15 over the occupied boxes; NaN if none or x_c is 0 or 1
  double dm_random = 0;  // 1 - sqrt(mean_i 1/n_i): the score of a random mixture (below)
  double x_c = 0;        // group-1 number fraction over all particles, -
  int boxes_used = 0;    // N, occupied boxes
  std::vector<BoxSample> boxes;
};

// Seed Eq. 15 as docs/model.md section 5 writes it (no typo to correct in the formula):
//   DM = 1 - sqrt( (1/N) sum_i (x_i - x_c)^2 / (x_c (1 - x_c)) ),
// x_i the group-1 number fraction in box i, x_c that of all particles (group 1 = tracer, every
// other group value counts as "not group 1"). 0 = fully segregated, 1 = every box at x_c.
// The seed says a random mixture scores 1; docs/model.md corrects that: binomial sampling gives
// E (x_i - x_c)^2 = x_c (1 - x_c) / n_i, so a random mixture sits near dm_random (one sample
// scatters about it: with N = 4 boxes, 1 - DM ~ chi_4/2 / sqrt(n), mean 0.94/sqrt(n)).
MixingResult degree_of_mixing(const Snapshot& s, const std::vector<SamplingBox>& boxes,
                              double bed_height);

struct LaceyResult {
  double index = 0;                // M = (s0^2 - s^2) / (s0^2 - sR^2); NaN with one group
  double variance = 0;             // s^2, particle-weighted over occupied cells, -
  double segregated_variance = 0;  // s0^2 = x_c (1 - x_c)
  double random_variance = 0;      // sR^2 = s0^2 / n
  double particles_per_cell = 0;   // n, mean particles per occupied cell (docs/model.md: report it)
  int occupied_cells = 0;
};

// The Lacey index of docs/model.md section 5 over ny x nz cells of the whole column; the same
// number as lacey_index() (sim/mixing.h), with its parts.
LaceyResult lacey_mixing(const Snapshot& s, int ny, int nz);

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

// --- Particle velocity profiles and field (docs/model.md section 5, seed Figs. 4 and 5) ---

// Mean and standard error of v_y, v_z in one bin over the snapshots fed. The mean pools every
// particle sample (sum v / sum n: a particle-weighted time average); the error is that of a
// ratio estimator with the snapshots as the independent samples:
//   se^2 = S/(S-1) sum_s (V_s - mean n_s)^2 / (sum_s n_s)^2,
// V_s, n_s the velocity sum and count of snapshot s, S snapshots (those with n_s = 0 included).
// For equal n_s it is the usual sd/sqrt(S) of the snapshot means.
struct BinStats {
  double mean_vy = 0, se_vy = 0;  // m/s (NaN when the bin never held a particle; se: S < 2)
  double mean_vz = 0, se_vz = 0;  // m/s
  std::int64_t count = 0;         // particle samples over all snapshots
};

// The accumulator behind the profile and the field: per-bin sums of the snapshot sums.
class VelocityBins {
 public:
  explicit VelocityBins(std::size_t bins = 0) : bins_(bins) {}
  // One snapshot: per bin its particle count and the sums of v_y and v_z (all the same length).
  void add_snapshot(const std::vector<std::int64_t>& count, const std::vector<double>& sum_vy,
                    const std::vector<double>& sum_vz);
  BinStats stats(std::size_t bin) const;
  std::size_t size() const { return bins_.size(); }
  std::int64_t snapshots() const { return snapshots_; }

 private:
  // One velocity component; sums of V' = V - shift n (shift: the first snapshot mean of the bin,
  // against cancellation when the spread is small against the mean).
  struct Component {
    bool has_shift = false;
    double shift = 0, sum = 0, sum_sq = 0, sum_cross = 0;
    void add(double v_sum, double n);
  };
  struct Bin {
    double count = 0, count_sq = 0;
    Component vy, vz;
  };
  std::vector<Bin> bins_;
  std::int64_t snapshots_ = 0;
};

struct ProfileBin {
  double y = 0;  // bin centre, m
  BinStats stats;
};

// Time-averaged particle v_y, v_z against Y in the slab |z - height| <= half_thickness (column Z;
// the paper's "H = 0.09, 0.49, 0.69 m"), in `bins` equal bins across W. Fig. 4.
class VelocityProfile {
 public:
  VelocityProfile(double height, double half_thickness, int bins);
  void add(const Snapshot& s);  // the width must not change between calls
  std::vector<ProfileBin> bins() const;
  std::int64_t snapshots() const { return acc_.snapshots(); }

 private:
  double height_, half_thickness_;
  int bins_;
  double width_ = 0;
  VelocityBins acc_;
};

struct FieldCell {
  double y = 0, z = 0;  // cell centre, m
  BinStats stats;
};

// Time-averaged particle velocity on ny x nz cells of the whole column (index k * ny + j, as
// GasField), for the circulation arrows of Fig. 5.
class VelocityField {
 public:
  VelocityField(int ny, int nz);
  void add(const Snapshot& s);  // the box must not change between calls
  std::vector<FieldCell> cells() const;
  std::int64_t snapshots() const { return acc_.snapshots(); }

 private:
  int ny_, nz_;
  double ly_ = 0, lz_ = 0;
  VelocityBins acc_;
};

// --- Where bubbles rise (docs/model.md section 5, "Bubbles"; issue 6) ---

// Which gas cells are inside the bed, given its mean height h:
//   flat:  below z = h (the surface square to the column axis);
//   level: below the naturally horizontal plane through (W/2, h), z_s(y) = h + (y - W/2)
//          tan(theta). A tilted bed's surface is roughly level, so at 30 deg it stands ~W tan(30)
//          = 0.087 m higher at the lower wall than at the upper one: "flat" would count freeboard
//          cells on the upper-wall side as bed and report bubbles there that are not. Default.
// A cell counts with the fraction of its height below the surface at its centre's y.
enum class BedSurface { flat, level };

struct WallSideVoidage {
  int snapshots = 0;              // snapshots used (those with bed on both sides)
  double upper_voidage = 0;       // time-averaged mean eps of the bed in the upper-wall half, -
  double lower_voidage = 0;       // ... in the lower-wall half (y > W/2), -
  double ratio = 0;               // upper_voidage / lower_voidage
  double ratio_se = 0;            // its standard error over snapshots (delta method; NaN: S < 2)
  double upper_bubble_area = 0;   // time-averaged area of cells with eps >= bubble_eps, m^2
  double lower_bubble_area = 0;   //   (Y-Z plane area, per half)
  double bubble_upper_share = 0;  // upper / (upper + lower) bubble area; NaN with no bubble
};

// The upper-wall half (0 <= y < W/2) against the lower-wall half of the bed, time-averaged over
// the GasFields fed: > 1 means the voids sit on the upper-wall side (the paper at 30 deg), ~1
// central (0 deg). Each snapshot's half-means are area-weighted over the in-bed cells (a cell
// straddling y = W/2 is split between the halves); the time average gives each snapshot one vote.
class WallSideVoidageAccumulator {
 public:
  explicit WallSideVoidageAccumulator(BedSurface surface = BedSurface::level,
                                      double bubble_eps = 0.8);
  void add(const GasField& gas, double bed_height, double angle_deg);
  void add(const Snapshot& s);  // s.gas, s.diagnostics.bed_height, s.angle_deg
  WallSideVoidage result() const;

 private:
  BedSurface surface_;
  double bubble_eps_;
  std::vector<double> upper_, lower_;            // per snapshot mean eps
  std::vector<double> upper_area_, lower_area_;  // per snapshot bubble area, m^2
};

}  // namespace sim
