// The autocorrelation-corrected standard error (sim::correlated_mean, sim/analysis/statistics.h)
// on AR(1) series x_k = phi x_{k-1} + e_k, whose integrated autocorrelation time is known:
// tau_int = (1 + phi) / (2 (1 - phi)) in Sokal's convention (tau_int = 1/2 for white noise), so
// 2 tau_int = (1 + phi) / (1 - phi) is the factor by which correlation inflates the variance of
// the mean. Each series starts from the stationary distribution (sd 1 / sqrt(1 - phi^2)); the
// true mean is 0. Statistical checks say in a comment how far chance alone could move them.
#include "sim/analysis/statistics.h"
#include "sim/random.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

namespace {

// Standard normal deviate (Box-Muller) from the portable generator.
double normal(sim::Random& rng) {
  const double u1 = 1.0 - rng.uniform();  // (0, 1]
  const double u2 = rng.uniform();
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * std::numbers::pi * u2);
}

std::vector<double> ar1(double phi, std::size_t n, std::uint64_t seed) {
  sim::Random rng(seed);
  std::vector<double> x(n);
  x[0] = normal(rng) / std::sqrt(1 - phi * phi);
  for (std::size_t k = 1; k < n; ++k) x[k] = phi * x[k - 1] + normal(rng);
  return x;
}

// phi = 0.9: tau_int = 9.5 samples (a variance inflation 2 tau_int = 19); n = 4000 gives
// n_eff ~ 210, a window M ~ 6 tau_int ~ 57 << n / 4.
constexpr double kPhi = 0.9;
constexpr double kTau = (1 + kPhi) / (2 * (1 - kPhi));
constexpr std::size_t kLength = 4000;
constexpr int kSeries = 400;

struct Ar1Coverage {
  int corrected = 0, iid = 0, reliable = 0;
  double mean_tau = 0;
};

Ar1Coverage compute_ar1_coverage() {
  Ar1Coverage out;
  for (int s = 1; s <= kSeries; ++s) {
    const std::vector<double> x = ar1(kPhi, kLength, static_cast<std::uint64_t>(s));
    const sim::CorrelatedMean m = sim::correlated_mean(x);
    const double iid_se = m.sd / std::sqrt(static_cast<double>(x.size()));
    out.corrected += std::abs(m.mean) <= m.se ? 1 : 0;
    out.iid += std::abs(m.mean) <= iid_se ? 1 : 0;
    out.reliable += m.reliable ? 1 : 0;
    out.mean_tau += m.tau_int / kSeries;
  }
  return out;
}

// Computed once for the two tests that read it.
const Ar1Coverage& ar1_coverage() {
  static const Ar1Coverage cov = compute_ar1_coverage();
  return cov;
}

TEST(CorrelatedMean, OneSigmaCoversTheTrueMeanOfAr1Series) {
  const Ar1Coverage& cov = ar1_coverage();
  EXPECT_EQ(cov.reliable, kSeries);
  // Nominal 68.3%; the binomial sd of the hit rate over 400 series is sqrt(0.68 0.32 / 400) =
  // 2.3%, so [0.61, 0.75] is 3 sd either side (the estimated se scatters ~15% per series, which
  // costs about a point of coverage: still well inside).
  EXPECT_GE(cov.corrected, 244);  // 0.61 of 400
  EXPECT_LE(cov.corrected, 300);  // 0.75
  // The plain sd / sqrt(n) is sqrt(2 tau_int) = 4.4x too small: it covers P(|z| < 0.23) = 18%.
  // Below 0.30 (5 sd above 18%): this fails if the correction is removed.
  EXPECT_LT(cov.iid, 120);
  RecordProperty("coverage_corrected", cov.corrected);
  RecordProperty("coverage_iid", cov.iid);
}

TEST(CorrelatedMean, EstimatesTheIntegratedAutocorrelationTime) {
  // Sokal: var(tau_hat) ~ 2 (2 M + 1) / n tau^2, a relative sd of 0.17 per series (M ~ 57), 0.9%
  // for the mean of 400; the window truncation (phi^58 ~ 0.2%) and the subtracted mean (a bias of
  // order tau / n per lag summed, ~ -1.5% here) pull it low. Tolerance 5%: the bias plus 3 sd.
  const Ar1Coverage& cov = ar1_coverage();
  EXPECT_NEAR(cov.mean_tau, kTau, 0.05 * kTau);
  RecordProperty("mean_tau_int", std::to_string(cov.mean_tau));
  // One long series (n = 20000): relative sd 0.08, so within 25% (3 sd).
  const sim::CorrelatedMean one = sim::correlated_mean(ar1(kPhi, 20000, 1001));
  EXPECT_TRUE(one.reliable);
  EXPECT_NEAR(one.tau_int, kTau, 0.25 * kTau);
  EXPECT_NEAR(one.n_eff, 20000 / (2 * one.tau_int), 1e-9);
  EXPECT_NEAR(one.se, one.sd * std::sqrt(2 * one.tau_int / 20000), 1e-12);
}

TEST(CorrelatedMean, WhiteNoiseHasTauOneHalf) {
  // phi = 0: tau_int = 1/2 and se = sd / sqrt(n). The estimate scatters by sqrt(2 (2M+1) / n) /
  // 2 ~ 0.02 (M ~ 3, n = 4000) per series; the floor at 1/2 only ever raises it. Within 0.1.
  const sim::CorrelatedMean m = sim::correlated_mean(ar1(0.0, kLength, 7));
  EXPECT_TRUE(m.reliable);
  EXPECT_NEAR(m.tau_int, 0.5, 0.1);
  EXPECT_GE(m.tau_int, 0.5);
}

TEST(CorrelatedMean, TooShortASeriesIsFlaggedAndNotSmall) {
  // phi = 0.995: tau_int = 199.5 samples, far beyond what 400 samples can show (n / 4 = 100 < 6
  // tau_int). The estimate is flagged, tau_int raised to at least n / (4 c), and se is at least
  // the two-halves error and sd / sqrt(2 c).
  constexpr std::size_t n = 400;
  int flagged = 0, floor_ok = 0, halves_ok = 0;
  for (std::uint64_t s = 1; s <= 50; ++s) {
    const std::vector<double> x = ar1(0.995, n, s);
    const sim::CorrelatedMean m = sim::correlated_mean(x, 6.0);
    flagged += m.reliable ? 0 : 1;
    floor_ok += m.se >= m.sd / std::sqrt(12.0) * (1 - 1e-12) && m.tau_int >= 100 / 6.0 ? 1 : 0;
    const double halves = std::abs(sim::mean_of(x, 0, n / 2) - sim::mean_of(x, n / 2, n)) / 2;
    halves_ok += m.se >= halves ? 1 : 0;
  }
  EXPECT_EQ(flagged, 50);
  EXPECT_EQ(floor_ok, 50);
  EXPECT_EQ(halves_ok, 50);
}

TEST(CorrelatedMean, EdgeCases) {
  EXPECT_TRUE(std::isnan(sim::correlated_mean({}).mean));
  const sim::CorrelatedMean one = sim::correlated_mean({3.0});
  EXPECT_EQ(one.mean, 3.0);
  EXPECT_TRUE(std::isnan(one.se));
  EXPECT_FALSE(one.reliable);
  const sim::CorrelatedMean flat = sim::correlated_mean(std::vector<double>(100, 2.5));
  EXPECT_EQ(flat.mean, 2.5);
  EXPECT_EQ(flat.se, 0.0);
  EXPECT_TRUE(flat.reliable);
  std::vector<double> bad(100, 1.0);
  bad[50] = std::nan("");
  EXPECT_TRUE(std::isnan(sim::correlated_mean(bad).se));
  EXPECT_FALSE(sim::correlated_mean(bad).reliable);
}

}  // namespace

// Student's t against the published quantiles (t_0.975: 1, 2, 4, 30 dof from the table; 31, 60,
// 120 and 1000 from the series, exact values to 6 digits), to 1e-3.
TEST(StudentT, MatchesThePublishedQuantiles) {
  EXPECT_NEAR(sim::student_t_975(1), 12.706205, 1e-3);
  EXPECT_NEAR(sim::student_t_975(2), 4.302653, 1e-3);
  EXPECT_NEAR(sim::student_t_975(4), 2.776445, 1e-3);
  EXPECT_NEAR(sim::student_t_975(30), 2.042272, 1e-3);
  EXPECT_NEAR(sim::student_t_975(31), 2.039513, 1e-3);
  EXPECT_NEAR(sim::student_t_975(60), 2.000298, 1e-3);
  EXPECT_NEAR(sim::student_t_975(120), 1.979930, 1e-3);
  EXPECT_NEAR(sim::student_t_975(1000), 1.962339, 1e-3);
  EXPECT_TRUE(std::isnan(sim::student_t_975(0)));
  for (int v = 1; v < 200; ++v) EXPECT_GT(sim::student_t_975(v), sim::student_t_975(v + 1)) << v;
}

// The interval mean +- t_0.975(n - 1) se covers the true mean of n normal samples 95% of the time:
// 20,000 trials of n = 3 and n = 5 (binomial sd of the fraction 0.0015; tolerance 0.006, 4 sd).
// With the normal 1.96 instead the coverage of n = 3 is 0.80.
TEST(StudentT, IntervalsOfFewSamplesCover95Percent) {
  sim::Random rng(7);
  for (const int n : {3, 5}) {
    constexpr int kTrials = 20000;
    int covered = 0;
    for (int t = 0; t < kTrials; ++t) {
      std::vector<double> x(static_cast<std::size_t>(n));
      for (double& v : x) v = normal(rng);
      double sd = 0;
      const double m = sim::mean_sd(x, &sd);
      covered += std::abs(m) <= sim::student_t_975(n - 1) * sd / std::sqrt(double(n)) ? 1 : 0;
    }
    EXPECT_NEAR(static_cast<double>(covered) / kTrials, 0.95, 0.006) << n << " samples";
  }
}
