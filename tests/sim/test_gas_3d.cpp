// The 3-D gas (gas.cells = [nx, ny, nz], docs/model.md section 3.6): at one cell through the depth
// it is the depth-averaged gas; a uniform fixed bed against Ergun; gas mass and interphase momentum
// to round-off in all three directions; the band and conjugate-gradient solves against each
// other; a single particle's terminal velocity; a jet over part of the depth; the slice shown is a
// view only; the same bits on one and two threads.
#include "sim/case.h"
#include "sim/fluid/boundaries.h"
#include "sim/fluid/pressure_projection.h"
#include "sim/gas_step.h"
#include "sim/particles/particles.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "gas_scene.h"

namespace {

using fbtest::add_particle;
using fbtest::gas_case;
using fbtest::hash01;
using fbtest::kMu;
using fbtest::kRhoG;

// n particles of radius 2 mm at random places in the box [2 mm, lx - 2 mm] x ... up to z_top,
// moving at random velocities (up to +-vx/2 through the depth, +-1 m/s across and up).
sim::Particles moving_particles(int n, double lx, double ly, double z_top, double vx,
                                std::uint64_t seed) {
  sim::Particles p;
  for (int i = 0; i < n; ++i) {
    const std::uint64_t k = seed + 7 * static_cast<std::uint64_t>(i);
    add_particle(p, 0.002 + (lx - 0.004) * hash01(k), 0.002 + (ly - 0.004) * hash01(k + 1),
                 0.002 + (z_top - 0.002) * hash01(k + 2), 0.002, 2700);
    p.vx.back() = vx * (hash01(k + 3) - 0.5);
    p.vy.back() = 2.0 * (hash01(k + 4) - 0.5);
    p.vz.back() = 2.0 * (hash01(k + 5) - 0.5);
  }
  return p;
}

// The particles drift with their velocities (clamped inside the box), so eps changes in time.
void drift(sim::Particles& p, double dt, double lx, double ly, double z_top) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] = std::clamp(p.x[i] + dt * p.vx[i], 0.002, lx - 0.002);
    p.y[i] = std::clamp(p.y[i] + dt * p.vy[i], 0.002, ly - 0.002);
    p.z[i] = std::clamp(p.z[i] + dt * p.vz[i], 0.002, z_top);
  }
}

double max_abs_diff(const std::vector<double>& a, const std::vector<double>& b, double& scale) {
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    worst = std::max(worst, std::fabs(a[i] - b[i]));
    scale = std::max(scale, std::fabs(b[i]));
  }
  return worst;
}

TEST(Gas3D, AtOneCellThroughTheDepthIsTheDepthAveragedGas) {
  // The 3-D scheme written once per axis reduces at nx = 1 to the depth-averaged scheme: no
  // interior x-face, no flux through the X walls, the sphere wholly in its one X slab. 2000
  // moving particles, 30 gas steps on both paths: pressure, face velocities and the forces on the
  // particles agree to round-off (1e-10 of their scale; the sums run in another order, measured
  // ~1e-15). A broken x-stencil, X wall or inlet column makes them differ at O(1).
  const sim::Case setup = gas_case(0.15, 0.02, 0.4, 15, 40);
  sim::GasState flat = sim::make_gas(setup), deep = sim::make_gas(setup, true);
  ASSERT_FALSE(flat.three_d);
  ASSERT_TRUE(deep.three_d);
  sim::Particles p = moving_particles(2000, 0.02, 0.15, 0.2, 0.2, 11), q = p;
  double worst[5] = {0, 0, 0, 0, 0}, scale[5] = {0, 0, 0, 0, 0};
  for (int s = 0; s < 30; ++s) {
    drift(p, 2e-4, 0.02, 0.15, 0.3);
    drift(q, 2e-4, 0.02, 0.15, 0.3);
    sim::gas_step(flat, p, 2e-4, 3.0, 1);
    sim::gas_step(deep, q, 2e-4, 3.0, 1);
    worst[0] = std::max(worst[0], max_abs_diff(deep.p, flat.p, scale[0]));
    worst[1] = std::max(worst[1], max_abs_diff(deep.v, flat.v, scale[1]));
    worst[2] = std::max(worst[2], max_abs_diff(deep.w, flat.w, scale[2]));
    worst[3] = std::max(worst[3], max_abs_diff(q.ext_fz, p.ext_fz, scale[3]));
    worst[4] = std::max(worst[4], max_abs_diff(q.ext_fx, p.ext_fx, scale[4]));
  }
  std::printf(
      "3-D gas at nx = 1 against the depth-averaged gas: |dP| %.1e of %.1e Pa, |dv| %.1e of "
      "%.1e, |dw| %.1e of %.1e m/s, |dF_z| %.1e of %.1e N, |dF_x| %.1e of %.1e N\n",
      worst[0], scale[0], worst[1], scale[1], worst[2], scale[2], worst[3], scale[3], worst[4],
      scale[4]);
  EXPECT_GT(scale[0], 10.0);  // a real pressure field
  EXPECT_GT(scale[1], 0.1);   // and cross flow
  for (int i = 0; i < 5; ++i) EXPECT_LE(worst[i], 1e-10 * scale[i]) << "quantity " << i;
}

// A simple cubic lattice of spacing a (three layers per 10 mm cell, so every cell inside the bed
// holds the same solid volume) across the whole box, a bed 0.3 m high, diameter for eps.
sim::Particles lattice_bed(double lx, double ly, double eps, double& d) {
  const double a = 0.01 / 3.0;
  d = a * std::cbrt(6.0 * (1.0 - eps) / M_PI);
  sim::Particles p;
  const int nx = static_cast<int>(std::lround(lx / a)), ny = static_cast<int>(std::lround(ly / a));
  for (int k = 0; k < 90; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        add_particle(p, (i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a, 0.5 * d, 2700);
  return p;
}

struct ErgunPoint {
  int nx;      // cells through the depth (3: band Cholesky; 5: conjugate gradients)
  double eps;  // void fraction of the lattice
  double u;    // superficial velocity, m/s
};

// The test's name in ctest: "3 cells, eps 0.45, U 1 m/s" (not the struct's bytes, padding
// included).
void PrintTo(const ErgunPoint& q, std::ostream* out) {
  *out << q.nx << " cells, eps " << q.eps << ", U " << q.u << " m/s";
}

class Gas3DErgun : public ::testing::TestWithParam<ErgunPoint> {};

TEST_P(Gas3DErgun, PressureGradientMatchesErgun) {
  // The depth-averaged packed-bed test on the 3-D grid: a uniform lattice bed through a 10 mm
  // cubic grid, 400 steps of 0.2 ms (~250 gas relaxation times, the transient gone). In steady
  // 1-D flow eps dP/dz = -beta U/eps is Ergun's equation, so dP/L between two heights inside the
  // bed must match it to 0.1% (round-off, the slight eps gradient at the read-out rows, and for
  // conjugate gradients continuity held to 1e-10 per step); the gas must not flow through the
  // depth (|u| < 1e-6 m/s).
  const ErgunPoint q = GetParam();
  const double depth = 0.01 * q.nx;
  const sim::Case setup = gas_case(0.15, depth, 0.5, 15, 50, q.nx);
  sim::GasState gas = sim::make_gas(setup);
  ASSERT_TRUE(gas.three_d);
  EXPECT_EQ(gas.band_solver, q.nx * 15 <= sim::kBandSolverMaxWidth);
  double d = 0;
  sim::Particles p = lattice_bed(depth, 0.15, q.eps, d);
  gas.drag.diameter = d;
  for (int s = 0; s < 400; ++s) sim::gas_step(gas, p, 2e-4, q.u, 1);
  const sim::Grid3& g = gas.g3.grid;
  auto layer_p = [&](int k) {
    double sum = 0;
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) sum += gas.g3.p[static_cast<std::size_t>(g.cell(i, j, k))];
    return sum / g.columns();
  };
  const int k1 = 5, k2 = 25;
  const double dpdl = (layer_p(k1) - layer_p(k2)) / ((k2 - k1) * g.h[2]);
  const double eps = gas.g3.eps[static_cast<std::size_t>(g.cell(1, 7, 10))];
  const double ergun = 150.0 * kMu * (1 - eps) * (1 - eps) * q.u / (eps * eps * eps * d * d) +
                       1.75 * kRhoG * (1 - eps) * q.u * q.u / (eps * eps * eps * d);
  double u_max = 0;
  for (double u : gas.g3.vel[0]) u_max = std::max(u_max, std::fabs(u));
  std::printf(
      "3-D packed bed %d x 15 x 50 (%s), eps %.4f U %.1f m/s: dP/L %.2f Pa/m, Ergun %.2f Pa/m "
      "(%+.4f%%), |u| through the depth %.1e m/s, %d CG iterations in the last step\n",
      q.nx, gas.band_solver ? "band" : "CG", eps, q.u, dpdl, ergun, 100.0 * (dpdl / ergun - 1.0),
      u_max, gas.stats.pressure_iterations);
  EXPECT_NEAR(eps, q.eps, 1e-9);
  EXPECT_NEAR(dpdl / ergun, 1.0, 1e-3);
  EXPECT_LT(u_max, 1e-6);
  EXPECT_LT(gas.stats.mass_residual, gas.band_solver ? 1e-12 : 1.01 * sim::kMassTolerance3);
}

// One point per solver (the 2-D suite covers the drag law at six): about 20 s each under ASan.
INSTANTIATE_TEST_SUITE_P(ErgunPoints, Gas3DErgun,
                         ::testing::Values(ErgunPoint{3, 0.45, 1.0}, ErgunPoint{5, 0.40, 2.0}));

TEST(Gas3D, MassAndInterphaseMomentumToRoundOffInAllThreeDirections) {
  // 3000 particles moving at random through a 4 x 12 x 30 grid at U = 3 m/s, on both solvers:
  // every step holds continuity (band: round-off; CG: kMassTolerance3) and the drag on the gas is
  // exactly minus the drag on the particles along X, Y and Z (1e-12 of the total).
  for (const bool band : {true, false}) {
    const sim::Case setup = gas_case(0.12, 0.04, 0.3, 12, 30, 4);
    sim::GasState gas = sim::make_gas(setup);
    gas.band_solver = band;  // 48 columns: the band by default
    sim::Particles p = moving_particles(3000, 0.04, 0.12, 0.2, 2.0, 101);
    double worst_mass = 0, worst_momentum[3] = {0, 0, 0};
    int most_iterations = 0;
    for (int s = 0; s < 40; ++s) {
      drift(p, 2e-4, 0.04, 0.12, 0.25);
      sim::gas_step(gas, p, 2e-4, 3.0, 1);
      const sim::GasStats& st = gas.stats;
      worst_mass = std::max(worst_mass, st.mass_residual);
      most_iterations = std::max(most_iterations, st.pressure_iterations);
      const double scale = std::fabs(st.drag_x) + std::fabs(st.drag_y) + std::fabs(st.drag_z);
      const double mismatch[3] = {st.drag_on_gas_x + st.drag_x, st.drag_on_gas_y + st.drag_y,
                                  st.drag_on_gas_z + st.drag_z};
      for (int a = 0; a < 3; ++a)
        worst_momentum[a] = std::max(worst_momentum[a], std::fabs(mismatch[a]) / scale);
    }
    std::printf(
        "3-D gas (%s): mass residual %.2e, interphase momentum mismatch X %.1e Y %.1e Z %.1e, "
        "at most %d CG iterations\n",
        band ? "band" : "CG", worst_mass, worst_momentum[0], worst_momentum[1], worst_momentum[2],
        most_iterations);
    EXPECT_LT(worst_mass, band ? 1e-12 : 1.01 * sim::kMassTolerance3);
    for (double m : worst_momentum) EXPECT_LT(m, 1e-12);
    EXPECT_GT(std::fabs(gas.stats.drag_x), 1e-4);  // the particles move through the depth
  }
}

TEST(Gas3D, BandAndConjugateGradientGiveTheSameGasStep) {
  // 20 steps of the scene above, band Cholesky against conjugate gradients: the iterative solve
  // stops at |residual| dt <= 1e-10 per cell, which on this grid keeps the pressure within 1e-6
  // of its scale (measured below) and the velocities likewise.
  const sim::Case setup = gas_case(0.12, 0.04, 0.3, 12, 30, 4);
  sim::GasState band = sim::make_gas(setup), cg = sim::make_gas(setup);
  cg.band_solver = false;
  sim::Particles p = moving_particles(3000, 0.04, 0.12, 0.2, 2.0, 202), q = p;
  double worst_p = 0, worst_w = 0, p_scale = 0, w_scale = 0;
  for (int s = 0; s < 20; ++s) {
    sim::gas_step(band, p, 2e-4, 3.0, 1);
    sim::gas_step(cg, q, 2e-4, 3.0, 1);
    worst_p = std::max(worst_p, max_abs_diff(cg.g3.p, band.g3.p, p_scale));
    worst_w = std::max(worst_w, max_abs_diff(cg.g3.vel[2], band.g3.vel[2], w_scale));
  }
  std::printf("3-D gas, band against CG: |dP| %.1e of %.1e Pa, |dw| %.1e of %.1e m/s\n", worst_p,
              p_scale, worst_w, w_scale);
  EXPECT_GT(p_scale, 10.0);
  EXPECT_LT(worst_p, 1e-6 * p_scale);
  EXPECT_LT(worst_w, 1e-6 * w_scale);
}

TEST(Gas3D, TerminalVelocityOfASingleSphere) {
  // One 4 mm sphere held in a uniform upflow in a 4 x 4 x 4 grid of 0.1 m cells: the gas force on
  // it equals its weight at U = v_t, 16.3 m/s with C_D 0.44 (docs/model.md), within 1%.
  sim::Case setup = gas_case(0.4, 0.4, 0.4, 4, 4, 4);
  setup.gas.drag = sim::DragModel::gidaspow;
  const double r = 0.002, m = 2700 * 4.0 / 3.0 * M_PI * r * r * r;
  auto force = [&](double u) {
    sim::GasState gas = sim::make_gas(setup);
    sim::Particles p;
    add_particle(p, 0.17, 0.2, 0.2, r, 2700);
    for (int s = 0; s < 20; ++s) sim::gas_step(gas, p, 2e-4, u, 1);
    // The sphere's own wake deflects the gas slightly through the depth (it sits off the
    // centre): measured 7e-7 of the lift.
    EXPECT_LT(std::fabs(p.ext_fx[0]), 1e-5 * std::fabs(p.ext_fz[0]));
    return p.ext_fz[0];
  };
  double lo = 5, hi = 30;
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (lo + hi);
    (force(mid) > m * sim::kGravity ? hi : lo) = mid;
  }
  std::printf("3-D gas: terminal velocity %.3f m/s (docs/model.md 16.3)\n", lo);
  EXPECT_NEAR(lo / 16.3, 1.0, 0.01);
}

TEST(Gas3D, AJetOverPartOfTheDepthEntersThereAndSpreads) {
  // A jet of 6 m/s over a quarter of the depth and of the width (the middle) opens at 10 ms into a
  // particle-free column at U = 0.5 m/s. The inlet then carries exactly (U A + v w x_w) through the
  // distributor and the gas leaves at that rate (continuity). Opening, the jet's extra flux
  // spreads through the depth as well as across (u != 0 inside; an inviscid column that starts
  // with the jet would stay a column), never through the X walls (u = 0 there), and the flow
  // is mirror-symmetric about the jet's centre plane x = D/2 to round-off.
  sim::Case setup = gas_case(0.16, 0.16, 0.32, 8, 16, 8);
  sim::InletJet jet;
  jet.center = 0.08;
  jet.width = 0.04;
  jet.velocity = 6.0;
  jet.x_center = 0.08;
  jet.x_width = 0.04;
  jet.start = 0.01;
  sim::GasState gas = sim::make_gas(setup);
  const sim::Grid3& g = gas.g3.grid;
  sim::Particles none;
  double u_wall = 0, u_inside = 0, asymmetry = 0;
  for (int s = 0; s < 30; ++s) {
    sim::set_inlet_flux(gas, 0.5, {jet}, s * 1e-3);
    sim::gas_step(gas, none, 1e-3, 1);
    for (int k = 0; k < g.n[2]; ++k)
      for (int j = 0; j < g.n[1]; ++j)
        for (int i = 0; i <= g.n[0]; ++i) {
          const double u = gas.g3.vel[0][static_cast<std::size_t>(g.face(0, i, j, k))];
          const double mirror =
              gas.g3.vel[0][static_cast<std::size_t>(g.face(0, g.n[0] - i, j, k))];
          asymmetry = std::max(asymmetry, std::fabs(u + mirror));
          (i == 0 || i == g.n[0] ? u_wall : u_inside) =
              std::max(i == 0 || i == g.n[0] ? u_wall : u_inside, std::fabs(u));
        }
  }
  const double face = g.h[0] * g.h[1];
  double inflow = 0, outflow = 0;
  for (int j = 0; j < g.n[1]; ++j)
    for (int i = 0; i < g.n[0]; ++i) {
      inflow += gas.g3.inlet[static_cast<std::size_t>(g.column(i, j))] * face;
      outflow += gas.g3.eps[static_cast<std::size_t>(g.cell(i, j, g.n[2] - 1))] *
                 gas.g3.vel[2][static_cast<std::size_t>(g.face(2, i, j, g.n[2]))] * face;
    }
  const double expect = 0.5 * 0.16 * 0.16 + 6.0 * 0.04 * 0.04;
  std::printf(
      "3-D jet: inflow %.6e m^3/s (expected %.6e), outflow %.6e; |u| inside %.3f m/s, at the "
      "X walls %.1e, asymmetry %.1e\n",
      inflow, expect, outflow, u_inside, u_wall, asymmetry);
  EXPECT_NEAR(inflow, expect, 1e-12);
  EXPECT_NEAR(outflow, expect, 1e-9);
  EXPECT_GT(u_inside, 0.05);
  EXPECT_EQ(u_wall, 0.0);
  EXPECT_LT(asymmetry, 1e-9 * u_inside);
  // What the rest of FluidBed reads: the depth average, or with output.slice_x the slice of
  // cells through the jet, where the gas rises faster than on average.
  const int k = 1, j = 3;  // just above the jet (y 0.06-0.10 m: cells 3 and 4)
  double mean = 0;
  for (int i = 0; i < g.n[0]; ++i)
    mean += gas.g3.vel[2][static_cast<std::size_t>(g.face(2, i, j, k))] / g.n[0];
  EXPECT_DOUBLE_EQ(gas.w[static_cast<std::size_t>(gas.grid.wface(j, k))], mean);
  sim::Case sliced = setup;
  sliced.output.slice_x = 0.075;  // cell 3 of 8 (0.06-0.08 m): in the jet
  sim::GasState view = sim::make_gas(sliced);
  ASSERT_EQ(view.view_slice, 3);
  for (int s = 0; s < 30; ++s) {
    sim::set_inlet_flux(view, 0.5, {jet}, s * 1e-3);
    sim::gas_step(view, none, 1e-3, 1);
  }
  const double in_slice = view.g3.vel[2][static_cast<std::size_t>(g.face(2, 3, j, k))];
  EXPECT_EQ(view.w[static_cast<std::size_t>(view.grid.wface(j, k))], in_slice);
  EXPECT_GT(in_slice, 1.2 * mean);
  std::printf("3-D jet at z = %.2f m: w %.3f m/s in the slice through it, %.3f m/s depth mean\n",
              (k + 0.0) * g.h[2], in_slice, mean);
}

TEST(Gas3D, TheSliceShownIsAViewOnly) {
  // The UI's slice through the depth (set_view_slice) changes what the 2-D fields show, at once,
  // and nothing else: the 3-D gas and the forces on the particles stay the same bits as a run
  // that never changed its view; back at x < 0 the 2-D fields are the depth average again.
  const sim::Case setup = gas_case(0.12, 0.04, 0.3, 12, 30, 4);
  sim::GasState plain = sim::make_gas(setup), viewed = sim::make_gas(setup);
  sim::Particles p = moving_particles(3000, 0.04, 0.12, 0.2, 2.0, 404), q = p;
  const sim::Grid3& g = viewed.g3.grid;
  for (int s = 0; s < 12; ++s) {
    if (s == 4) {
      ASSERT_TRUE(sim::set_view_slice(viewed, 0.035));  // cell 3 of 4 (0.03-0.04 m)
      ASSERT_EQ(viewed.view_slice, 3);
      for (int k = 0; k < g.n[2]; ++k)
        for (int j = 0; j < g.n[1]; ++j)
          ASSERT_EQ(viewed.eps[static_cast<std::size_t>(viewed.grid.cell(j, k))],
                    viewed.g3.eps[static_cast<std::size_t>(g.cell(3, j, k))]);
      EXPECT_NE(viewed.eps, plain.eps);  // the particles are not uniform through the depth
    }
    if (s == 8) {
      ASSERT_TRUE(sim::set_view_slice(viewed, -1));
      EXPECT_EQ(viewed.view_slice, -1);
      EXPECT_EQ(viewed.eps, plain.eps);
      EXPECT_EQ(viewed.w, plain.w);
    }
    sim::gas_step(plain, p, 2e-4, 3.0, 1);
    sim::gas_step(viewed, q, 2e-4, 3.0, 1);
    drift(p, 2e-4, 0.04, 0.12, 0.2);
    drift(q, 2e-4, 0.04, 0.12, 0.2);
    ASSERT_EQ(plain.g3.p, viewed.g3.p) << "step " << s;
    ASSERT_EQ(plain.g3.vel[0], viewed.g3.vel[0]) << "step " << s;
    ASSERT_EQ(plain.g3.vel[2], viewed.g3.vel[2]) << "step " << s;
    ASSERT_EQ(p.ext_fz, q.ext_fz) << "step " << s;
    ASSERT_EQ(p.ext_fx, q.ext_fx) << "step " << s;
  }
  // The depth-averaged gas has no slices to show.
  sim::GasState flat = sim::make_gas(gas_case(0.12, 0.04, 0.3, 12, 30, 1));
  EXPECT_FALSE(sim::set_view_slice(flat, 0.02));
  EXPECT_EQ(flat.view_slice, -1);
}

TEST(Gas3D, TheSameBitsOnOneAndTwoThreads) {
  // Deposits summed per block band, dot products per layer: the 3-D gas's state and the forces on
  // the particles are the same bits for any thread count, on both solvers.
  for (const bool band : {true, false}) {
    const sim::Case setup = gas_case(0.12, 0.04, 0.3, 12, 30, 4);
    sim::GasState one = sim::make_gas(setup), two = sim::make_gas(setup);
    one.band_solver = two.band_solver = band;
    sim::Particles p = moving_particles(3000, 0.04, 0.12, 0.2, 2.0, 303), q = p;
    for (int s = 0; s < 10; ++s) {
      sim::gas_step(one, p, 2e-4, 3.0, 1);
      sim::gas_step(two, q, 2e-4, 3.0, 2);
    }
    EXPECT_EQ(one.g3.p, two.g3.p);
    EXPECT_EQ(one.g3.vel[0], two.g3.vel[0]);
    EXPECT_EQ(one.g3.vel[2], two.g3.vel[2]);
    EXPECT_EQ(p.ext_fx, q.ext_fx);
    EXPECT_EQ(p.ext_fz, q.ext_fz);
  }
}

}  // namespace
