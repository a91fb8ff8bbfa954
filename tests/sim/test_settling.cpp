// Settled beds made by prepare_bed (pour + settle + tracers): the lean of a tilted bed on the lower
// wall, the bulk packing and height of a vertical bed, and bit-identical reruns (same seed, and one
// thread against two).
#include "sim/case.h"
#include "sim/diagnostics.h"
#include "sim/state.h"
#include "sim/step.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <numbers>
#include <vector>

namespace {

// The default column cross-section (W = 0.15 m, D = 0.02 m) cut to 0.3 m high, 2000 default
// particles (settled height ~0.039 m), seed fidelity, one thread.
sim::Case small_bed_case(double angle_deg, int count = 2000) {
  sim::Case setup;
  setup.column.height = 0.3;
  setup.column.angle_deg = angle_deg;
  setup.particles.count = count;
  setup.particles.seed = 1;
  setup.numerics.threads = 1;
  sim::derive(setup);
  return setup;
}

struct Bed {
  sim::Case setup;
  sim::State state;
  sim::SettleReport report;
  sim::Diagnostics diag;
};

std::unique_ptr<Bed> settle_bed(const sim::Case& setup) {
  auto bed = std::make_unique<Bed>();
  bed->setup = setup;
  bed->state = sim::make_state(setup);
  bed->report = sim::prepare_bed(bed->state, setup);
  bed->diag = sim::compute_diagnostics(bed->state);
  return bed;
}

// The vertical and the 30 degree bed, each settled once per process on first use (ctest runs every
// test in its own process: a test settles only the beds it reads).
const Bed& settled_bed(double angle_deg) {
  static std::unique_ptr<Bed> vertical, tilted;
  std::unique_ptr<Bed>& bed = angle_deg == 0.0 ? vertical : tilted;
  if (!bed) {
    bed = settle_bed(small_bed_case(angle_deg));
    std::printf(
        "settle at %.0f deg: settled %d after %.3f s (%lld steps, %.2f s wall), rms %.4f "
        "m/s, max %.4f m/s\n",
        angle_deg, bed->report.settled, bed->report.time, static_cast<long long>(bed->report.steps),
        bed->report.wall_seconds, bed->report.rms_speed, bed->report.max_speed);
  }
  return *bed;
}

// Centre-of-mass shift along Y of a bed of mean height h (area W h in the Y-Z plane, uniform
// density) whose surface is flat and normal to gravity tilted by theta: z_s = a + tan(theta)(y -
// W/2). Untruncated (h >= tan(theta) W/2): tan(theta) W^2/(12 h). Otherwise the surface meets the
// floor at y0 and the bed is a triangle on the lower wall.
double flat_surface_com_shift(double width, double h, double theta) {
  const double t = std::tan(theta);
  if (h >= 0.5 * t * width) return t * width * width / (12.0 * h);
  const double base = std::sqrt(2.0 * width * h / t);  // W - y0
  const double y0 = width - base;
  return y0 + 2.0 / 3.0 * base - 0.5 * width;
}

TEST(SettledBed, TiltedBedLeansOnTheLowerWall) {
  // Gravity g0 (0, sin 30, -cos 30) pushes the bed toward Y = W: its centre of mass moves to
  // larger Y than the vertical bed's (same seed, same pour). A fluid would take a surface normal to
  // gravity (flat_surface_com_shift). A granular bed stops flowing once its surface is within the
  // angle of repose of the horizontal (~20-25 deg for spheres with mu = 0.3), so its surface is
  // less tilted in the column frame: the measured slope is ~21 deg against the fluid's 30 deg.
  // Bounds: at most the fluid estimate + 20% (the pour collapses from a cloud that is flat in the
  // column frame, so the surface does not overshoot the horizontal; 20% for the continuum
  // estimate, wall layering, one-particle roughness); at least 0.3x (a repose angle of 20 deg
  // leaves a 10 deg column-frame slope, tan 10/tan 30 = 0.31).
  const Bed& vertical = settled_bed(0.0);
  const Bed& tilted = settled_bed(30.0);
  ASSERT_TRUE(vertical.report.settled);
  ASSERT_TRUE(tilted.report.settled);
  const double shift = tilted.diag.com_y - vertical.diag.com_y;
  const double h = vertical.diag.bed_height;
  const double theta = 30.0 * std::numbers::pi / 180.0;
  const double estimate = flat_surface_com_shift(tilted.setup.column.width, h, theta);
  std::printf(
      "tilted bed (30 deg, N = 2000): com_y %.5f m vs vertical %.5f m: shift %.5f m; "
      "flat-surface estimate %.5f m (h = %.4f m, untruncated tan W^2/(12h) = %.5f m); "
      "ratio %.3f\n",
      tilted.diag.com_y, vertical.diag.com_y, shift, estimate, h,
      std::tan(theta) * 0.15 * 0.15 / (12.0 * h), shift / estimate);
  EXPECT_GT(shift, 0.0);
  EXPECT_GT(shift, 0.3 * estimate);
  EXPECT_LT(shift, 1.2 * estimate);
  // The vertical bed itself is centred (symmetric pour): within 2 mm (half a diameter) of W/2.
  EXPECT_NEAR(vertical.diag.com_y, 0.5 * vertical.setup.column.width, 2e-3);
}

TEST(SettledBed, VerticalBedPacksRandomlyAndItsHeightMatchesItsVolume) {
  // Poured, frictional (mu = 0.3) spheres settle between random loose (~0.55) and random close
  // (~0.64) packing; 0.68 leaves room for the slab median's scatter. The height (where the slab
  // profile falls to half the bulk value) must hold the solid volume at the bulk fraction:
  // N V_p/(W D phi) within 5% (the low-density layer at the floor, ~1/2 d of ~10 d, and the
  // rough surface shift it by a few percent).
  const Bed& bed = settled_bed(0.0);
  ASSERT_TRUE(bed.report.settled);
  const double phi = bed.diag.solid_fraction, h = bed.diag.bed_height;
  const double volume = bed.setup.particles.count * bed.setup.derived.particle_volume;
  const double h_volume = volume / (bed.setup.column.width * bed.setup.column.depth * phi);
  std::printf(
      "vertical bed: bulk solid fraction %.4f, height %.5f m, N V_p/(W D phi) %.5f m "
      "(ratio %.4f)\n",
      phi, h, h_volume, h / h_volume);
  EXPECT_GT(phi, 0.55);
  EXPECT_LT(phi, 0.68);
  EXPECT_NEAR(h / h_volume, 1.0, 0.05);
}

TEST(SettledBed, FillFrictionSetsThePackingAndTheRunKeepsItsOwn) {
  // fill.friction = 0 while settling: frictionless spheres slide into a denser packing (towards
  // random close packing, 0.64) than the mu = 0.3 bed above (about 0.59); after settling the
  // contacts have the run's friction again. The 0.02 margin is several times the slab median's
  // scatter between pourings (the 0.55..0.68 window above is for any pouring).
  const Bed& rough = settled_bed(0.0);
  sim::Case setup = small_bed_case(0.0);
  setup.fill.friction = 0.0;
  const std::unique_ptr<Bed> smooth = settle_bed(setup);
  ASSERT_TRUE(smooth->report.settled);
  std::printf("vertical bed: solid fraction %.4f settled with friction 0, %.4f with 0.3\n",
              smooth->diag.solid_fraction, rough.diag.solid_fraction);
  EXPECT_GT(smooth->diag.solid_fraction, rough.diag.solid_fraction + 0.02);
  EXPECT_EQ(smooth->state.law.mu_pp, 0.3);
  EXPECT_EQ(smooth->state.law.mu_pw, 0.3);
  EXPECT_EQ(smooth->state.law.mu_fb, 0.3);
}

// --- Determinism ---

// Pour + settle (capped at 0.3 s) + 200 steps of a 1000-particle bed.
std::unique_ptr<Bed> short_run(int threads) {
  sim::Case setup = small_bed_case(20.0, 1000);
  setup.fill.max_time = 0.3;
  setup.numerics.threads = threads;
  sim::derive(setup);
  auto bed = std::make_unique<Bed>();
  bed->setup = setup;
  bed->state = sim::make_state(setup);
  EXPECT_EQ(bed->state.threads, threads);
  bed->report = sim::prepare_bed(bed->state, setup);
  for (int n = 0; n < 200; ++n) sim::step(bed->state);
  return bed;
}

// Number of (particle, field) values that differ in any bit, matching particles by id.
std::size_t differing_values(const sim::Particles& a, const sim::Particles& b) {
  if (a.size() != b.size()) return static_cast<std::size_t>(-1);
  std::vector<std::size_t> at(b.size());
  for (std::size_t k = 0; k < b.size(); ++k) at[static_cast<std::size_t>(b.id[k])] = k;
  std::size_t diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::size_t j = at[static_cast<std::size_t>(a.id[i])];
    const double va[] = {a.x[i],  a.y[i],  a.z[i],  a.vx[i], a.vy[i],
                         a.vz[i], a.wx[i], a.wy[i], a.wz[i]};
    const double vb[] = {b.x[j],  b.y[j],  b.z[j],  b.vx[j], b.vy[j],
                         b.vz[j], b.wx[j], b.wy[j], b.wz[j]};
    for (int c = 0; c < 9; ++c) diff += va[c] == vb[c] ? 0 : 1;
    diff += a.group[i] == b.group[j] ? 0 : 1;
  }
  return diff;
}

TEST(Determinism, SameCaseAndSeedGiveBitIdenticalRuns) {
  const auto a = short_run(1);
  const auto b = short_run(1);
  EXPECT_EQ(a->state.step, b->state.step);
  EXPECT_EQ(a->report.steps, b->report.steps);
  EXPECT_EQ(differing_values(a->state.particles, b->state.particles), 0u);
}

TEST(Determinism, OneAndTwoThreadsGiveBitIdenticalRuns) {
  // neighbor_list.h: every parallel loop writes only its own slots and each particle sums its
  // pair forces in a fixed order, so the thread count must not change a bit.
  const auto a = short_run(1);
  const auto b = short_run(2);
  EXPECT_EQ(a->state.step, b->state.step);
  EXPECT_EQ(a->state.neighbors.builds, b->state.neighbors.builds);
  EXPECT_EQ(differing_values(a->state.particles, b->state.particles), 0u);
  // Same array order as well (the rebuild's sort is stable and thread-independent).
  EXPECT_EQ(a->state.particles.id, b->state.particles.id);
}

}  // namespace
