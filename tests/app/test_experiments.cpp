// The reader of the paper's reference values (app/experiments/reference.h): reference.toml beside
// a case, as cases/default/reference.toml documents it; the u_mf error bars against the scatter
// of real pourings (app/experiments.h, run_umf_sweep).
#include "sim/case.h"
#include "sim/step.h"

#include "app/studies/experiments.h"
#include "app/studies/experiments/internal.h"
#include "app/studies/experiments/reference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

namespace fs = std::filesystem;

class ReferenceFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("fluidbed_reference_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& text) {
    const fs::path file = dir_ / "reference.toml";
    std::ofstream(file) << text;
    return file;
  }
  // The message read_reference throws for `text`, "" when it does not throw.
  std::string refusal(const std::string& text) {
    try {
      app::read_reference(write(text));
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(ReferenceFile, ReadsTheDefaultCasesValues) {
  const app::PaperReference ref =
      app::read_reference(fs::path(FLUIDBED_SOURCE_DIR) / "cases/default/reference.toml");
  ASSERT_TRUE(ref.found);
  EXPECT_DOUBLE_EQ(ref.umf_at(0), 2.1);
  EXPECT_DOUBLE_EQ(ref.umf_at(30), 1.5);
  EXPECT_TRUE(std::isnan(ref.umf_at(10)));  // the paper gives none there
  EXPECT_DOUBLE_EQ(ref.best_mixing_angle_deg, 10);
}

TEST_F(ReferenceFile, TheQuickBedHasTheSamePaperValues) {
  const app::PaperReference quick =
      app::read_reference(app::reference_beside(FLUIDBED_SOURCE_DIR "/cases/umf_quick/case.toml"));
  ASSERT_TRUE(quick.found);
  EXPECT_DOUBLE_EQ(quick.umf_at(0), 2.1);
  EXPECT_DOUBLE_EQ(quick.umf_at(30), 1.5);
  EXPECT_DOUBLE_EQ(quick.best_mixing_angle_deg, 10);
}

TEST_F(ReferenceFile, AGoodFileWithIntegersAndFloats) {
  const app::PaperReference ref = app::read_reference(
      write("[[umf]]\nangle_deg = 0\nvelocity = 2\n[[umf]]\nangle_deg = 12.5\nvelocity = 1.75\n"
            "[mixing]\nbest_angle_deg = 20\n"));
  ASSERT_TRUE(ref.found);
  ASSERT_EQ(ref.umf.size(), 2u);
  EXPECT_DOUBLE_EQ(ref.umf_at(0), 2.0);
  EXPECT_DOUBLE_EQ(ref.umf_at(12.5), 1.75);
  EXPECT_DOUBLE_EQ(ref.best_mixing_angle_deg, 20);
}

TEST_F(ReferenceFile, KeysAreOptional) {
  const app::PaperReference ref = app::read_reference(write("# nothing the paper gives\n"));
  EXPECT_TRUE(ref.found);
  EXPECT_TRUE(ref.umf.empty());
  EXPECT_TRUE(std::isnan(ref.umf_at(0)));
  EXPECT_TRUE(std::isnan(ref.best_mixing_angle_deg));
}

TEST_F(ReferenceFile, AMissingFileIsNoValuesNotAnError) {
  const app::PaperReference ref = app::read_reference(dir_ / "reference.toml");
  EXPECT_FALSE(ref.found);
  EXPECT_EQ(ref.file, dir_ / "reference.toml");
  EXPECT_TRUE(ref.umf.empty());
  EXPECT_TRUE(std::isnan(ref.umf_at(0)));
  EXPECT_TRUE(std::isnan(ref.best_mixing_angle_deg));
  // A case that is not a file (from a string) has no file beside it.
  EXPECT_TRUE(app::reference_beside("<string>").empty());
  EXPECT_FALSE(app::read_reference(app::reference_beside("<string>")).found);
}

TEST_F(ReferenceFile, AMalformedValueNamesTheKey) {
  EXPECT_NE(refusal("[[umf]]\nangle_deg = 0\nvelocity = \"fast\"\n").find("umf[0].velocity"),
            std::string::npos);
  EXPECT_NE(refusal("[[umf]]\nangle_deg = 0\nvelocity = 2.1\n[[umf]]\nvelocity = 1.5\n")
                .find("umf[1].angle_deg: missing"),
            std::string::npos);
  EXPECT_NE(refusal("[[umf]]\nangle_deg = 0\nvelocity = -1\n").find("umf[0].velocity: must be > 0"),
            std::string::npos);
  EXPECT_NE(refusal("[mixing]\nbest_angle_deg = [10]\n").find("mixing.best_angle_deg"),
            std::string::npos);
  EXPECT_NE(refusal("[mixing]\nbest_angel_deg = 10\n").find("mixing.best_angel_deg: unknown key"),
            std::string::npos);
  EXPECT_NE(refusal("umf = 2.1\n").find("umf: must be an array of tables"), std::string::npos);
  EXPECT_NE(refusal("[[umf]\n").find("not valid TOML"), std::string::npos);
}

// --- u_mf error bars against the scatter of real pourings ---

// A small bed: cases/umf_quick's particles and gas in a 30 x 20 mm column (500 particles, ~45 mm
// of bed, 3 x 100 gas cells), on one thread (deterministic; and OpenMP threads that spin on a
// busy shared machine cost ~40x). Its u_mf, ~1.9 m/s, is near the 2,000-particle bed's (1.7-1.9).
sim::Case small_umf_bed(std::uint64_t seed) {
  std::string seed_key = "particles.seed=";  // (not "literal" + string&&: GCC 12's -Wrestrict)
  seed_key += std::to_string(seed);
  return sim::load_case(FLUIDBED_SOURCE_DIR "/cases/umf_quick/case.toml",
                        {"column.width=0.03", "particles.count=500", "gas.cells=[3, 100]",
                         "numerics.threads=1", seed_key});
}

// experiment.gas_ramp: the gas comes on as a ramp, U(t) = U t / ramp, and the packed bed is not
// launched. The step puts the full drag on the packed bed at once (at 4.5 m/s about 2x Ergun's
// u_mf: drag several times the weight), and the bed answers as a plug whose pressure drop
// overshoots the weight several times; the ramp passes u_mf slowly enough for the bed to loosen
// first. Peak instantaneous dP over the ramp and 0.3 s after it, against the step's over as long.
TEST(GasRamp, RampsTheInletAndDoesNotLaunchThePackedBed) {
  const auto peak_over_weight = [](double ramp) {
    sim::Case bed = small_umf_bed(1);
    bed.experiment.gas_ramp = ramp;
    bed.experiment.warmup = std::max(bed.experiment.warmup, ramp);
    app::detail::GasRun run = app::detail::start_gas_run(bed, 0.0, 4.5);
    const double weight = run.c.derived.bed_weight_per_area;
    double peak = 0;
    // The ramp and 0.3 s at the full velocity (the step: the same 1.3 s).
    for (std::int64_t k = 0, n = run.steps_for(1.3); k < n; ++k) {
      sim::step(run.state);
      peak = std::max(peak, run.state.gas.stats.pressure_drop / weight);
      const double t = run.state.time - run.t0;
      if (ramp > 0 && k % 500 == 0) {
        EXPECT_NEAR(run.state.controls.inlet_velocity, 4.5 * std::min(1.0, t / ramp), 1e-9);
      }
    }
    return peak;
  };
  const double step = peak_over_weight(0.0), ramp = peak_over_weight(1.0);
  std::printf("peak dP / weight in the first 1.3 s: step %.2f, 1 s ramp %.2f\n", step, ramp);
  // Measured (release, seed 1): step 4.43, ramp 1.32. The ramped bed's peak is the breathing of
  // a bubbling and slugging bed (the instantaneous drop swings about its weight by a third); the
  // step's is the plug launch. The bounds sit between the two with room on both sides.
  EXPECT_GT(step, 3.0);
  EXPECT_LT(ramp, 2.0);
}

// Pourings 1..5 of the small bed, each swept once (the quick levels held 0.2 s, 0.05 s skipped,
// after 0.3 s at 4.5 m/s: ~1.1 s of wall time a pouring in release): the pairwise differences of
// their u_mf against the quoted errors, s_i = the total (statistical and protocol) 1-sigma. For
// honest Gaussian errors |u_i - u_j| <= sqrt(s_i^2 + s_j^2) would hold with probability 68%, and
// Binomial(10, 0.68) would put <= 3 of 10 pairs covered at 1.6%. That band is NOT asserted,
// because u_mf over pourings is bimodal and 5 pourings cannot test a 68% coverage of it:
//   The held dP peaks at the 2.0 m/s level (beside the knee) and the levels above sit lower
//   (e.g. 633-657 Pa at 2.0 m/s against a 526-542 Pa mean over 2.5-4.5 m/s). Where the least-cost
//   break puts that level on the plateau, u_mf is ~1.93 m/s; where it goes to the fixed bed, the
//   plateau drops by ~100 Pa and u_mf is ~1.72-1.87. The break term of detect_umf widens the
//   error there (0.08-0.12 m/s) but as a Gaussian spread about one mode, not a second mode.
//   The same code and seeds give other trajectories with other floating-point rounding: release
//   covers 8 of 10 pairs (all pourings but one in the upper mode; former errors 6), ASan 4 (3 of
//   5 in the lower mode, whose 6 cross pairs no error bar covers; former 3).
//   Over 12 pourings (release, seeds 1..12, 66 pairs) of four sweeps: this one 61 covered (92%;
//   former 49), UmfSweep::quick() 25 (38%; former 23), 0.3 s holds after 0.3 s 61 (former 39),
//   0.25 s holds 52 (former 38): 199 of 264 pooled (75%), former 149 (56%). Where the pourings
//   agree the new errors are conservative (this sweep: u_mf sd 0.024 m/s against an rms quoted
//   error of 0.061; former 0.025), as designed (a 0.15 s window is shorter than the bed's
//   breathing: correlated_mean's conservative fallback on every level).
// Asserted: the new errors cover no fewer pairs than the former batch-means ones from the same
// levels (true in every 5-pouring subset of all four runs, and in both builds), and the total is
// the quadrature sum of terms no smaller than the fit's own.
TEST(UmfErrorBars, CoverTheScatterOfPourings) {
  constexpr int kPourings = 5;
  app::UmfSweep sweep = app::UmfSweep::quick();
  sweep.fluidize_time = 0.3;
  sweep.hold = 0.2;
  sweep.skip = 0.05;
  struct Pouring {
    double umf, total, statistical, old;
  };
  std::vector<Pouring> p;
  for (int seed = 1; seed <= kPourings; ++seed) {
    const app::UmfAngle a =
        app::run_umf_sweep(small_umf_bed(static_cast<std::uint64_t>(seed)), 0.0, sweep, false);
    // The former error bar from the same levels: batch means, no break or protocol term.
    const sim::UmfFit old =
        app::fit_umf_levels(a.levels, &app::UmfLevel::dp, &app::UmfLevel::dp_se_batch);
    ASSERT_TRUE(std::isfinite(a.umf_uncertainty)) << "pouring " << seed;
    EXPECT_NEAR(a.umf_uncertainty,
                std::hypot(a.umf_uncertainty_statistical, a.umf_uncertainty_protocol), 1e-12);
    EXPECT_GE(a.umf_uncertainty_statistical, a.fit.umf_uncertainty);
    p.push_back({a.fit.umf, a.umf_uncertainty, a.umf_uncertainty_statistical, old.umf_uncertainty});
    std::printf(
        "pouring %d: u_mf %.3f +- %.3f (stat %.3f, protocol %.3f); former %.3f +- %.3f; plateau "
        "from %.2f m/s, %.0f Pa; dP at %.1f m/s %.0f Pa\n",
        seed, a.fit.umf, a.umf_uncertainty, a.umf_uncertainty_statistical,
        a.umf_uncertainty_protocol, old.umf, old.umf_uncertainty, a.fit.levels[a.fit.break_index].u,
        a.fit.plateau_dp, a.levels[4].u, a.levels[4].dp);
  }
  int covered = 0, covered_stat = 0, covered_old = 0;
  for (int i = 0; i < kPourings; ++i)
    for (int j = i + 1; j < kPourings; ++j) {
      const double d = std::abs(p[i].umf - p[j].umf);
      covered += d <= std::hypot(p[i].total, p[j].total) ? 1 : 0;
      covered_stat += d <= std::hypot(p[i].statistical, p[j].statistical) ? 1 : 0;
      covered_old += d <= std::hypot(p[i].old, p[j].old) ? 1 : 0;
    }
  std::printf("10 pairs covered: %d (statistical alone %d, former %d)\n", covered, covered_stat,
              covered_old);
  RecordProperty("covered", covered);
  RecordProperty("covered_former", covered_old);
  EXPECT_GE(covered, covered_old);
}

// The quoted error of u_mf over pourings is the quadrature of every term the report names: the
// pourings' spread of the break fit, half the range of the three read-outs' means, the protocol
// and statistical terms (their rms over the pourings) and the dt bias; a read-out that does not
// exist (an onset of one level: no plateau) is left out of the read-out spread.
TEST(UmfPourings, TheErrorBarIsTheQuadratureOfItsTerms) {
  std::vector<app::UmfAngle> pourings(3);
  const double fit[] = {1.80, 1.90, 2.00}, weight[] = {1.90, 1.95, 2.00};
  for (int k = 0; k < 3; ++k) {
    app::UmfAngle& a = pourings[static_cast<std::size_t>(k)];
    a.fit.umf = fit[k];
    a.readouts.fit = fit[k];
    a.readouts.weight = weight[k];
    a.readouts.onset = 2.5;
    a.readouts.onset_levels = k == 2 ? 1 : 4;  // the third pouring's onset is no plateau
    a.umf_uncertainty_protocol = 0.03;
    a.umf_uncertainty_statistical = 0.04;
  }
  app::UmfDtBias bias;
  bias.found = true;
  bias.relative = -0.05;
  const app::UmfPourings u = app::combine_pourings(pourings, bias);
  EXPECT_NEAR(u.fit.mean, 1.90, 1e-12);
  EXPECT_NEAR(u.fit.sd, 0.10, 1e-12);
  EXPECT_NEAR(u.weight.mean, 1.95, 1e-12);
  EXPECT_EQ(u.onset.n, 2);  // the one-level "plateau" left out
  EXPECT_NEAR(u.readout_spread, (2.5 - 1.90) / 2, 1e-12);
  EXPECT_NEAR(u.dt_bias, 0.05 * 1.90, 1e-12);
  EXPECT_NEAR(u.total,
              std::sqrt(0.10 * 0.10 + 0.30 * 0.30 + 0.03 * 0.03 + 0.04 * 0.04 + 0.095 * 0.095),
              1e-12);
  // Without a measured bias the term is left out, and said to be.
  const app::UmfPourings none = app::combine_pourings(pourings, {});
  EXPECT_FALSE(none.bias.found);
  EXPECT_NEAR(none.total, std::sqrt(0.01 + 0.09 + 0.0009 + 0.0016), 1e-12);
}

}  // namespace
