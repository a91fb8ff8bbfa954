// u_mf from synthetic defluidization curves with known answers (sim/analysis/umf.h): the break
// fit exact without noise and its error bars covering the truth with noise; the three read-outs
// (at the weight, the break, where dP stops changing) on flat, sloped and noisy plateaus.
//
// Tolerances: "exact" answers are checked to 1e-12 (relative where the value is O(1000)); they
// are a few dozen floating-point operations from the input, so rounding stays below 1e-13.
// Statistical checks say in a comment how far off chance alone could put them.
#include "sim/analysis.h"
#include "sim/random.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis_test_support.h"

namespace {

using fbtest::normal;
using fbtest::refusal;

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

// A sweep of the paper's bed (cases/default at 30 deg, pouring 1, dt = t_c/5 with a gas step every
// DEM step; `fluidbed experiment umf`): the levels up to 1.0 m/s are a static bed (rms particle
// speed <= 0.004 m/s) whose dP is steady to a few hundredths of a Pa; from 1.25 m/s the bed moves
// (0.014 m/s, then 0.04, 0.08, ...) and dP bends off Ergun's curve towards a plateau. The
// two-term form misses the four static levels by ~3 Pa (0.2%): against dp_se alone that misfit
// costs 9,000 in chi^2, more than calling the static 1.0 m/s level plateau (2,300), and u_mf
// came out 1.00 m/s with no error bar. With the form's allowance (kFixedBedFormError) the static
// levels stay on the fixed bed and the break falls after 1.25 m/s.
TEST(AnalysisUmf, AStaticBedsTinyErrorsDoNotMoveTheKnee) {
  const std::vector<sim::PressureLevel> levels = {
      {0.00, 0.0, 0.02309},      {0.25, 148.7914, 0.02309},  {0.50, 458.2622, 0.08886},
      {0.75, 929.8181, 0.02561}, {1.00, 1554.0774, 0.04934}, {1.25, 2233.6970, 17.99},
      {1.50, 2736.6517, 48.14},  {1.75, 3050.7316, 124.8},   {2.00, 3137.0922, 278.4},
      {2.25, 3477.0706, 844.1},  {2.50, 3406.5617, 1059},    {2.75, 3676.4463, 817.9},
      {3.00, 3219.0378, 203.8},  {3.50, 5065.6130, 2058},    {4.00, 4746.1072, 1467},
      {4.50, 5492.6277, 2565}};
  const sim::UmfFit former = sim::detect_umf(levels, sim::FixedBedFit::ergun, 0.0);
  EXPECT_EQ(former.break_index, 4u);  // 1.0 m/s on the plateau
  EXPECT_LT(former.umf, 1.05);
  const sim::UmfFit fit = sim::detect_umf(levels);
  EXPECT_EQ(fit.break_index, 6u);  // U = 0 ... 1.25 m/s fixed bed
  EXPECT_GT(fit.umf, 1.3);         // between the 1.25 and 1.5 m/s levels
  EXPECT_LT(fit.umf, 1.5);
  EXPECT_TRUE(fit.break_in_gap);
  // Neither neighbour of the break comes close in cost (51 against 159 and 173 by hand).
  EXPECT_GT(fit.split_cost[5] - fit.cost, 50.0);
  EXPECT_GT(fit.split_cost[7] - fit.cost, 50.0);
  // The fits themselves use dp_se alone: the fixed bed's chi^2 / dof shows the form's misfit.
  EXPECT_GT(fit.fixed_chi2_dof, 100.0);
}

// The allowance only ever matters where dP is steady to better than it: the noisy curves below
// (40-80 Pa of noise, 0.7-1.4% of the plateau) choose the same break with and without it.
TEST(AnalysisUmf, TheAllowanceLeavesNoisyCurvesAlone) {
  const Curve c;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    sim::Random rng(seed);
    std::vector<sim::PressureLevel> levels = levels_of(c);
    for (sim::PressureLevel& l : levels) {
      l.dp_se = l.u < c.umf ? 40.0 : 80.0;
      l.dp += l.dp_se * normal(rng);
    }
    EXPECT_EQ(sim::detect_umf(levels).break_index,
              sim::detect_umf(levels, sim::FixedBedFit::ergun, 0.0).break_index)
        << "seed " << seed;
  }
}

// The 24 sweeps of docs/precision/umf_readout (the paper's bed at 30 deg, pourings 1-10 at `movie`
// and at `paper`, 4 more at t_c/5): what that page and docs/model.md section 5.2 say of them. The
// former rule (no allowance) read u_mf <= 1.0 m/s, the last static level called plateau, in 4
// sweeps, all stepping the gas every step; the rule now reads no u_mf below 1.2 m/s, and the
// 10 pourings' mean at `movie` and at `paper` within 0.05 m/s of each other (1.45 and 1.43; the
// pouring sd 0.13 and 0.09 puts the 95% interval of their difference at +-0.10).
TEST(AnalysisUmf, TheCommittedSweepsReadNoStaticKnee) {
  std::ifstream in(std::string(FLUIDBED_SOURCE_DIR) + "/docs/precision/umf_readout/sweeps.csv");
  ASSERT_TRUE(in) << "docs/precision/umf_readout/sweeps.csv";
  std::map<std::string, std::vector<sim::PressureLevel>> sweeps;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) f.push_back(cell);
    ASSERT_EQ(f.size(), 11u) << line;
    if (f[10] == "1") continue;  // lid-held: left out, as the sweep's fit does
    std::vector<sim::PressureLevel>& lv = sweeps[f[0]];
    lv.push_back({std::stod(f[5]), std::stod(f[6]), std::stod(f[7])});
  }
  ASSERT_EQ(sweeps.size(), 24u);
  int former_static = 0, now_below = 0;
  double movie = 0, paper = 0;
  for (auto& [name, lv] : sweeps) {
    double smallest = 1e300;
    for (const sim::PressureLevel& l : lv) smallest = std::min(smallest, l.dp_se);
    lv.push_back({0.0, 0.0, smallest});  // as fit_umf_levels adds U = 0
    const double former = sim::detect_umf(lv, sim::FixedBedFit::ergun, 0.0).umf;
    const double now = sim::detect_umf(lv).umf;
    if (former < 1.05) {
      ++former_static;
      EXPECT_TRUE(name.rfind("paper", 0) == 0 || name.rfind("g1", 0) == 0) << name;
    }
    now_below += now < 1.2 ? 1 : 0;
    if (name.rfind("movie", 0) == 0) movie += now / 10;
    if (name.rfind("paper", 0) == 0) paper += now / 10;
  }
  EXPECT_EQ(former_static, 4);
  EXPECT_EQ(now_below, 0);
  EXPECT_NEAR(movie, 1.454, 0.005);
  EXPECT_NEAR(paper, 1.433, 0.005);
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
  EXPECT_NE(refusal([&] {
              sim::detect_umf(levels_of(Curve{}), sim::FixedBedFit::ergun, -0.01);
            }).find("form_error must be >= 0"),
            std::string::npos);
}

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

}  // namespace
