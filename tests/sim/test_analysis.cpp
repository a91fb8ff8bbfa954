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

#include "analysis_test_support.h"

namespace {

constexpr double kPi = std::numbers::pi;
using fbtest::normal;
using fbtest::refusal;

// --- Ergun and Wen-Yu ---

// Defaults (docs/model.md section 4): d = 4 mm, rho_p = 2700, rho_g = 1.205 kg/m^3, mu = 1.8e-5 Pa
// s.
const sim::BedMaterial kDefaults{4.0e-3, 2700.0, 1.205, 1.8e-5};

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

TEST(AnalysisUmfCorrelations, ErgunGradientByHandAndItsInverse) {
  // eps 0.4: a = 1.75 rho_g (1-eps) / (eps^3 d) = 4942.3828, b = 150 mu (1-eps)^2 / (eps^3 d^2)
  // = 949.21875; at 7.5 m/s a U^2 + b U = 285128.17 Pa/m.
  EXPECT_NEAR(sim::ergun_gradient(kDefaults, 0.4, 7.5), 285128.17, 0.01);
  // At u_mf the gradient carries the buoyant bed: (rho_p - rho_g) g (1 - eps).
  const double umf = sim::ergun_umf(kDefaults, 0.45, 9.81);
  EXPECT_NEAR(sim::ergun_gradient(kDefaults, 0.45, umf), (2700.0 - 1.205) * 9.81 * 0.55, 1e-8);
  for (const double u : {0.0, 0.01, 1.0, 7.5, 100.0})
    EXPECT_NEAR(sim::ergun_velocity(kDefaults, 0.4, sim::ergun_gradient(kDefaults, 0.4, u)), u,
                1e-12 * (1 + u));
  EXPECT_THROW(sim::ergun_gradient(kDefaults, 0.4, -1.0), std::invalid_argument);
  EXPECT_THROW(sim::ergun_velocity(kDefaults, 1.0, 1.0), std::invalid_argument);
}

// The load of a bed held on the lid (sim::Derived::lid_overlap) on cases/demo's bed at 7.5 m/s:
// settled height H = N pi d^3 / 6 / (0.6 A) = 0.23271 m, weight W/A = 3201.38 Pa at 30 deg, top
// layer 6 x 0.6 / (pi d^2) = 71619.7 particles per m^2 on springs of 800 N/m: (285128.17 H - W/A)
// / (800 d 71619.7) = 0.27555 d; 0.2 d is reached at 6.4343 m/s.
TEST(AnalysisUmfCorrelations, LidOverlapByHand) {
  sim::Case demo;
  demo.column.width = 0.06;
  demo.column.depth = 0.012;
  demo.column.height = 0.6;
  demo.column.angle_deg = 30;
  demo.particles.count = 3000;
  demo.gas.model = sim::GasModel::coupled;
  demo.inlet.velocity = 7.5;
  sim::derive(demo);
  EXPECT_NEAR(demo.derived.lid_overlap, 0.27555, 1e-4);
  EXPECT_NEAR(demo.derived.lid_velocity_limit, 6.4343, 1e-3);
  // A particle striking a wall head-on overlaps it by 0.5 d at 0.5 d sqrt(k_n / m), m = 2700 pi
  // d^3 / 6 = 9.0478e-5 kg: 5.9470 m/s; check warns above it (a plug rises at up to U).
  EXPECT_NEAR(demo.derived.impact_velocity, 5.9470, 1e-4);
  const auto warned = [](double u) {
    const sim::Case c = sim::load_case_string(
        "[column]\nwidth = 0.06\ndepth = 0.012\nheight = 0.6\nangle_deg = 30.0\n[particles]\n"
        "count = 3000\n[gas]\nmodel = \"coupled\"\ncells = [6, 60]\n[inlet]\nvelocity = " +
        std::to_string(u) + "\n");
    for (const std::string& w : c.warnings)
      if (w.find("inlet.velocity: U_max") != std::string::npos &&
          w.find("can strike the lid") != std::string::npos)
        return true;
    return false;
  };
  EXPECT_TRUE(warned(6.2));
  EXPECT_FALSE(warned(5.9));
  // Without the coupled gas nothing presses the bed on the lid.
  demo.gas.model = sim::GasModel::none;
  sim::derive(demo);
  EXPECT_EQ(demo.derived.lid_overlap, 0.0);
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
