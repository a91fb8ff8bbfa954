// The paper's experiments, run headless on any bed a case file describes; one file per
// experiment under app/experiments/ (with the report writer, report.cpp, and the job scheduler,
// jobs.cpp). The paper's numbers come from reference.toml beside the case file.
// `fluidbed experiment umf CASE --angles 0,30 --out DIR`: the defluidization sweep of the seed's
// Fig. 2 at each angle, u_mf detected from it, next to Ergun (with the measured eps_mf, with g and
// with g cos theta) and Wen-Yu; DIR/results.json, DIR/report.md and DIR/dp_vs_u.png.
#pragma once

#include "sim/analysis.h"
#include "sim/case.h"
#include "sim/snapshot.h"

#include <filesystem>
#include <memory>
#include <vector>

namespace app {

struct UmfSweep {
  double fluidize_velocity = 4.5;  // m/s, to loosen the settled bed first (the paper)
  double fluidize_time = 1.0;      // s at that velocity
  // Held levels, from high to low (the defluidization branch), m/s.
  std::vector<double> levels = {4.5,  4.0, 3.5,  3.0, 2.75, 2.5, 2.25, 2.0,
                                1.75, 1.5, 1.25, 1.0, 0.75, 0.5, 0.25};
  double hold = 0.6;  // s each level is held
  double skip = 0.2;  // s of it discarded (the transient after the step in U)
  int batches = 8;    // batch means of the averaged part: UmfLevel::dp_se_batch (for comparison)
  // The reduced sweep for CI (`--quick`): fewer levels, shorter holds.
  static UmfSweep quick();
  // The sweep a case's [experiment] section describes.
  static UmfSweep of(const sim::ExperimentConfig& experiment);
};

struct UmfLevel {
  double u = 0;  // m/s
  // Mean bed pressure drop over the averaged part and its standard error, Pa: sim::correlated_mean
  // of the drop recorded every step (the bed breathes with a 0.2-0.5 s period, so the samples
  // are correlated over many steps).
  double dp = 0, dp_se = 0;
  double dp_tau_int = 0;        // its integrated autocorrelation time, s (a lower bound if not:)
  bool dp_se_reliable = false;  // the window resolved tau_int (else dp_se is the conservative one)
  double dp_se_batch = 0;       // the former error: sim::batch_se over UmfSweep::batches, Pa
  double dp_first_half = 0;     // mean over the first and the second half of the averaged part:
  double dp_second_half = 0;    // their difference shows whether the level had converged, Pa
  double voidage = 0;           // bed voidage 1 - solid fraction at the end of the level, -
  double bed_height = 0;        // m
  // RMS particle speed over the averaged part (every 10th step), m/s: near 0 in a fixed bed, the
  // mark of a level the gas keeps moving (a fluidized, lifted or slugging bed).
  double particle_speed = 0;
  // dP above 1.2x the bed weight per area (times cos theta): something other than the gas carries
  // the excess (a fluidized bed cannot hold more than its weight): the lid, or the walls'
  // friction on a plug. Such a level is kept in the results but left out of the u_mf fit.
  bool lid_supported = false;  // (and out of the figure)
  // The share of the held window in which a particle touched the lid (sampled every 10th step):
  // near 1 for a bed pressed against the lid, 0 for a plug held by the walls alone.
  double lid_contact = 0;
};

struct UmfAngle {
  double angle_deg = 0;
  std::vector<UmfLevel> levels;  // in the order held (high to low U)
  sim::UmfFit fit;               // detect_umf on the levels (Ergun-form fixed branch)
  // The same fit on the means of the first and of the second halves of the held windows (umf
  // and plateau_dp NaN where either fails).
  sim::UmfFit fit_first_half, fit_second_half;
  // Errors of u_mf (m/s) and of the plateau dP (Pa), 1-sigma. statistical: the fit's, from the
  // levels' dp_se (fit.umf_uncertainty, fit.plateau_dp_uncertainty) and the break's ambiguity
  // (fit.umf_break_uncertainty, fit.plateau_dp_break_uncertainty) in quadrature. protocol: half the
  // difference between the two half-window fits, |x_2 - x_1| / 2: a level still relaxing after
  // its step in U moves the second half's mean against the first's, and for a linear drift
  // |x_2 - x_1| / 2 is how far the full window's value sits from the second half's, the nearer
  // to steady state (a lower bound on the bias). On steady levels it is itself a noise term of
  // about the statistical size, so the total overstates by up to sqrt(2) there. total: the two in
  // quadrature (NaN when a half-window fit fails).
  double umf_uncertainty_statistical = 0, umf_uncertainty_protocol = 0, umf_uncertainty = 0;
  double plateau_dp_uncertainty_statistical = 0, plateau_dp_uncertainty_protocol = 0,
         plateau_dp_uncertainty = 0;
  // u_mf by each definition (sim::umf_readouts against the weight per area times cos theta);
  // readouts.fit is fit.umf.
  sim::UmfReadouts readouts;
  double eps_mf = 0;           // bed voidage at u_mf (interpolated between the levels), -
  double settled_height = 0;   // m, the poured bed before the gas went on
  double weight_per_area = 0;  // buoyant bed weight / cross-section, Pa (vertical)
  double ergun_g = 0, ergun_g_cos = 0, wen_yu = 0;  // u_mf correlations with eps_mf, m/s
  double wall_seconds = 0;
  bool settled = false;
};

// detect_umf on the levels the bed itself carried (lid-supported ones left out) and U = 0 (no gas,
// no drop): dP from the member `dp`, errors from `dp_se` (U = 0 gets the smallest, keeping it
// finite; all zero, an unweighted fit, when any level's is not finite and > 0).
sim::UmfFit fit_umf_levels(const std::vector<UmfLevel>& levels,
                           double UmfLevel::*dp = &UmfLevel::dp,
                           double UmfLevel::*dp_se = &UmfLevel::dp_se);

UmfAngle run_umf_sweep(const sim::Case& bed, double angle_deg, const UmfSweep& sweep,
                       bool progress);

// --- Runs at the bubbling velocity: bubbles, profiles, fractional fluidization, mixing ---

// One run per pouring (seed) and angle: pour and settle in the tilted column, switch the gas on at
// `velocity`, sample every `sample_every` s. The mixing indices are sampled from the moment the
// gas goes on; the time averages (voids, velocity profiles, gas velocity) start after `warmup`.
struct FluidizedRun {
  double velocity = 4.0;       // m/s (the paper's bubbling velocity)
  double warmup = 0.5;         // s after the gas goes on, not time-averaged
  double duration = 2.5;       // s time-averaged after that
  double sample_every = 0.02;  // s between the snapshots fed to the averages
  int pictures = 4;            // snapshots drawn (first seed), evenly over the averaged time
  int seeds = 1;               // pourings per angle: particles.seed, seed + 1, ...
  static FluidizedRun quick(double velocity = 4.0);  // 0.2 s + 1.3 s, 2 pictures (CI)
  static FluidizedRun of(const sim::ExperimentConfig& experiment);  // seeds = 1
  double total() const { return warmup + duration; }
};

// DM (seed Eq. 15, boxes A-D of sim::default_sampling_boxes) and the Lacey index against time
// since the gas went on, for one pouring.
struct MixingSeries {
  std::uint64_t seed = 0;
  double settled_height = 0;  // m, the reference height of the sampling boxes
  std::vector<double> t, dm, dm_random, lacey;
  double lacey_particles_per_cell = 0;               // n of the Lacey cells, time-averaged
  double dm_plateau = 0, lacey_plateau = 0;          // means over the second half of the run
  double dm_third_quarter = 0, dm_last_quarter = 0;  // means over its third and fourth quarters
};

// The Lacey cells: 5 x 20 over the column's Y-Z plane (as the UI's live plot).
inline constexpr int kLaceyCellsY = 5, kLaceyCellsZ = 20;

struct FluidizedAngle {
  double angle_deg = 0;
  int seeds = 0;
  // Where the voids rise (paper Fig. 3), all seeds pooled.
  sim::WallSideVoidage side;                        // upper- against lower-wall half of the bed
  int snapshots = 0;                                // snapshots averaged
  int none = 0, bubbles = 0, slugs = 0, plugs = 0;  // of which each kind
  std::vector<std::shared_ptr<const sim::Snapshot>> pictures;
  // Particle velocity profiles (Fig. 4) and field (Fig. 5), all seeds pooled.
  std::vector<double> heights;                         // column Z of the slabs, m
  std::vector<std::vector<sim::ProfileBin>> profiles;  // per height: v_y, v_z against Y
  std::vector<sim::FieldCell> field;                   // the time-averaged velocity field
  int field_ny = 0, field_nz = 0;
  // The naturally vertical superficial gas velocity against Y (Fig. 6), averaged over
  // z in [gas_z_lo, gas_z_hi] (0.25-0.75 of the first pouring's settled height), all seeds.
  std::vector<double> gas_y, gas_u, gas_u_se;
  double gas_z_lo = 0, gas_z_hi = 0, width = 0;
  // Mixing (Fig. 9), one series per seed.
  std::vector<MixingSeries> mixing;
  double wall_seconds = 0;
};

// The paper's heights (0.09, 0.49, 0.69 m) where the column reaches them, else 1/4, 1/2, 3/4 of
// the column.
std::vector<double> profile_heights(const sim::Case& bed);

// Slabs of +-1.5 particle diameters, 15 bins; field cells of 10 x 20 mm.
FluidizedAngle run_fluidized(const sim::Case& bed, double angle_deg, const FluidizedRun& run,
                             const std::vector<double>& heights, bool progress);

// u_mf's bias at the case's fidelity against "resolved", as the speed-against-error study measured
// it (app/studies/precision/measured_presets.h): part of u_mf's error bar.
struct UmfDtBias {
  bool found = false;     // false: not measured for this fidelity (the error bar leaves it out)
  double relative = 0;    // (u_mf at the preset - u_mf at resolved) / u_mf at resolved
  double half_width = 0;  // its 95% half-width over the study's pourings, relative (0: not given)
  double spread = 0;      // the study's pouring-to-pouring spread of that figure, relative
  std::string source;     // "docs/precision/presets.toml, DATE, BED"
};

// What the command line sets; the rest comes from the case's [experiment] section.
struct ExperimentOptions {
  std::vector<double> angles = {0, 10, 20, 30};  // the command line's, else experiment.angles
  bool quick = false;
  bool progress = true;
  int jobs = 0;    // angles run at once (each on numerics.threads / jobs threads); 0 = one per core
  int seeds = 0;   // pourings per angle for the runs at 4 m/s; 0 = the experiment's default
  double umf = 0;  // u_mf of the vertical bed for the fluidized fraction, m/s; 0 = Ergun (0.45)
  UmfDtBias umf_dt_bias;  // from the measured presets of the case's bed (set by the command line)
};

// Mean and sample standard deviation of a quantity over pourings or settings (sd NaN below 2,
// mean NaN with none).
struct MeanSpread {
  double mean = 0, sd = 0;
  int n = 0;
};
// Of the finite values of v.
MeanSpread spread_of(const std::vector<double>& v);

// u_mf of one angle over its pourings (particles.seed, +1, ...).
struct UmfPourings {
  double angle_deg = 0;
  std::vector<UmfAngle> pourings;
  MeanSpread weight, fit, onset, eps_mf, settled_height;  // read-outs, m/s; eps_mf; m
  int held_lid = 0, held_walls = 0, levels = 0;           // held levels (lid, walls) of all levels
  double worst_plateau = 0;  // max |dP / (W cos theta / A) - 1| of the levels above 1.15 u_mf
  // The error bar of the quoted u_mf (the break fit's mean), m/s, in quadrature: the pouring sd,
  // readout_spread (half the range of the three read-outs' means), protocol and statistical (the
  // pourings' rms), dt_bias (|bias.relative| x u_mf, where bias.found).
  double readout_spread = 0, protocol = 0, statistical = 0, dt_bias = 0, total = 0;
  UmfDtBias bias;
};
UmfPourings combine_pourings(const std::vector<UmfAngle>& pourings, const UmfDtBias& bias);

// Writes DIR/results.json ("umf": [...], "wall_seconds"), DIR/report.md and DIR/dp_vs_u.png.
int experiment_umf(const sim::Case& bed, const ExperimentOptions& options,
                   const std::filesystem::path& out_dir);

// Writes DIR/results.json ("profiles": [{angle_deg, heights: [{height, y, vy, vy_se, vz, vz_se,
// count}]}], "field"), DIR/report.md, DIR/profile_vz.png and DIR/profile_vy.png.
int experiment_profiles(const sim::Case& bed, const ExperimentOptions& options,
                        const std::filesystem::path& out_dir);

// Writes DIR/results.json ("fluidized_fraction": [{angle_deg, fraction, ...}], "gas_profiles"),
// DIR/report.md, DIR/gas_vz_vs_y.png (Fig. 6) and DIR/fraction_vs_angle.png (Fig. 7).
int experiment_fraction(const sim::Case& bed, const ExperimentOptions& options,
                        const std::filesystem::path& out_dir);

// Writes DIR/results.json ("mixing": [{angle_deg, dm_plateau, dm_spread, lacey_plateau, ...}],
// "mixing_series"), DIR/report.md, DIR/dm_vs_t.png and DIR/lacey_vs_t.png (Fig. 9).
int experiment_mixing(const sim::Case& bed, const ExperimentOptions& options,
                      const std::filesystem::path& out_dir);

// Every experiment above on one bed, one results.json ("umf", "mixing", "fluidized_fraction",
// "bubbles", "profiles", "wall_seconds", ...) and one report.md set beside the paper's numbers.
int reproduce(const sim::Case& bed, const ExperimentOptions& options,
              const std::filesystem::path& out_dir);

// Writes DIR/results.json ("bubbles": [{angle_deg, upper_to_lower_voidage_ratio, ...}]),
// DIR/report.md and DIR/bubbles_<angle>deg_<k>.png (particles beside the void fraction).
int experiment_bubbles(const sim::Case& bed, const ExperimentOptions& options,
                       const std::filesystem::path& out_dir);

}  // namespace app
