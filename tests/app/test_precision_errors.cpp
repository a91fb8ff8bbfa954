// The speed-against-error study's paired errors (app/studies/precision/results.h): the mean
// difference over the pourings, its 95% interval (Student's t), and the two marks of the report:
// beyond the truth's pouring spread, and resolved by the pourings.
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

}  // namespace
