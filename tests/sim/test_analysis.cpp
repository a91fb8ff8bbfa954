// Analysis layer (sim/analysis.h, docs/model.md section 5) on inputs with known answers: u_mf
// detection on synthetic defluidization curves (exact without noise, error bars that cover the
// truth with noise), Ergun and Wen-Yu against hand-computed values, DM and Lacey on constructed
// particle sets, fluidized fraction, velocity profiles and field, and the wall-side voidage ratio.
//
// Tolerances: "exact" answers are checked to 1e-12 (relative where the value is O(1000)); they
// are a few dozen floating-point operations from the input, so rounding stays below 1e-13.
// Statistical checks say in a comment how far off chance alone could put them.
#include "sim/analysis.h"
#include "sim/analysis/mixing.h"
#include "sim/case.h"
#include "sim/random.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

constexpr double kPi = std::numbers::pi;

// Standard normal deviate (Box-Muller) from the portable generator.
double normal(sim::Random& rng) {
  const double u1 = 1.0 - rng.uniform();  // (0, 1]
  const double u2 = rng.uniform();
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * kPi * u2);
}

// Calls f and returns what its std::invalid_argument says ("" when it does not throw).
template <class F>
std::string refusal(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// --- u_mf detection ---

// A defluidization curve shaped like the default bed's (docs/model.md sections 5 and 6): levels 0,
// 0.25,
// ..., 4.5 m/s, plateau 5.9 kPa, fixed bed dP = a U + b U^2 through (u_mf, plateau). u_mf = 2.13
// m/s sits between levels, so the break is unambiguous; the viscous share a u_mf / plateau ~ 9%,
// about Ergun's for 4 mm particles.
struct Curve {
  double umf = 2.13, plateau = 5900, a = 250;
  double b() const { return (plateau - a * umf) / (umf * umf); }
  double dp(double u) const { return u < umf ? a * u + b() * u * u : plateau; }
};

std::vector<sim::PressureLevel> levels_of(const Curve& c) {
  std::vector<sim::PressureLevel> out;
  for (int i = 0; i <= 18; ++i) {
    const double u = 0.25 * i;
    out.push_back({u, c.dp(u), 0.0});
  }
  return out;
}

TEST(AnalysisUmf, ExactWithoutNoise) {
  const Curve c;
  const sim::UmfFit fit = sim::detect_umf(levels_of(c));
  EXPECT_NEAR(fit.umf, c.umf, 1e-12 * c.umf);
  EXPECT_NEAR(fit.plateau_dp, c.plateau, 1e-12 * c.plateau);
  EXPECT_NEAR(fit.fixed_slope, c.a, 1e-9 * c.a);  // a 2x2 solve: a few ulps of b U^2 / U
  EXPECT_NEAR(fit.fixed_quadratic, c.b(), 1e-9 * c.b());
  EXPECT_EQ(fit.break_index, 9u);  // U = 0 ... 2.0 m/s are fixed bed
  EXPECT_TRUE(fit.break_in_gap);
  EXPECT_FALSE(fit.weighted);
  EXPECT_LT(fit.umf_uncertainty, 1e-9);  // no residual, no error
  EXPECT_LT(fit.plateau_dp_uncertainty, 1e-9);
  EXPECT_EQ(fit.umf_break_uncertainty, 0.0);  // every other break costs more than nothing
  EXPECT_EQ(fit.plateau_dp_break_uncertainty, 0.0);
}

TEST(AnalysisUmf, SortsTheSweepAndTakesTheLinearModel) {
  // A defluidization sweep comes high U first; dP = a U (Darcy) meets 5.9 kPa at 2.13 m/s.
  const double a = 5900 / 2.13;
  std::vector<sim::PressureLevel> levels;
  for (int i = 18; i >= 0; --i) {
    const double u = 0.25 * i;
    levels.push_back({u, std::min(a * u, 5900.0), 0.0});
  }
  const sim::UmfFit fit = sim::detect_umf(levels, sim::FixedBedFit::linear);
  EXPECT_NEAR(fit.umf, 2.13, 1e-12);
  EXPECT_NEAR(fit.fixed_slope, a, 1e-12 * a);
  EXPECT_EQ(fit.fixed_quadratic, 0.0);
  EXPECT_EQ(fit.break_index, 9u);
  EXPECT_EQ(fit.levels.front().u, 0.0);
  EXPECT_EQ(fit.levels.back().u, 4.5);
}

TEST(AnalysisUmf, TheLinearModelMisplacesAnErgunKnee) {
  // Why Ergun's form is the default: on the same quadratic branch a straight line through the
  // origin bends the knee (its u_mf is off by more than its own error bar could explain).
  const Curve c;
  const sim::UmfFit line = sim::detect_umf(levels_of(c), sim::FixedBedFit::linear);
  EXPECT_GT(std::abs(line.umf - c.umf), 0.05);
}

// Coverage: over 200 noisy curves (seeds 1..200) the stated 1-sigma error should contain the true
// u_mf ~68% of the time (Gaussian errors, linearised propagation) or a little more (the Birge
// factor only ever widens). With 200 curves the binomial sd of the hit rate is 3.3%, so [0.58,
// 0.88] is > 3 sd either side of 0.68-0.78; 2-sigma coverage (nominal 95%) must exceed 0.88.
struct Coverage {
  int one_sigma = 0, two_sigma = 0, break_right = 0;
  double largest_break_share = 0;  // of umf_break_uncertainty in umf_uncertainty
};

// noise: the true noise over the stated dp_se (weighted case).
Coverage coverage(bool weighted, double noise = 1.0) {
  const Curve c;
  Coverage cov;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    sim::Random rng(seed);
    std::vector<sim::PressureLevel> levels = levels_of(c);
    for (sim::PressureLevel& l : levels) {
      // Bubbling makes the plateau noisier than the fixed bed (weighted case); the unweighted
      // fit assumes one noise level, so it gets one.
      const double se = weighted ? (l.u < c.umf ? 40.0 : 80.0) : 60.0;
      l.dp += noise * se * normal(rng);
      l.dp_se = weighted ? se : 0.0;
    }
    const sim::UmfFit fit = sim::detect_umf(levels);
    const double miss = std::abs(fit.umf - c.umf);
    cov.one_sigma += miss <= fit.umf_uncertainty ? 1 : 0;
    cov.two_sigma += miss <= 2 * fit.umf_uncertainty ? 1 : 0;
    cov.break_right += fit.break_index == 9 ? 1 : 0;
    cov.largest_break_share =
        std::max(cov.largest_break_share, fit.umf_break_uncertainty / fit.umf_uncertainty);
  }
  return cov;
}

TEST(AnalysisUmf, ErrorBarCoversTheTruthWeighted) {
  const Coverage cov = coverage(true);
  EXPECT_GE(cov.one_sigma, 116);  // 0.58 of 200
  EXPECT_LE(cov.one_sigma, 176);  // 0.88
  EXPECT_GE(cov.two_sigma, 176);
  // Noise 40-80 Pa against a ~650 Pa step between the knee's neighbours: always the right break,
  // and the other breaks cost far more: the break term stays a small share of the error.
  EXPECT_EQ(cov.break_right, 200);
  EXPECT_LT(cov.largest_break_share, 0.2);  // measured 0.07: adds < 2% in quadrature
}

TEST(AnalysisUmf, TheBreaksAmbiguityIsTheirLikelihoodWeightedSpread) {
  // Six levels, the one at 3 m/s halfway between the fixed bed's line (300 Pa) and the plateau
  // (250 Pa): called fixed bed or plateau at nearly equal cost. Linear unweighted fit, so each
  // break's u_mf and cost follow by hand (below, independently of detect_umf): umf_break_
  // uncertainty is the rms of u_mf(m) - u_mf(best) with weights exp(-(cost_m - best) / (2 s)),
  // s = best cost / (n - 2) (the pooled noise variance: n - 2 dof for the linear fit).
  const std::vector<sim::PressureLevel> levels = {{0, 0, 0},   {1, 103, 0}, {2, 196, 0},
                                                  {3, 270, 0}, {4, 252, 0}, {5, 248, 0}};
  const sim::UmfFit fit = sim::detect_umf(levels, sim::FixedBedFit::linear);
  const std::size_t n = levels.size();
  std::vector<double> umf(n + 1, std::nan("")), cost(n + 1, std::nan(""));
  double best = 1e300;
  std::size_t best_m = 0;
  for (std::size_t m = 2; m + 2 <= n; ++m) {
    double su2 = 0, sud = 0, sp = 0;
    for (std::size_t i = 0; i < m; ++i) su2 += levels[i].u * levels[i].u;
    for (std::size_t i = 0; i < m; ++i) sud += levels[i].u * levels[i].dp;
    for (std::size_t i = m; i < n; ++i) sp += levels[i].dp;
    const double a = sud / su2, p = sp / static_cast<double>(n - m);
    cost[m] = 0;
    for (std::size_t i = 0; i < m; ++i) cost[m] += std::pow(levels[i].dp - a * levels[i].u, 2);
    for (std::size_t i = m; i < n; ++i) cost[m] += std::pow(levels[i].dp - p, 2);
    umf[m] = p / a;
    if (cost[m] < best) best = cost[m], best_m = m;
  }
  const double s = best / static_cast<double>(n - 2);
  double w_sum = 0, d2 = 0;
  for (std::size_t m = 2; m + 2 <= n; ++m) {
    const double w = std::exp(-(cost[m] - best) / (2 * s));
    w_sum += w;
    d2 += w * std::pow(umf[m] - umf[best_m], 2);
  }
  ASSERT_EQ(fit.break_index, best_m);
  EXPECT_NEAR(fit.umf, umf[best_m], 1e-12);
  EXPECT_NEAR(fit.umf_break_uncertainty, std::sqrt(d2 / w_sum), 1e-9);
  // The breaks before and after 3 m/s cost 294.7 and 288.4 Pa^2 (s = 72): weights 0.96 and 1,
  // u_mf 2.593 and 2.682 m/s, so the term is ~0.7 of their 0.089 m/s gap; the clean curves
  // above have none.
  EXPECT_GT(fit.umf_break_uncertainty, 0.05);
}

TEST(AnalysisUmf, ErrorBarSurvivesUnderstatedErrors) {
  // The levels' dp_se understate the scatter threefold (too short an averaging window, say): the
  // Birge factor sqrt(chi^2/dof) ~ 3 restores the band. It is estimated from 7 and 9 dof (t
  // rather than normal), and at 120-240 Pa of noise the break lands one level off in ~15% of the
  // curves, so coverage may sit a little below nominal; without the factor the 1-sigma coverage
  // would be P(|z| < 1/3) = 26%. Band: >= 0.55 (3 binomial sd below 0.68), 2-sigma >= 0.85.
  const Coverage cov = coverage(true, 3.0);
  EXPECT_GE(cov.one_sigma, 110);
  EXPECT_GE(cov.two_sigma, 170);
}

TEST(AnalysisUmf, ErrorBarCoversTheTruthUnweighted) {
  const Coverage cov = coverage(false);
  EXPECT_GE(cov.one_sigma, 116);
  EXPECT_LE(cov.one_sigma, 176);
  EXPECT_GE(cov.two_sigma, 176);
  EXPECT_EQ(cov.break_right, 200);
}

TEST(AnalysisUmf, ErrorBarScalesWithTheNoise) {
  // Linear propagation: the error bar is proportional to dp_se (exact data, Birge factor 1).
  std::vector<sim::PressureLevel> levels = levels_of(Curve{});
  for (sim::PressureLevel& l : levels) l.dp_se = 10;
  const double small = sim::detect_umf(levels).umf_uncertainty;
  for (sim::PressureLevel& l : levels) l.dp_se = 40;
  const sim::UmfFit fit = sim::detect_umf(levels);
  EXPECT_NEAR(fit.umf_uncertainty, 4 * small, 1e-9);
  EXPECT_NEAR(fit.umf, Curve{}.umf, 1e-12);
  // Plateau: the mean of 10 points of se 40 Pa has se 40/sqrt(10).
  EXPECT_NEAR(fit.plateau_dp_uncertainty, 40 / std::sqrt(10.0), 1e-9);
  EXPECT_TRUE(fit.weighted);
}

TEST(AnalysisUmf, RefusesWhatItCannotFit) {
  const std::vector<sim::PressureLevel> three = {{0.5, 1000, 0}, {3, 5900, 0}, {4, 5900, 0}};
  EXPECT_NE(refusal([&] { sim::detect_umf(three); }).find("at least 2 on the fixed-bed branch"),
            std::string::npos);
  std::vector<sim::PressureLevel> bad = levels_of(Curve{});
  bad[4].dp = std::nan("");
  EXPECT_NE(refusal([&] { sim::detect_umf(bad); }).find("level 4: dp must be finite"),
            std::string::npos);
  std::vector<sim::PressureLevel> mixed = levels_of(Curve{});
  mixed[2].dp_se = 5;
  EXPECT_NE(refusal([&] { sim::detect_umf(mixed); }).find("every level or for none"),
            std::string::npos);
  // No plateau above zero: nothing for the fixed bed to meet.
  std::vector<sim::PressureLevel> flat(6);
  for (std::size_t i = 0; i < flat.size(); ++i) flat[i] = {0.5 * static_cast<double>(i), 0, 0};
  EXPECT_NE(refusal([&] { sim::detect_umf(flat); }).find("no break point"), std::string::npos);
}

// --- Ergun and Wen-Yu ---

// Defaults (docs/model.md section 4): d = 4 mm, rho_p = 2700, rho_g = 1.205 kg/m^3, mu = 1.8e-5 Pa
// s.
const sim::BedMaterial kDefaults{4.0e-3, 2700.0, 1.205, 1.8e-5};

// --- the three u_mf read-outs (sim::umf_readouts) ---

// On the flat curve with the plateau at the weight, the three read-outs are the same u_mf: the
// fixed branch meets W at u_mf exactly, the break fit is exact (above), and the plateau run's
// first level below sits on the fixed branch, so the segment from it reaches the plateau at the
// next level (2.25), the onset read-out's resolution on a 0.25 m/s sweep.
TEST(AnalysisUmfReadouts, AgreeOnAFlatPlateauAtTheWeight) {
  const Curve c;
  const sim::UmfReadouts r = sim::umf_readouts(sim::detect_umf(levels_of(c)), c.plateau);
  EXPECT_NEAR(r.weight, c.umf, 1e-12 * c.umf);
  EXPECT_NEAR(r.fit, c.umf, 1e-12 * c.umf);
  EXPECT_NEAR(r.onset_plateau_dp, c.plateau, 1e-9 * c.plateau);
  EXPECT_EQ(r.onset_levels, 10u);  // 2.25 ... 4.5 m/s
  EXPECT_GE(r.onset, 2.0);
  EXPECT_LE(r.onset, 2.25);
  EXPECT_LE(r.spread, 0.125);  // half a level step at most
}

// Shaped like the measured sweeps: the fixed bed expands before u_mf (its dP bends below the
// Ergun line over the last two levels), the plateau rises 15% per m/s above u_mf (slug friction),
// and two top levels are lid-held (dP 3x the weight, left out as the experiment leaves them out).
// The weight read-out keeps to where the gas carries the bed; the break fit moves with the
// sloped plateau; the onset finds only the top of the slope. Each read-out fails if its
// definition is broken: the weight crossing drifts with the plateau, an onset that ignores the
// tolerance takes every level.
TEST(AnalysisUmfReadouts, SeparateOnASlopedPlateau) {
  const Curve c;
  std::vector<sim::PressureLevel> levels;
  for (int i = 0; i <= 16; ++i) {  // 0 ... 4.0 m/s; 4.25 and 4.5 lid-held, not given
    const double u = 0.25 * i;
    double dp = c.dp(u);
    if (u < c.umf && u > c.umf - 0.6) dp *= 1 - 0.1 * (u - (c.umf - 0.6));  // expanding
    if (u >= c.umf) dp = c.plateau * (1 + 0.15 * (u - c.umf));
    levels.push_back({u, dp, 0.0});
  }
  const sim::UmfFit fit = sim::detect_umf(levels);
  const sim::UmfReadouts r = sim::umf_readouts(fit, c.plateau);
  EXPECT_NEAR(r.weight, c.umf, 0.05 * c.umf);  // the expanding branch pulls it a little
  EXPECT_GT(r.fit, r.weight);                  // the plateau above the weight moves the break up
  EXPECT_GT(r.onset, 3.0);                     // only the top levels are within 5% of their mean
  EXPECT_LT(r.onset_levels, 6u);
  EXPECT_GT(r.spread, 0.4);
  // A flat plateau at 1.2x the weight (no slope): the weight read-out sits below the others.
  for (auto& l : levels)
    if (l.u >= c.umf) l.dp = 1.2 * c.plateau;
  const sim::UmfReadouts flat = sim::umf_readouts(sim::detect_umf(levels), c.plateau);
  EXPECT_LT(flat.weight, flat.fit);
  EXPECT_NEAR(flat.onset, flat.fit, 0.25);
}

// A plateau that scatters by +-8% with standard errors of 9% is one plateau: each level is
// within twice its error of the run's mean, so the onset is found at the knee (2.0-2.25 m/s), not
// at the top level; with errors of 1% the same scatter ends the run at once.
TEST(AnalysisUmfReadouts, ANoisyPlateauWithinItsErrorsIsOnePlateau) {
  const Curve c;
  const auto onset = [&](double se_share) {
    std::vector<sim::PressureLevel> levels;
    for (int i = 0; i <= 18; ++i) {
      const double u = 0.25 * i;
      const double dp = u < c.umf ? c.dp(u) : c.plateau * (i % 2 ? 1.08 : 0.92);
      levels.push_back({u, dp, se_share * c.plateau + 1.0});
    }
    return sim::umf_readouts(sim::detect_umf(levels), c.plateau);
  };
  const sim::UmfReadouts wide = onset(0.09), narrow = onset(0.01);
  // 10 plateau levels, and the fixed-bed level at 2.0 m/s (11% below) too: within twice its 9%.
  EXPECT_GE(wide.onset_levels, 10u);
  EXPECT_LE(wide.onset_levels, 11u);
  EXPECT_NEAR(wide.onset, 2.0, 0.26);
  EXPECT_LT(narrow.onset_levels, 3u);
}

TEST(AnalysisUmfReadouts, RefuseABadWeight) {
  const sim::UmfFit fit = sim::detect_umf(levels_of(Curve{}));
  EXPECT_NE(refusal([&] { sim::umf_readouts(fit, 0.0); }).find("weight per area must be > 0"),
            std::string::npos);
  EXPECT_NE(refusal([&] { sim::umf_readouts(fit, 5900, 1.5); }).find("tolerance"),
            std::string::npos);
}

TEST(AnalysisUmfCorrelations, ErgunByHand) {
  // eps 0.45, g 9.81: a = 1.75 rho_g / (eps^3 d) = 5785.3224, b = 150 mu (1-eps) / (eps^3 d^2)
  // = 1018.5185, c = (rho_p - rho_g) g = 26475.179; U = (-b + sqrt(b^2 + 4ac)) / 2a = 2.0530053.
  // The literals carry 8 digits: tolerance 1e-7 relative.
  EXPECT_NEAR(sim::ergun_umf(kDefaults, 0.45, 9.81), 2.0530053, 2e-7);
  // eps 0.456: a = 5559.9460, b = 968.16227, U = 2.0968182 (docs/model.md: "2.1 m/s at 0.456").
  EXPECT_NEAR(sim::ergun_umf(kDefaults, 0.456, 9.81), 2.0968182, 2e-7);
  // g cos(30 deg) = 8.4957092: c = 22928.178, U = 1.9046886 (docs/model.md: 1.90 m/s).
  EXPECT_NEAR(sim::ergun_umf(kDefaults, 0.45, 9.81 * std::cos(kPi / 6)), 1.9046886, 2e-7);
  // Model.md's rounded values, to their last digit.
  EXPECT_NEAR(sim::ergun_umf(kDefaults, 0.45, 9.81), 2.05, 0.005);
  EXPECT_NEAR(sim::ergun_umf(kDefaults, 0.45, 9.81 * std::cos(kPi / 6)), 1.90, 0.005);
}

TEST(AnalysisUmfCorrelations, WenYuByHand) {
  // Ar = rho_g (rho_p - rho_g) g d^3 / mu^2 = 6.3017463e6; Re_mf = sqrt(33.7^2 + 0.0408 Ar) - 33.7
  // = 474.48003; u_mf = Re_mf mu / (rho_g d) = 1.7719171 (docs/model.md: 1.77 m/s).
  EXPECT_NEAR(sim::wen_yu_umf(kDefaults, 9.81), 1.7719171, 2e-7);
}

TEST(AnalysisUmfCorrelations, CaseDerivedUsesThem) {
  sim::Case setup;
  setup.column.angle_deg = 30;
  sim::derive(setup);
  EXPECT_DOUBLE_EQ(setup.derived.umf_ergun, sim::ergun_umf(kDefaults, 0.45, sim::kGravity));
  EXPECT_DOUBLE_EQ(setup.derived.umf_ergun_tilted,
                   sim::ergun_umf(kDefaults, 0.45, sim::kGravity * std::cos(kPi / 6)));
  EXPECT_DOUBLE_EQ(setup.derived.umf_wen_yu, sim::wen_yu_umf(kDefaults, sim::kGravity));
  // Non-physical input: refused by the function, 0 in Derived (derive runs before validation).
  setup.particles.density = 1.0;
  sim::derive(setup);
  EXPECT_EQ(setup.derived.umf_ergun, 0.0);
  EXPECT_EQ(setup.derived.umf_wen_yu, 0.0);
}

TEST(AnalysisUmfCorrelations, RefuseNonPhysicalInputs) {
  EXPECT_NE(refusal([] { sim::ergun_umf(kDefaults, 1.0, 9.81); }).find("eps_mf"),
            std::string::npos);
  sim::BedMaterial light = kDefaults;
  light.particle_density = 1.0;
  EXPECT_NE(refusal([&] { sim::wen_yu_umf(light, 9.81); }).find("particle_density"),
            std::string::npos);
  EXPECT_NE(refusal([] { sim::ergun_umf(kDefaults, 0.45, 0.0); }).find("g_eff"), std::string::npos);
}

// --- Mixing: DM (seed Eq. 15) and Lacey ---

// A bed of ny x nz particles on a lattice filling 0 <= y < W, 0 <= z < h (bed height h) of a
// 0.15 x 1.0 m column. With 40 x 80 points, box A (y 0.1-0.4, z 0.1-0.4) holds columns 4..15 and
// rows 8..31: 12 x 24 = 288 particles, and likewise B, C, D.
constexpr int kNy = 40, kNz = 80;
constexpr double kBedHeight = 0.4;

sim::Snapshot lattice_bed() {
  sim::Snapshot s;
  s.box.lx = 0.02;
  s.box.ly = 0.15;
  s.box.lz = 1.0;
  for (int k = 0; k < kNz; ++k)
    for (int j = 0; j < kNy; ++j) {
      s.x.push_back(0.01);
      s.y.push_back((j + 0.5) * s.box.ly / kNy);
      s.z.push_back((k + 0.5) * kBedHeight / kNz);
      s.vx.push_back(0);
      s.vy.push_back(0);
      s.vz.push_back(0);
      s.radius.push_back(0.002);
      s.group.push_back(0);
    }
  return s;
}

TEST(AnalysisMixing, SegregatedIsZero) {
  sim::Snapshot s = lattice_bed();
  const auto boxes = sim::default_sampling_boxes();
  // Lower/upper halves (the case file's lower_upper tracer, upright): x_c = 1/2, boxes A, B all
  // group 0, C, D all group 1: sum (x_i - x_c)^2 / N = 1/4 = x_c (1 - x_c), DM = 0.
  for (std::size_t i = 0; i < s.size(); ++i) s.group[i] = s.z[i] < kBedHeight / 2 ? 0 : 1;
  sim::MixingResult r = sim::degree_of_mixing(s, boxes, kBedHeight);
  EXPECT_NEAR(r.dm, 0.0, 1e-12);
  EXPECT_EQ(r.boxes_used, 4);
  EXPECT_EQ(r.x_c, 0.5);
  EXPECT_EQ(r.boxes[0].name, "A");
  EXPECT_EQ(r.boxes[0].particles, 288);
  EXPECT_EQ(r.boxes[0].fraction, 0.0);
  EXPECT_EQ(r.boxes[3].fraction, 1.0);
  // Left/right halves: A, C all group 0, B, D all group 1.
  for (std::size_t i = 0; i < s.size(); ++i) s.group[i] = s.y[i] < s.box.ly / 2 ? 0 : 1;
  r = sim::degree_of_mixing(s, boxes, kBedHeight);
  EXPECT_NEAR(r.dm, 0.0, 1e-12);
  EXPECT_NEAR(sim::lacey_mixing(s, 10, 100).index, 0.0, 1e-12);  // 10 cells: none straddles W/2
}

TEST(AnalysisMixing, PerfectlyUniformIsOne) {
  sim::Snapshot s = lattice_bed();
  // Checkerboard: every box (12 x 24 lattice points) holds exactly 144 of each group, x_i = x_c.
  for (int k = 0; k < kNz; ++k)
    for (int j = 0; j < kNy; ++j) s.group[static_cast<std::size_t>(k * kNy + j)] = (j + k) % 2;
  const sim::MixingResult r = sim::degree_of_mixing(s, sim::default_sampling_boxes(), kBedHeight);
  EXPECT_NEAR(r.dm, 1.0, 1e-12);
  EXPECT_NEAR(r.dm_random, 1 - 1 / std::sqrt(288.0), 1e-12);
}

TEST(AnalysisMixing, RandomScoresOneMinusOneOverRootN) {
  // Model.md section 5: a random mixture scores ~1 - 1/sqrt(n), not 1. With N = 4 boxes,
  // (1 - DM) sqrt(n) ~ chi_4 / 2 times sqrt(1 - 4n/N_total) (x_c is estimated from the same
  // particles: 1152 of 3200 are in boxes, and each box is 288/3200 of x_c), so its mean is
  // E chi_4 / 2 = 0.9400 times ~0.954 = 0.90 and its sd 0.34 * 0.954 = 0.33. Over 200 beds the
  // mean is within 0.023 (1 sd) of 0.90; the +-0.08 band is > 3 sd. One bed: chi_4 / 2 > 3 has
  // probability 3e-7, so every single DM lies above 1 - 3/sqrt(n).
  double sum = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    sim::Snapshot s = lattice_bed();
    sim::Random rng(seed);
    for (auto& g : s.group) g = rng.uniform() < 0.5 ? 0 : 1;
    const sim::MixingResult r = sim::degree_of_mixing(s, sim::default_sampling_boxes(), kBedHeight);
    EXPECT_GT(r.dm, 1 - 3 / std::sqrt(288.0));
    EXPECT_LE(r.dm, 1.0);
    sum += (1 - r.dm) * std::sqrt(288.0);
  }
  EXPECT_NEAR(sum / 200, 0.90, 0.08);
}

TEST(AnalysisMixing, EmptyBoxesAreLeftOut) {
  sim::Snapshot s = lattice_bed();
  for (std::size_t i = 0; i < s.size(); ++i) s.group[i] = s.y[i] < s.box.ly / 2 ? 0 : 1;
  // Reference height 1.0 m: boxes C, D (z 0.6-0.9 m) lie above the 0.4 m bed, A, B at 0.1-0.4 m.
  const sim::MixingResult r = sim::degree_of_mixing(s, sim::default_sampling_boxes(), 1.0);
  EXPECT_EQ(r.boxes_used, 2);
  EXPECT_EQ(r.boxes[2].particles, 0);
  EXPECT_TRUE(std::isnan(r.boxes[2].fraction));
  EXPECT_NEAR(r.dm, 0.0, 1e-12);
  // One group only: x_c (1 - x_c) = 0, DM undefined.
  for (auto& g : s.group) g = 0;
  EXPECT_TRUE(std::isnan(sim::degree_of_mixing(s, sim::default_sampling_boxes(), 0.4).dm));
}

TEST(AnalysisLacey, AgreesWithLaceyIndexAndReportsN) {
  sim::Snapshot s = lattice_bed();
  sim::Random rng(3);
  for (auto& g : s.group) g = rng.uniform() < 0.3 ? 1 : 0;
  const sim::LaceyResult r = sim::lacey_mixing(s, 15, 100);
  EXPECT_NEAR(r.index, sim::lacey_index(s, 15, 100), 1e-12);
  // 0.4 m of 1.0 m in 100 rows: 40 rows x 15 columns occupied; 3200 / 600 particles per cell.
  EXPECT_EQ(r.occupied_cells, 600);
  EXPECT_NEAR(r.particles_per_cell, 3200.0 / 600.0, 1e-12);
  EXPECT_NEAR(r.random_variance, r.segregated_variance / r.particles_per_cell, 1e-15);
  for (auto& g : s.group) g = 0;
  EXPECT_TRUE(std::isnan(sim::lacey_mixing(s, 15, 100).index));
}

// --- Fractional fluidization ---

// A 15 x 100 grid of 10 mm cells (docs/model.md section 4) with void fraction eps and a naturally
// vertical superficial velocity `vertical(y)` in every cell, the gas flowing along the column
// axis only (uy = 0): uz = vertical / (eps cos(theta)).
template <class F>
sim::GasField column_gas(double angle_deg, double eps, F vertical) {
  sim::GasField g;
  g.ny = 15;
  g.nz = 100;
  g.dy = g.dz = 0.01;
  const double c = std::cos(angle_deg * kPi / 180);
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j) {
      const double y = (j + 0.5) * g.dy, z = (k + 0.5) * g.dz;
      g.eps.push_back(eps);
      g.uy.push_back(0);
      g.uz.push_back(vertical(y, z) / (eps * c));
      g.pressure.push_back(0);
    }
  return g;
}

TEST(AnalysisFluidizedFraction, VerticalSuperficialVelocity) {
  sim::GasField g = column_gas(0, 0.5, [](double, double) { return 0.0; });
  for (std::size_t c = 0; c < g.cells(); ++c) {
    g.uy[c] = 1.0;
    g.uz[c] = 2.0;
  }
  // eps (u_z cos 30 - u_y sin 30) = 0.5 (1.7320508 - 0.5) = 0.6160254.
  EXPECT_NEAR(sim::vertical_superficial_velocity(g, 30)[7], 0.5 * (std::sqrt(3.0) - 0.5), 1e-14);
}

TEST(AnalysisFluidizedFraction, AHorizontalColumnIsAnalysedNotRefused) {
  // 90 degrees passes `fluidbed check` (sim::kAngleRange), so the analysis takes it too: the
  // naturally vertical gas velocity is then -eps u_y (gravity along +Y), and the wall-side voidage
  // of a level surface has no upper-wall half to compare (NaN, not an exception).
  sim::GasField gas;
  gas.ny = 4;
  gas.nz = 5;
  gas.dy = gas.dz = 0.01;
  gas.eps.assign(20, 0.5);
  gas.uy.assign(20, 2.0);
  gas.uz.assign(20, 3.0);
  const std::vector<double> v = sim::vertical_superficial_velocity(gas, 90.0);
  EXPECT_NEAR(v[0], -0.5 * 2.0, 1e-12);
  sim::WallSideVoidageAccumulator level(sim::BedSurface::level);
  EXPECT_NO_THROW(level.add(gas, 0.03, 90.0));
  EXPECT_TRUE(std::isnan(level.result().ratio));
  EXPECT_THROW(sim::vertical_superficial_velocity(gas, 90.5), std::invalid_argument);
}

TEST(AnalysisFluidizedFraction, LinearProfileCrossesWhereExpected) {
  // u(y) = 4 - 20 y: 4 m/s at the upper wall, 1 m/s at the lower one, = 2.1 m/s at y = 0.095 m.
  // Linear between centres is exact for a linear profile, so the fraction is 0.095 / 0.15.
  // Snapshots alternate +-0.1 m/s (and one 0) about it: the mean is the profile, its standard
  // error sqrt((0.01 + 0.01 + 0) / 2 / 3) = 0.1 / sqrt(3). Outside the band [0.1, 0.3] m the
  // gas differs (distributor jets, freeboard) and must not count.
  sim::VerticalGasProfile profile(0.1, 0.3);
  for (const double shift : {0.1, -0.1, 0.0}) {
    const auto u = [shift](double y, double z) {
      return z < 0.1 || z > 0.3 ? 9.0 : 4 - 20 * y + shift;
    };
    profile.add(column_gas(10, 0.45, u), 10);
  }
  EXPECT_EQ(profile.snapshots(), 3);
  const std::vector<double> mean = profile.mean(), se = profile.standard_error(), y = profile.y();
  ASSERT_EQ(mean.size(), 15u);
  for (std::size_t j = 0; j < mean.size(); ++j) {
    EXPECT_NEAR(mean[j], 4 - 20 * y[j], 1e-12);
    EXPECT_NEAR(se[j], 0.1 / std::sqrt(3.0), 1e-12);
  }
  EXPECT_NEAR(sim::fluidized_fraction(profile, 2.1), 0.095 / 0.15, 1e-12);
  // All above, all below; the wall half cells count (u constant there).
  EXPECT_NEAR(sim::fluidized_fraction(profile, 0.5), 1.0, 1e-12);
  EXPECT_EQ(sim::fluidized_fraction(profile, 5.0), 0.0);
  // Around the lowest centre value, 1.1 m/s at y = 0.145 m: just below it all of W counts, just
  // above it the lower-wall half cell (0.005 m) and a sliver (5e-9 of a cell) are lost.
  EXPECT_NEAR(sim::fluidized_fraction(profile, 1.1 - 1e-9), 1.0, 1e-12);
  EXPECT_NEAR(sim::fluidized_fraction(profile, 1.1 + 1e-9), 1.0 - 0.005 / 0.15, 1e-7);
}

TEST(AnalysisFluidizedFraction, RefusesABandWithoutCells) {
  sim::VerticalGasProfile profile(0.5015, 0.5035);  // between the centres 0.495 and 0.505
  const sim::GasField g = column_gas(0, 0.45, [](double, double) { return 1.0; });
  EXPECT_NE(refusal([&] { profile.add(g, 0); }).find("no gas cell centre"), std::string::npos);
}

// --- Velocity profiles and field ---

// A snapshot of particles given as (y, z, vy, vz) in a 0.15 x 1.0 m column.
struct P {
  double y, z, vy, vz;
};
sim::Snapshot particles(const std::vector<P>& ps) {
  sim::Snapshot s;
  s.box.lx = 0.02;
  s.box.ly = 0.15;
  s.box.lz = 1.0;
  for (const P& p : ps) {
    s.x.push_back(0.01);
    s.y.push_back(p.y);
    s.z.push_back(p.z);
    s.vx.push_back(0);
    s.vy.push_back(p.vy);
    s.vz.push_back(p.vz);
    s.radius.push_back(0.002);
    s.group.push_back(0);
  }
  return s;
}

TEST(AnalysisProfile, MeansCountsAndErrorsByHand) {
  // Slab 0.49 +- 0.01 m, 3 bins of 0.05 m. Bin 0: snapshot 1 has v_z = 1 and 3 (V = 4, n = 2),
  // snapshot 2 has v_z = 5 (V = 5, n = 1). Pooled mean 9/3 = 3; ratio error
  // se^2 = S/(S-1) sum (V_s - 3 n_s)^2 / (sum n)^2 = 2 ((4-6)^2 + (5-3)^2) / 9 = 16/9, se = 4/3.
  // Bin 1: v_y = 0.2 in both snapshots, one particle each: mean 0.2, se 0. Bin 2 stays empty.
  // Particles outside the slab (z = 0.3, 0.5 + 1e-6) carry 100 m/s and must not count.
  sim::VelocityProfile profile(0.49, 0.01, 3);
  profile.add(particles({{0.01, 0.49, 0, 1},
                         {0.02, 0.485, 0, 3},
                         {0.07, 0.495, 0.2, 0},
                         {0.01, 0.3, 100, 100},
                         {0.12, 0.5 + 1e-6, 100, 100}}));
  profile.add(particles({{0.04, 0.482, 0, 5}, {0.06, 0.49, 0.2, 0}}));
  const std::vector<sim::ProfileBin> bins = profile.bins();
  ASSERT_EQ(bins.size(), 3u);
  EXPECT_NEAR(bins[0].y, 0.025, 1e-15);
  EXPECT_EQ(bins[0].stats.count, 3);
  EXPECT_NEAR(bins[0].stats.mean_vz, 3.0, 1e-12);
  EXPECT_NEAR(bins[0].stats.se_vz, 4.0 / 3.0, 1e-12);
  EXPECT_NEAR(bins[0].stats.mean_vy, 0.0, 1e-15);
  EXPECT_EQ(bins[1].stats.count, 2);
  EXPECT_NEAR(bins[1].stats.mean_vy, 0.2, 1e-15);
  EXPECT_NEAR(bins[1].stats.se_vy, 0.0, 1e-15);
  EXPECT_EQ(bins[2].stats.count, 0);
  EXPECT_TRUE(std::isnan(bins[2].stats.mean_vy));
  EXPECT_EQ(profile.snapshots(), 2);
}

TEST(AnalysisProfile, EqualCountsGiveTheUsualStandardError) {
  // Ten particles per snapshot in bin 0 at v_z = 1000 + m_s (a large mean, to exercise the
  // shift against cancellation), m_s = 0, 1, ..., 4: mean 1002, se = sd / sqrt(5) = sqrt(2.5/5).
  sim::VelocityProfile profile(0.49, 0.01, 1);
  for (int m = 0; m < 5; ++m) {
    std::vector<P> ps;
    for (int i = 0; i < 10; ++i) ps.push_back({0.01 * (i + 1), 0.49, 0, 1000.0 + m});
    profile.add(particles(ps));
  }
  const sim::BinStats st = profile.bins()[0].stats;
  EXPECT_NEAR(st.mean_vz, 1002.0, 1e-12 * 1000);
  EXPECT_NEAR(st.se_vz, std::sqrt(0.5), 1e-9);  // cancellation of ~1e3^2 sums: 1e-9 is ample
  EXPECT_EQ(st.count, 50);
}

TEST(AnalysisProfile, VelocityFieldOfASolidBodyRotation) {
  // v = omega x (r - c) in the Y-Z plane: v_y = -omega (z - zc), v_z = omega (y - yc). Two
  // particles per cell placed symmetrically about its centre: the cell mean is the field at the
  // centre exactly (the field is linear), so the arrows circulate as the formula says.
  const double omega = 2.0, yc = 0.075, zc = 0.5;
  const int ny = 5, nz = 10;
  std::vector<P> ps;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j) {
      const double y = (j + 0.5) * 0.15 / ny, z = (k + 0.5) * 1.0 / nz;
      for (const double d : {-0.004, 0.004}) {
        const double py = y + d, pz = z - d;
        ps.push_back({py, pz, -omega * (pz - zc), omega * (py - yc)});
      }
    }
  sim::VelocityField field(ny, nz);
  field.add(particles(ps));
  field.add(particles(ps));
  const std::vector<sim::FieldCell> cells = field.cells();
  ASSERT_EQ(cells.size(), static_cast<std::size_t>(ny * nz));
  for (const sim::FieldCell& c : cells) {
    EXPECT_NEAR(c.stats.mean_vy, -omega * (c.z - zc), 1e-12);
    EXPECT_NEAR(c.stats.mean_vz, omega * (c.y - yc), 1e-12);
    EXPECT_EQ(c.stats.count, 4);
    EXPECT_NEAR(c.stats.se_vz, 0.0, 1e-12);
  }
  EXPECT_NEAR(cells[static_cast<std::size_t>(3 * ny + 1)].y, 0.045, 1e-15);
  EXPECT_NEAR(cells[static_cast<std::size_t>(3 * ny + 1)].z, 0.35, 1e-15);
}

// --- Where bubbles rise ---

// The 15 x 100 grid, eps 0.45 below the bed surface z = 0.4 m, 1 above, plus `bubble` cells at
// eps 0.95.
sim::GasField bed_with_bubble(int j0, int j1, int k0, int k1) {
  sim::GasField g = column_gas(0, 0.45, [](double, double) { return 1.0; });
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j) {
      double& eps = g.eps[static_cast<std::size_t>(k * g.ny + j)];
      if (k >= 40) eps = 1.0;
      if (j >= j0 && j <= j1 && k >= k0 && k <= k1) eps = 0.95;
    }
  return g;
}

TEST(AnalysisBubbles, BubbleOnTheUpperWallSide) {
  // Bubble of 3 x 6 cells at j = 1..3 (upper-wall side), upright, flat surface at 0.4 m. The
  // upper half is 7.5 columns x 40 rows = 300 cells: its mean eps = 0.45 + 18 * 0.5 / 300 = 0.48,
  // the lower half 0.45: ratio 0.48 / 0.45 = 1.0666667. Bubble area 18 cells of 1e-4 m^2.
  sim::WallSideVoidageAccumulator acc(sim::BedSurface::flat);
  acc.add(bed_with_bubble(1, 3, 15, 20), 0.4, 0);
  sim::WallSideVoidage r = acc.result();
  EXPECT_EQ(r.snapshots, 1);
  EXPECT_NEAR(r.upper_voidage, 0.48, 1e-12);
  EXPECT_NEAR(r.lower_voidage, 0.45, 1e-12);
  EXPECT_NEAR(r.ratio, 0.48 / 0.45, 1e-12);
  EXPECT_NEAR(r.upper_bubble_area, 18e-4, 1e-15);
  EXPECT_EQ(r.lower_bubble_area, 0.0);
  EXPECT_EQ(r.bubble_upper_share, 1.0);
  EXPECT_TRUE(std::isnan(r.ratio_se));  // one snapshot

  // A central bubble (j = 6..8: column 7 straddles y = W/2 and is split) is balanced: ratio 1.
  // Fed twice with a freshly placed upper-side one: the mean of the per-snapshot half means.
  sim::WallSideVoidageAccumulator central(sim::BedSurface::flat);
  central.add(bed_with_bubble(6, 8, 15, 20), 0.4, 0);
  r = central.result();
  EXPECT_NEAR(r.ratio, 1.0, 1e-12);
  EXPECT_NEAR(r.bubble_upper_share, 0.5, 1e-12);
  central.add(bed_with_bubble(1, 3, 15, 20), 0.4, 0);
  r = central.result();
  // Snapshot 1: both halves 0.45 + 9 * 0.5 / 300 = 0.465; snapshot 2: 0.48 and 0.45.
  EXPECT_NEAR(r.upper_voidage, (0.465 + 0.48) / 2, 1e-12);
  EXPECT_NEAR(r.lower_voidage, (0.465 + 0.45) / 2, 1e-12);
  EXPECT_GT(r.ratio_se, 0.0);
}

TEST(AnalysisBubbles, LevelSurfaceKeepsFreeboardOutOfATiltedBed) {
  // At 45 deg a level surface through (W/2, 0.4 m) stands at z = 0.4 + (y - W/2) in the column
  // frame: at each column centre exactly on a cell face (dy tan 45 = dz). Gas cells below it are
  // bed (eps 0.45), above it freeboard (eps 1). Counted with the level surface, both halves are
  // pure bed: ratio 1. With a flat surface at 0.4 m the upper-wall side takes in freeboard and
  // the lower-wall side loses bed: a spurious ratio > 1 (the reason "level" is the default).
  sim::GasField g = column_gas(45, 0.45, [](double, double) { return 1.0; });
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      if ((k + 0.5) * g.dz > 0.4 + (j - 7) * g.dy)
        g.eps[static_cast<std::size_t>(k * g.ny + j)] = 1.0;
  sim::WallSideVoidageAccumulator level;  // BedSurface::level
  level.add(g, 0.4, 45);
  EXPECT_NEAR(level.result().ratio, 1.0, 1e-12);
  sim::WallSideVoidageAccumulator flat(sim::BedSurface::flat);
  flat.add(g, 0.4, 45);
  EXPECT_GT(flat.result().ratio, 1.05);
}

TEST(AnalysisBubbles, NeedsAGasField) {
  sim::WallSideVoidageAccumulator acc;
  const sim::Snapshot s = particles({{0.01, 0.1, 0, 0}});
  EXPECT_NE(refusal([&] { acc.add(s); }).find("gas field"), std::string::npos);
}

}  // namespace
