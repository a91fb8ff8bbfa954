// The speed-against-error study's paired errors (app/studies/precision/results.h): the mean
// difference over the pourings, its 95% interval (Student's t), and the two marks of the report:
// beyond the truth's pouring spread, and resolved by the pourings. Then how the errors quoted in
// docs/precision/presets.toml are read back (app/studies/precision/measured_presets.h).
#include "sim/case.h"

#include "app/studies/precision/measured_presets.h"
#include "app/studies/precision/results.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace {

using app::precision::QuantityDef;
using app::precision::QuantityError;
using app::precision::UnitResult;

const QuantityDef& umf_def() {
  for (const QuantityDef& q : app::precision::quantities())
    if (std::strcmp(q.key, "umf") == 0) return q;
  throw std::logic_error("no umf");
}

std::vector<UnitResult> pourings(const std::vector<double>& umf) {
  std::vector<UnitResult> out(umf.size());
  for (std::size_t p = 0; p < umf.size(); ++p) out[p].q.umf = umf[p];
  return out;
}

// The paired differences of the study on the paper's bed, gas every 4th DEM step against every
// step (m/s): -0.20, -0.17, -0.53; mean -0.30, sd 0.20, se 0.115; t_0.975(2) = 4.303 gives a 95%
// half-width of 0.50 m/s: beyond the truth's spread (0.081) but not resolved by 3 pourings.
TEST(PairedError, ThreePouringsBeyondTheSpreadButNotResolved) {
  const std::vector<double> truth = {1.42, 1.38, 1.53};
  const QuantityError e =
      app::precision::paired_error(pourings({1.22, 1.21, 1.00}), pourings(truth), umf_def());
  EXPECT_EQ(e.n, 3);
  EXPECT_NEAR(e.delta, -0.30, 0.005);
  EXPECT_NEAR(e.spread, 0.0777, 0.001);
  EXPECT_NEAR(e.delta_se, 0.1153, 0.001);
  EXPECT_NEAR(e.delta_ci, 4.3027 * e.delta_se, 1e-3);
  EXPECT_NEAR(e.error_ci, e.delta_ci / std::fabs(e.truth_mean), 1e-12);
  EXPECT_TRUE(e.beyond_spread);
  EXPECT_FALSE(e.resolved);
}

// The same mean difference, consistent across five pourings (sd 0.02 m/s): resolved.
TEST(PairedError, AConsistentShiftIsResolved) {
  const std::vector<double> truth = {1.42, 1.38, 1.53, 1.45, 1.40};
  std::vector<double> rung = truth;
  const double shift[5] = {-0.28, -0.31, -0.30, -0.32, -0.29};
  for (std::size_t p = 0; p < rung.size(); ++p) rung[p] += shift[p];
  const QuantityError e = app::precision::paired_error(pourings(rung), pourings(truth), umf_def());
  EXPECT_NEAR(e.delta, -0.30, 1e-9);
  EXPECT_NEAR(e.delta_ci, 2.7764 * e.delta_se, 1e-3);
  EXPECT_LT(e.delta_ci, 0.03);
  EXPECT_TRUE(e.beyond_spread);
  EXPECT_TRUE(e.resolved);
}

// A quantity the pouring does not change (every difference equal): no spread, a zero interval; any
// difference is beyond and resolved. One pouring: no interval, nothing to test it by.
TEST(PairedError, DeterministicDifferencesAndOnePouring) {
  const QuantityError same = app::precision::paired_error(pourings({0.95, 0.95, 0.95}),
                                                          pourings({0.90, 0.90, 0.90}), umf_def());
  EXPECT_NEAR(same.delta_ci, 0.0, 1e-12);
  EXPECT_TRUE(same.beyond_spread);
  EXPECT_TRUE(same.resolved);
  const QuantityError one =
      app::precision::paired_error(pourings({1.2}), pourings({1.4}), umf_def());
  EXPECT_EQ(one.n, 1);
  EXPECT_TRUE(std::isnan(one.delta_ci));
  EXPECT_TRUE(one.resolved);
  // Pourings where either value is missing are left out of the pairs.
  const QuantityError gap = app::precision::paired_error(
      pourings({1.2, std::nan(""), 1.1}), pourings({1.4, 1.3, std::nan("")}), umf_def());
  EXPECT_EQ(gap.n, 1);
}

// The u_mf bias that `fluidbed reproduce` adds to u_mf's error bar is read from the built-in
// docs/precision/presets.toml, which quotes each error with its 95% half-width ("u_mf -2.1% +- 7.0%
// (spread 9.3%)"): both beds' presets read, resolved is the reference. A study written before the
// half-widths ("u_mf -8.6% (spread 3.5%)") still reads, with no half-width.
TEST(MeasuredPresets, TheUmfBiasReadsWithAndWithoutItsHalfWidth) {
  const auto bias = [](const char* fidelity, const char* count) {
    return app::measured_umf_bias(sim::load_case(
        FLUIDBED_SOURCE_DIR "/cases/default/case.toml",
        {std::string("time.fidelity=") + fidelity, std::string("particles.count=") + count}));
  };
  const app::UmfDtBias paper = bias("paper", "20000");
  ASSERT_TRUE(paper.found) << paper.source;
  EXPECT_LT(paper.relative, 0);
  EXPECT_LT(std::fabs(paper.relative), paper.half_width);  // not resolved over 5 pourings
  EXPECT_GT(paper.spread, 0);
  const app::UmfDtBias movie = bias("movie", "20000");
  ASSERT_TRUE(movie.found);
  EXPECT_LT(movie.relative, paper.relative);
  EXPECT_GT(movie.half_width, 0);
  const app::UmfDtBias resolved = bias("resolved", "20000");
  EXPECT_TRUE(resolved.found);
  EXPECT_EQ(resolved.relative, 0);
  const app::UmfDtBias small = bias("paper", "2000");
  ASSERT_TRUE(small.found) << small.source;
  EXPECT_NE(small.relative, paper.relative);  // the 2,000-particle bed's study
  EXPECT_GT(small.half_width, 0);

  const app::UmfDtBias both =
      app::umf_bias_from_errors("settled height -0.4%, u_mf -2.1% +- 7.0% (spread 9.3%), DM 1%");
  ASSERT_TRUE(both.found);
  EXPECT_NEAR(both.relative, -0.021, 1e-12);
  EXPECT_NEAR(both.half_width, 0.070, 1e-12);
  EXPECT_NEAR(both.spread, 0.093, 1e-12);
  const app::UmfDtBias former = app::umf_bias_from_errors("u_mf -8.6% (spread 3.5%), DM 1%");
  ASSERT_TRUE(former.found);
  EXPECT_NEAR(former.relative, -0.086, 1e-12);
  EXPECT_EQ(former.half_width, 0);
  EXPECT_NEAR(former.spread, 0.035, 1e-12);
  EXPECT_FALSE(app::umf_bias_from_errors("plateau dP 4% (spread 1%)").found);
}

}  // namespace
