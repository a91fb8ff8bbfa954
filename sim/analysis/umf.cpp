// u_mf from a defluidization curve; see umf.h and sim/analysis.h.
#include "sim/analysis/umf.h"

#include "sim/analysis/checks.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace sim {

using namespace analysis_detail;

namespace {

// --- u_mf detection: the two branch fits ---

struct BranchFit {
  bool ok = false;
  double a = 0, b = 0;               // fixed bed: dP = a U + b U^2; plateau: a = mean
  double caa = 0, cab = 0, cbb = 0;  // (X^T W X)^-1, before any scaling
  double cost = 0;                   // weighted sum of squared residuals
  int dof = 0;
};

// 1 / variance of a level (weighted): dp_se and, for the fixed-bed branch's cost of a split,
// form_error x dP in quadrature (umf.h).
double weight(const PressureLevel& l, bool weighted, double form_error = 0) {
  const double form = form_error * l.dp;
  return weighted ? 1 / (l.dp_se * l.dp_se + form * form) : 1.0;
}

// Weighted least squares through the origin over levels [0, n).
BranchFit fit_fixed_bed(const std::vector<PressureLevel>& lv, std::size_t n, FixedBedFit model,
                        bool weighted, double form_error = 0) {
  double s11 = 0, s12 = 0, s22 = 0, r1 = 0, r2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = weight(lv[i], weighted, form_error), u = lv[i].u, u2 = u * u;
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
    f.cost += weight(lv[i], weighted, form_error) * r * r;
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

}  // namespace

// --- u_mf detection ---

UmfFit detect_umf(std::vector<PressureLevel> levels, FixedBedFit model, double form_error) {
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
  require(
      form_error >= 0 && std::isfinite(form_error),
      "defluidization curve: form_error must be >= 0 and finite (got " + number(form_error) + ")");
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
  std::vector<double> split_umf(n + 1, kNaN), split_plateau(n + 1, kNaN);
  for (std::size_t m = 2; m + 2 <= n; ++m) {
    const BranchFit fixed = fit_fixed_bed(levels, m, model, weighted);
    if (!fixed.ok) continue;
    const BranchFit plateau = fit_plateau(levels, m, weighted);
    const double umf = crossing(fixed.a, fixed.b, plateau.a);
    if (!std::isfinite(umf)) continue;
    // The split's cost: the fixed-bed branch judged with its form's allowance (umf.h; none
    // unweighted).
    const double cost = fit_fixed_bed(levels, m, model, weighted, form_error).cost + plateau.cost;
    out.split_cost[m] = cost;
    split_umf[m] = umf;
    split_plateau[m] = plateau.a;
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
  // The break's ambiguity (umf.h): breaks weighted by exp(-(cost - best) / (2 s)), s the scale
  // of the cost (the pooled chi^2/dof, at least 1, weighted; the pooled noise variance
  // unweighted), and the weighted rms distance of their u_mf and plateau from the best break's.
  const int dof = best_fixed.dof + best_plateau.dof;
  const double scale =
      weighted ? std::max(1.0, dof > 0 ? out.cost / dof : 1.0) : out.cost / std::max(1, dof);
  double w_sum = 0, du2 = 0, dp2 = 0;
  for (std::size_t k = 0; k <= n; ++k) {
    if (!std::isfinite(out.split_cost[k])) continue;
    const double excess = out.split_cost[k] - out.cost;
    const double w = scale > 0 ? std::exp(-excess / (2 * scale)) : (k == m ? 1.0 : 0.0);
    w_sum += w;
    du2 += w * (split_umf[k] - u) * (split_umf[k] - u);
    dp2 += w * (split_plateau[k] - out.plateau_dp) * (split_plateau[k] - out.plateau_dp);
  }
  out.umf_break_uncertainty = std::sqrt(du2 / w_sum);
  out.plateau_dp_break_uncertainty = std::sqrt(dp2 / w_sum);
  return out;
}

// --- the three read-outs ---

UmfReadouts umf_readouts(const UmfFit& fit, double weight_dp, double tolerance) {
  require(weight_dp > 0 && std::isfinite(weight_dp),
          "u_mf read-outs: the weight per area must be > 0 (got " + number(weight_dp) + ")");
  require(tolerance > 0 && tolerance < 1,
          "u_mf read-outs: the tolerance must be in (0, 1) (got " + number(tolerance) + ")");
  UmfReadouts r;
  r.fit = fit.umf;
  r.weight = crossing(fit.fixed_slope, fit.fixed_quadratic, weight_dp);
  r.onset = r.onset_plateau_dp = kNaN;
  const std::vector<PressureLevel>& lv = fit.levels;  // sorted by U
  if (lv.size() >= 2) {
    std::size_t first = lv.size() - 1;  // the plateau run is [first, end)
    double sum = lv[first].dp;
    while (first > 0) {
      const double mean = sum / static_cast<double>(lv.size() - first);
      const double allowed = std::max(tolerance * std::abs(mean), 2.0 * lv[first - 1].dp_se);
      if (!(std::abs(lv[first - 1].dp - mean) <= allowed)) break;
      --first;
      sum += lv[first].dp;
    }
    r.onset_levels = lv.size() - first;
    r.onset_plateau_dp = sum / static_cast<double>(r.onset_levels);
    if (first > 0) {
      const PressureLevel &lo = lv[first - 1], &hi = lv[first];
      const double rise = hi.dp - lo.dp;
      const double w = rise > 0 ? (r.onset_plateau_dp - lo.dp) / rise : 1.0;
      r.onset = lo.u + std::clamp(w, 0.0, 1.0) * (hi.u - lo.u);
    }
  }
  double lo = kInf, hi = -kInf;
  for (double u : {r.weight, r.fit, r.onset})
    if (std::isfinite(u)) lo = std::min(lo, u), hi = std::max(hi, u);
  r.spread = hi >= lo ? (hi - lo) / 2 : kNaN;
  return r;
}

}  // namespace sim
