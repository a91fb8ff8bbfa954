// u_mf from a defluidization curve (docs/model.md section 5): the fixed-bed branch and the
// plateau fitted on either side of a break. See sim/analysis.h for the conventions.
#pragma once

#include <cstddef>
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
  double umf_break_uncertainty = 0;           // the break's ambiguity (below), m/s
  double plateau_dp_break_uncertainty = 0;    // ... and its share of the plateau's, Pa
  std::size_t break_index = 0;                // levels[0, break_index) fixed bed, the rest plateau
  double fixed_slope = 0;                     // a, Pa s/m
  double fixed_quadratic = 0;                 // b, Pa s^2/m^2 (0 for FixedBedFit::linear)
  double cov_aa = 0, cov_ab = 0, cov_bb = 0;  // covariance of (a, b) as used for umf_uncertainty
  double cost = 0;              // the chosen split's cost (weighted: chi^2 with the allowance)
  double fixed_chi2_dof = 0;    // chi^2 / dof of the fixed-bed fit (weighted; NaN with no dof)
  double plateau_chi2_dof = 0;  // ... of the plateau (weighted; NaN with one point)
  bool weighted = false;        // dp_se were given
  bool break_in_gap = false;    // levels[break-1].u <= umf <= levels[break].u (a clean knee)
  std::vector<PressureLevel> levels;  // the input, sorted by U
  std::vector<double> split_cost;     // cost of each break index (NaN where not tried/invalid)
};

// How closely Ergun's form a U + b U^2 can describe a fixed bed, as a fraction of its dP: the
// allowance the choice of the break gives the fixed-bed branch beside each level's dp_se. A level
// of a static bed has a dp_se of a few hundredths of a Pa (nothing moves), while the two-term form
// misses a DEM bed's static levels by 0.14-0.85% rms (median 0.35%; 12 sweeps of the paper's bed
// at 30 deg, the levels with an rms particle speed under 5 mm/s). Judged by dp_se alone, that
// misfit outweighs the plateau's residuals, and the least-cost break then calls the last static
// level, or the first barely moving one, plateau: u_mf 1.00 or 1.22 m/s where dP goes on rising
// to 1.5-2 m/s (docs/model.md section 5.2).
inline constexpr double kFixedBedFormError = 0.003;

// Fits the fixed-bed branch on the levels below a break and the plateau (a constant) on those at
// and above it, for every break with >= 2 points on each side; keeps the break of least total
// cost (chi^2 with weights 1/dp_se^2, else the plain sum of squares; weighted, the fixed-bed
// branch's chi^2 counts each level's error as dp_se and form_error x dP in quadrature, the
// allowance above; the fits themselves, and their errors, use dp_se alone). u_mf solves
// a U + b U^2 = plateau_dp (smallest positive root). Errors: the covariance of (a, b) and the
// variance of the plateau mean are those of the weighted fits, each scaled by its chi^2/dof when
// that exceeds 1 (Birge ratio: scatter beyond the stated errors widens the band, never narrows
// it); unweighted, one noise level is estimated from both branches' residuals (n - p - 1 dof).
// They go to u_mf to first order: du = (dP - da U - db U^2) / (a + 2 b U). The choice of the
// break is not part of these errors (with well-separated levels it is unambiguous); it is
// reported beside them: umf_break_uncertainty is the rms distance of the other breaks' u_mf from
// the chosen one, each break weighted by its likelihood exp(-(cost - least cost) / (2 s)), s the
// pooled chi^2/dof of the chosen split (at least 1) weighted, its pooled noise variance
// unweighted (Bayesian model averaging over the break; the between-breaks part of the variance).
// A break a level away whose cost is higher by many s weighs nothing; two breaks of nearly equal
// cost (a noisy level beside the knee, called fixed bed or plateau by chance) give about half
// their difference in u_mf. Likewise plateau_dp_break_uncertainty.
// Throws std::invalid_argument for fewer than 2 points on either branch (n < 4), a non-finite
// or negative input, mixed zero/non-zero dp_se, or when no break gives a fit that meets the
// plateau at U > 0.
UmfFit detect_umf(std::vector<PressureLevel> levels, FixedBedFit model = FixedBedFit::ergun,
                  double form_error = kFixedBedFormError);

// The three read-outs of u_mf from one defluidization curve, and how far they disagree:
//   weight:  the fixed-bed branch of `fit` (a U + b U^2) meets the bed's weight per area
//            (W cos theta / A, the caller's `weight_dp`): the textbook definition, where the gas
//            carries the bed;
//   fit:     the break point of detect_umf (the fixed-bed branch meets the fitted plateau);
//   onset:   where dP stops changing (the paper's reading): from the highest U down, the run of
//            levels whose dP stays within `tolerance` of the run's mean (or within twice the
//            level's own standard error, where that is wider) is the plateau; u_mf is
//            where the segment from the first level below the run to the run's lowest level
//            reaches the run's mean (between those two levels). A plateau that rises with U
//            (wall friction on slugs) has a short run, and `onset` then sits well above `fit`.
// spread is half the range of the finite read-outs, the read-out term of u_mf's error.
struct UmfReadouts {
  double weight = 0, fit = 0, onset = 0;  // m/s (NaN where a read-out does not exist)
  double onset_plateau_dp = 0;            // the plateau run's mean dP, Pa
  std::size_t onset_levels = 0;           // levels in that run
  double spread = 0;                      // m/s
};
UmfReadouts umf_readouts(const UmfFit& fit, double weight_dp, double tolerance = 0.05);

}  // namespace sim
