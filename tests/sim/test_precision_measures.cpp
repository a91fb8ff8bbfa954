// The measures of the speed-against-error study that are not the experiments' (those are tested
// beside the experiments): the realised restitution of a time step and the dominant frequency of
// a series.
#include "sim/analysis/restitution.h"
#include "sim/analysis/spectrum.h"
#include "sim/case.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace {

sim::Case with_fidelity(const char* fidelity) {
  return sim::load_case_string(std::string("[time]\nfidelity = \"") + fidelity + "\"\n");
}

// At t_c/20 the head-on restitution is e = 0.9 within the contact-law bound of
// tests/sim/test_contact_model.cpp (2 zeta omega dt + (omega dt)^2 / 4 = 0.017 for e = 0.9), for
// every phase; at the paper's dt (t_c/3.7) it scatters by more than 0.1 over the phases (measured
// 0.80-1.03 over 20 phases). The paper-dt case must fail the resolved bound: the measure sees dt.
TEST(RealisedRestitution, ResolvedStepGivesTheInputAndThePapersStepScatters) {
  const sim::RestitutionStats resolved = sim::realised_restitution(with_fidelity("resolved"), 12);
  EXPECT_EQ(resolved.phases, 12);
  EXPECT_NEAR(resolved.mean, 0.9, 0.017);
  EXPECT_NEAR(resolved.min, 0.9, 0.017);
  EXPECT_NEAR(resolved.max, 0.9, 0.017);
  const sim::RestitutionStats paper = sim::realised_restitution(with_fidelity("paper"), 12);
  EXPECT_GT(paper.max - paper.min, 0.1);
  EXPECT_GT(paper.sd, 5 * resolved.sd);
  EXPECT_THROW(sim::realised_restitution(with_fidelity("paper"), 0), std::invalid_argument);
}

// A 3.2 Hz sine (the slugging band) in noise, sampled at 1 kHz for 3 s: the peak is found within
// one grid step (0.1 Hz on a 1-20 Hz grid of 191 bins); a series shorter than two periods of
// f_lo has no answer.
TEST(DominantFrequency, FindsTheSineInNoise) {
  std::vector<double> v;
  unsigned state = 12345;
  for (int k = 0; k < 3000; ++k) {
    state = state * 1103515245u + 12345u;
    const double noise = ((state >> 8) & 0xffff) / 65536.0 - 0.5;
    v.push_back(1000 + 50 * std::sin(2 * std::numbers::pi * 3.2 * k * 1e-3) + 40 * noise);
  }
  const sim::SpectralPeak peak = sim::dominant_frequency(v, 1e-3, 1, 20, 191);
  EXPECT_NEAR(peak.frequency, 3.2, 0.1);
  EXPECT_GT(peak.power_share, 0.05);
  const std::vector<double> short_series(v.begin(), v.begin() + 3000 / 2);
  EXPECT_TRUE(std::isnan(sim::dominant_frequency(short_series, 1e-3, 1, 20).frequency));
  EXPECT_THROW(sim::dominant_frequency(v, 0, 0.5, 20), std::invalid_argument);
}

}  // namespace
