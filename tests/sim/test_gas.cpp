// The gas phase (docs/model.md sections 3 and 6): void fraction, drag laws, packed-bed pressure
// drop against Ergun, conservation of gas mass and interphase momentum, terminal velocity.
#include "sim/case.h"
#include "sim/coupling/drag_model.h"
#include "sim/coupling/void_fraction.h"
#include "sim/fluid/band_cholesky.h"
#include "sim/gas_step.h"
#include "sim/particles/particles.h"
#include "sim/step.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "gas_scene.h"

namespace {

using fbtest::add_particle;
using fbtest::gas_case;
using fbtest::hash01;
using fbtest::kMu;
using fbtest::kRhoG;

// --- Void fraction ---

TEST(VoidFraction, GridHoldsTheParticlesVolumeToRoundOff) {
  // 3000 particles anywhere in the column, including overlapping the walls: the outermost cells
  // take the part beyond the walls, so nothing is lost.
  const sim::Case setup = gas_case(0.15, 0.02, 0.3, 15, 30);
  sim::GasState gas = sim::make_gas(setup);
  sim::Particles p;
  double total = 0;
  for (int i = 0; i < 3000; ++i) {
    const double r = 0.002;
    add_particle(p, 0.02 * hash01(3 * i), -0.001 + 0.152 * hash01(3 * i + 1),
                 -0.001 + 0.302 * hash01(3 * i + 2), r, 2700);
    total += 4.0 / 3.0 * M_PI * r * r * r;
  }
  sim::deposit_solid_volume(gas, p);
  double sum = 0;
  for (double s : gas.solid) sum += s;
  EXPECT_NEAR(sum / total, 1.0, 1e-13);
}

TEST(VoidFraction, DoesNotJumpWhenAParticleCrossesACellFace) {
  // A particle moved across the face y = 0.01 in steps of 1 um: the solid volume of each cell
  // changes by at most the slab volume swept, ~ pi r^2 * 1e-6 / V_p of the particle, never a jump.
  const sim::Case setup = gas_case(0.15, 0.02, 0.3, 15, 30);
  sim::GasState gas = sim::make_gas(setup);
  sim::Particles p;
  add_particle(p, 0.01, 0.007, 0.105, 0.002, 2700);
  const double vp = 4.0 / 3.0 * M_PI * 8e-9;
  sim::deposit_solid_volume(gas, p);
  std::vector<double> prev = gas.solid;
  double worst = 0;
  for (int s = 1; s <= 6000; ++s) {
    p.y[0] = 0.007 + 1e-6 * s;
    sim::deposit_solid_volume(gas, p);
    for (std::size_t c = 0; c < prev.size(); ++c)
      worst = std::max(worst, std::fabs(gas.solid[c] - prev[c]) / vp);
    prev = gas.solid;
  }
  // Largest change per um: the central slab pi r^2 dy / V_p = 3 dy / (4 r) = 3.75e-4.
  EXPECT_LT(worst, 3.8e-4);
  EXPECT_GT(worst, 1e-4);  // and it does move
}

// --- Drag laws ---

TEST(DragModel, ErgunAndWenYuMatchTheirFormulas) {
  const sim::DragParameters seed{sim::DragModel::seed, 0.004, kRhoG, kMu};
  // Ergun at eps 0.45, slip 2 m/s: mu (1-eps)/(d^2 eps) (150 (1-eps) + 1.75 Re).
  const double eps = 0.45, slip = 2.0, re = eps * kRhoG * slip * 0.004 / kMu;
  const double ergun = kMu * (1 - eps) / (0.004 * 0.004 * eps) * (150 * (1 - eps) + 1.75 * re);
  EXPECT_NEAR(sim::drag_beta(seed, eps, slip) / ergun, 1.0, 1e-12);
  // Wen-Yu at eps 0.9, Re > 1000 (slip 10 m/s): 3/4 0.43 rho slip (1-eps) eps^-1.7 / d.
  const double wy = 0.75 * 0.43 * kRhoG * 10.0 * 0.1 * std::pow(0.9, -1.7) / 0.004;
  EXPECT_NEAR(sim::drag_beta(seed, 0.9, 10.0) / wy, 1.0, 1e-12);
  const sim::DragParameters gid{sim::DragModel::gidaspow, 0.004, kRhoG, kMu};
  const double wyg = 0.75 * 0.44 * kRhoG * 10.0 * 0.1 * std::pow(0.9, -1.65) / 0.004;
  EXPECT_NEAR(sim::drag_beta(gid, 0.9, 10.0) / wyg, 1.0, 1e-12);
  // Re -> 0 stays finite (C_D Re -> 24).
  EXPECT_NEAR(sim::drag_cd_re(sim::DragModel::seed, 0.0), 24.0, 1e-12);
}

TEST(DragModel, SmoothBlendIsContinuousAcrossEpsPointEight) {
  // The plain switch jumps at eps = 0.8; the blend changes by less than 2% over 1e-4 in eps there.
  const sim::DragParameters smooth{sim::DragModel::gidaspow_smooth, 0.004, kRhoG, kMu};
  const sim::DragParameters plain{sim::DragModel::gidaspow, 0.004, kRhoG, kMu};
  const double jump = sim::drag_beta(plain, 0.80001, 1.0) / sim::drag_beta(plain, 0.79999, 1.0);
  EXPECT_GT(std::fabs(jump - 1.0), 0.05);
  const double b0 = sim::drag_beta(smooth, 0.79995, 1.0), b1 = sim::drag_beta(smooth, 0.80005, 1.0);
  EXPECT_LT(std::fabs(b1 / b0 - 1.0), 0.02);
}

// --- Packed bed against Ergun ---

struct PackedBed {
  double eps;  // target void fraction
  double u;    // superficial velocity, m/s
};

class PackedBedTest : public ::testing::TestWithParam<PackedBed> {};

TEST_P(PackedBedTest, PressureGradientMatchesErgun) {
  // Particles frozen on a simple cubic lattice of spacing a = 10/3 mm (three layers per 10 mm
  // cell, so every cell inside the bed holds the same solid volume: eps is uniform), diameter
  // chosen for the target eps (overlaps allowed: they only count volume). The gas is stepped to
  // steady state; dP/L is read between two heights inside the bed, away from its ends. In steady
  // 1-D flow the momentum balance is eps dP/dz = -beta U/eps, which with the Ergun beta is exactly
  // Ergun's equation, and inside a uniform bed the discrete balance is the same (convection
  // vanishes). 400 steps are 80 ms, ~250 gas relaxation times eps rho/beta, so the transient is
  // gone: the tolerance 0.1% leaves room only for round-off and the slight
  // eps-gradient at the read-out rows.
  const PackedBed q = GetParam();
  const double a = 0.01 / 3.0, phi = 1.0 - q.eps;
  const double d = a * std::cbrt(6.0 * phi / M_PI), r = 0.5 * d;
  const sim::Case setup = gas_case(0.15, 0.02, 0.5, 15, 50);
  sim::GasState gas = sim::make_gas(setup);
  sim::Particles p;
  for (int k = 0; k < 90; ++k)  // a bed 0.3 m high
    for (int j = 0; j < 45; ++j)
      for (int i = 0; i < 6; ++i)
        add_particle(p, (i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a, r, 2700);
  gas.drag.diameter = d;
  for (int s = 0; s < 400; ++s) sim::gas_step(gas, p, 2e-4, q.u, 1);
  const sim::GasGrid& g = gas.grid;
  auto row_p = [&](int k) {
    double sum = 0;
    for (int j = 0; j < g.ny; ++j) sum += gas.p[static_cast<std::size_t>(g.cell(j, k))];
    return sum / g.ny;
  };
  const int k1 = 5, k2 = 25;  // cell centres at 0.055 m and 0.255 m
  const double dpdl = (row_p(k1) - row_p(k2)) / ((k2 - k1) * g.dz);
  const double eps = 1.0 - gas.solid[static_cast<std::size_t>(g.cell(7, 10))] / g.cell_volume();
  const double ergun = 150.0 * kMu * (1 - eps) * (1 - eps) * q.u / (eps * eps * eps * d * d) +
                       1.75 * kRhoG * (1 - eps) * q.u * q.u / (eps * eps * eps * d);
  std::printf(
      "packed bed eps %.4f d %.3f mm U %.1f m/s: dP/L %.2f Pa/m, Ergun %.2f Pa/m (%+.4f%%)\n", eps,
      d * 1e3, q.u, dpdl, ergun, 100.0 * (dpdl / ergun - 1.0));
  EXPECT_NEAR(eps, q.eps, 1e-9);
  EXPECT_NEAR(dpdl / ergun, 1.0, 1e-3);
  EXPECT_LT(gas.stats.mass_residual, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(ErgunPoints, PackedBedTest,
                         ::testing::Values(PackedBed{0.45, 0.5}, PackedBed{0.45, 1.0},
                                           PackedBed{0.45, 2.0}, PackedBed{0.40, 0.5},
                                           PackedBed{0.40, 1.0}, PackedBed{0.40, 2.0}));

TEST(PackedBed, ErgunReferenceValuesOfModelMd) {
  // docs/model.md section 6: dP/L = 13.85 kPa/m at eps 0.45, U = 2 m/s; 21.67 kPa/m at eps 0.40 (d
  // 4 mm).
  auto ergun = [](double eps, double u) {
    const double d = 0.004;
    return 150.0 * kMu * (1 - eps) * (1 - eps) * u / (eps * eps * eps * d * d) +
           1.75 * kRhoG * (1 - eps) * u * u / (eps * eps * eps * d);
  };
  EXPECT_NEAR(ergun(0.45, 2.0), 13850, 20);
  EXPECT_NEAR(ergun(0.40, 2.0), 21670, 20);
}

// --- Conservation ---

TEST(GasConservation, MassAndInterphaseMomentumToRoundOff) {
  // 2000 particles moving at random velocities through the gas at U = 3 m/s: every gas step
  // conserves gas mass (continuity residual ~ solver round-off) and the drag on the gas (interior
  // and boundary faces) is exactly minus the drag on the particles.
  const sim::Case setup = gas_case(0.15, 0.02, 0.4, 15, 40);
  sim::GasState gas = sim::make_gas(setup);
  sim::Particles p;
  for (int i = 0; i < 2000; ++i) {
    add_particle(p, 0.002 + 0.016 * hash01(7 * i), 0.002 + 0.146 * hash01(7 * i + 1),
                 0.002 + 0.2 * hash01(7 * i + 2), 0.002, 2700);
    p.vx.back() = 0.2 * (hash01(7 * i + 3) - 0.5);
    p.vy.back() = 2.0 * (hash01(7 * i + 4) - 0.5);
    p.vz.back() = 2.0 * (hash01(7 * i + 5) - 0.5);
  }
  double worst_mass = 0, worst_momentum = 0;
  for (int s = 0; s < 60; ++s) {
    for (std::size_t i = 0; i < p.size(); ++i) {  // particles drift, so eps changes in time
      p.y[i] = std::clamp(p.y[i] + 2e-4 * p.vy[i], 0.002, 0.148);
      p.z[i] = std::clamp(p.z[i] + 2e-4 * p.vz[i], 0.002, 0.3);
    }
    sim::gas_step(gas, p, 2e-4, 3.0, 1);
    worst_mass = std::max(worst_mass, gas.stats.mass_residual);
    const double scale = std::fabs(gas.stats.drag_z) + std::fabs(gas.stats.drag_y);
    worst_momentum =
        std::max({worst_momentum, std::fabs(gas.stats.drag_on_gas_y + gas.stats.drag_y) / scale,
                  std::fabs(gas.stats.drag_on_gas_z + gas.stats.drag_z) / scale});
  }
  std::printf("gas mass residual (max |r| dt) %.2e, interphase momentum mismatch %.2e\n",
              worst_mass, worst_momentum);
  EXPECT_LT(worst_mass, 1e-12);
  EXPECT_LT(worst_momentum, 1e-12);
}

TEST(PressureSolver, BandCholeskyMatchesEigenOnABandedSpdMatrix) {
  // A 400 x 400 symmetric matrix with half bandwidth 9 and random entries, diagonally dominant
  // (so positive definite, condition ~10): the band factorisation's solution against Eigen's
  // dense LL^T, and its residual, both to round-off (1e-13 relative; measured ~1e-16).
  const int n = 400, b = 9;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  sim::BandCholesky band;
  band.resize(n, b);
  for (int i = 0; i < n; ++i) {
    double row_sum = 0;
    for (int j = std::max(0, i - b); j < i; ++j) {
      const double v = hash01(31 * i + j) - 0.5;
      a(i, j) = a(j, i) = v;
      band.at(i, j) = v;
    }
    for (int j = std::max(0, i - b); j <= std::min(n - 1, i + b); ++j)
      if (j != i) row_sum += std::fabs(j < i ? a(i, j) : hash01(31 * j + i) - 0.5);
    a(i, i) = band.at(i, i) = 1.1 * row_sum + 0.1;
  }
  Eigen::VectorXd rhs(n);
  for (int i = 0; i < n; ++i) rhs[i] = hash01(977 + i) - 0.5;
  const Eigen::VectorXd expect = a.llt().solve(rhs);
  ASSERT_TRUE(band.factorize());
  Eigen::VectorXd x = rhs;
  band.solve(x.data());
  EXPECT_LT((x - expect).norm() / expect.norm(), 1e-13);
  EXPECT_LT((a * x - rhs).norm() / rhs.norm(), 1e-13);
  // Not positive definite: refused, not a NaN solution.
  sim::BandCholesky bad;
  bad.resize(3, 1);
  bad.at(0, 0) = 1.0;
  bad.at(1, 0) = 2.0;
  bad.at(1, 1) = 1.0;
  bad.at(2, 1) = 0.0;
  bad.at(2, 2) = 1.0;
  EXPECT_FALSE(bad.factorize());
}

TEST(PressureSolver, BandAndSparseSolversGiveTheSameGasStep) {
  // The same bed of 2000 moving particles, 20 gas steps with the band Cholesky and with Eigen's
  // sparse LDL^T: pressure and velocities agree to round-off (1e-9 of their scale; two exact
  // factorisations in different orderings, measured 4e-14).
  const sim::Case setup = gas_case(0.15, 0.02, 0.4, 15, 40);
  sim::GasState band = sim::make_gas(setup), sparse = sim::make_gas(setup);
  ASSERT_TRUE(band.band_solver);
  sparse.band_solver = false;
  sim::Particles p;
  for (int i = 0; i < 2000; ++i) {
    add_particle(p, 0.002 + 0.016 * hash01(5 * i), 0.002 + 0.146 * hash01(5 * i + 1),
                 0.002 + 0.2 * hash01(5 * i + 2), 0.002, 2700);
    p.vz.back() = 2.0 * (hash01(5 * i + 3) - 0.5);
  }
  sim::Particles q = p;
  double worst_p = 0, worst_w = 0, p_scale = 0, w_scale = 0;
  for (int s = 0; s < 20; ++s) {
    sim::gas_step(band, p, 2e-4, 3.0, 1);
    sim::gas_step(sparse, q, 2e-4, 3.0, 1);
    for (std::size_t c = 0; c < band.p.size(); ++c) {
      worst_p = std::max(worst_p, std::fabs(band.p[c] - sparse.p[c]));
      p_scale = std::max(p_scale, std::fabs(sparse.p[c]));
    }
    for (std::size_t f = 0; f < band.w.size(); ++f) {
      worst_w = std::max(worst_w, std::fabs(band.w[f] - sparse.w[f]));
      w_scale = std::max(w_scale, std::fabs(sparse.w[f]));
    }
  }
  std::printf("band vs sparse pressure solver: |dP| %.2e of %.2e Pa, |dw| %.2e of %.2e m/s\n",
              worst_p, p_scale, worst_w, w_scale);
  EXPECT_GT(p_scale, 10.0);  // a real pressure field (~50 Pa)
  EXPECT_LT(worst_p, 1e-9 * p_scale);
  EXPECT_LT(worst_w, 1e-9 * w_scale);
}

// --- A single particle in still air ---

TEST(TerminalVelocity, DragBalancesWeightAtTheReferenceSpeed) {
  // Static balance through the coupled code path: one 4 mm sphere held at rest in a uniform
  // upflow U; the gas force on it (drag + pressure) equals its weight at U = v_t. In a cell of
  // 0.1 x 0.1 x 0.1 m the Wen-Yu voidage factor eps^-1.65 is 1 + 5.5e-5, negligible against the
  // 1% tolerance; docs/model.md: 16.3 m/s with C_D = 0.44 (gidaspow), 16.5 m/s with 0.43 (seed).
  for (auto [model, vt_ref] :
       {std::pair{sim::DragModel::gidaspow, 16.3}, std::pair{sim::DragModel::seed, 16.5}}) {
    sim::Case setup = gas_case(0.4, 0.1, 0.4, 4, 4);
    setup.gas.drag = model;
    const double r = 0.002, m = 2700 * 4.0 / 3.0 * M_PI * r * r * r;
    auto force = [&](double u) {
      sim::GasState gas = sim::make_gas(setup);
      sim::Particles p;
      add_particle(p, 0.05, 0.2, 0.2, r, 2700);
      for (int s = 0; s < 20; ++s) sim::gas_step(gas, p, 2e-4, u, 1);
      return p.ext_fz[0];
    };
    double lo = 5, hi = 30;
    for (int it = 0; it < 40; ++it) {
      const double mid = 0.5 * (lo + hi);
      (force(mid) > m * sim::kGravity ? hi : lo) = mid;
    }
    std::printf("terminal velocity (%s): %.3f m/s (docs/model.md %.1f)\n",
                model == sim::DragModel::seed ? "seed" : "gidaspow", lo, vt_ref);
    EXPECT_NEAR(lo / vt_ref, 1.0, 0.01);
  }
}

}  // namespace
