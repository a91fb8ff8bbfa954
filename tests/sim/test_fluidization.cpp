// Whole-bed validation of the coupled gas and particles (docs/model.md sections 5 and 6): the
// fluidized plateau of the pressure drop equals the bed weight per area (vertical), its scaling
// with the inclination (30 degrees), and a fixed bed below minimum fluidization against Ergun.
//
// The bed: 4000 particles of 4 mm (the defaults: 2700 kg/m^3, k_n = 800 N/m, e = 0.9, mu = 0.3
// for particles and walls) in the default cross-section W = 0.15 m, D = 0.02 m, cut to H = 0.4 m
// with 15 x 40 gas cells of 10 mm, seed dt 2e-4 s, one thread. Settled it is 0.076 m high
// (solid fraction 0.59, void fraction 0.41), so u_mf from Ergun at its voidage is 1.77 m/s
// (2.05 m/s at docs/model.md's eps_mf = 0.45). Poured and settled without gas, then the gas is
// switched on (sim::enable_gas), as in every run.
//
// Why U = 2.6 m/s (1.47 u_mf) and not 3-3.5 m/s: measured (this bed in a 0.5 m column, 1 s of
// gas), the bed slugs from ~3 m/s on: at 3.0 m/s its surface swings between 0.08 and 0.25 m and dP
// between ~700 and ~1900 Pa with a period of ~0.5 s (std 238 Pa over 0.5-1.0 s), at 3.2 m/s up to
// 0.33 m (std 362 Pa), so a 0.5 s mean depends on the phase of one slug (ratio 0.95-0.96). At
// 2.6 m/s the start-up plug collapses within 0.5 s and the bed then bubbles (dP std 33-48 Pa).
#include "sim/case.h"
#include "sim/diagnostics.h"
#include "sim/state.h"
#include "sim/step.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>

namespace {

constexpr double kFluidizedU = 2.6;  // m/s, 1.47 u_mf of the settled bed (see the header)
constexpr double kFixedU = 1.0;      // m/s, 0.56 u_mf

sim::Case bed_case(double angle_deg, double inlet_velocity) {
  sim::Case setup;
  setup.column.width = 0.15;
  setup.column.depth = 0.02;
  setup.column.height = 0.4;
  setup.column.angle_deg = angle_deg;
  setup.particles.count = 4000;
  setup.particles.seed = 1;
  setup.gas.model = sim::GasModel::coupled;
  setup.gas.cells_y = 15;
  setup.gas.cells_z = 40;
  setup.inlet.velocity = inlet_velocity;
  setup.fill.packing_fraction = 0.3;  // a denser cloud: a shorter fall, a quicker settle
  setup.numerics.threads = 1;
  sim::derive(setup);
  return setup;
}

// N V_p (rho_p - rho_g) g / (W D): the weight per area of the vertical bed (docs/model.md section
// 6), computed here from the case, independently of Derived::bed_weight_per_area.
double weight_per_area(const sim::Case& setup) {
  const double d = setup.particles.diameter;
  const double vp = std::numbers::pi * d * d * d / 6.0;
  return setup.particles.count * vp * (setup.particles.density - setup.gas.density) *
         sim::kGravity / (setup.column.width * setup.column.depth);
}

double ergun_gradient(double eps, double u, const sim::Case& setup) {
  const double d = setup.particles.diameter, mu = setup.gas.viscosity;
  const double rho = setup.gas.density;
  return 150.0 * mu * (1 - eps) * (1 - eps) * u / (eps * eps * eps * d * d) +
         1.75 * rho * (1 - eps) * u * u / (eps * eps * eps * d);
}

struct Settled {
  sim::State state;
  double height = 0;          // bed height (sim::bed_profile), m
  double bulk_fraction = 0;   // -
  double kinetic_energy = 0;  // J
};

Settled settle(const sim::Case& setup) {
  Settled b{sim::make_state(setup)};
  const sim::SettleReport rep = sim::prepare_bed(b.state, setup);
  EXPECT_TRUE(rep.settled) << "the bed did not settle in " << rep.time << " s";
  const sim::Diagnostics d = sim::compute_diagnostics(b.state);
  b.height = d.bed_height;
  b.bulk_fraction = d.solid_fraction;
  b.kinetic_energy = d.kinetic_energy;
  return b;
}

// Time averages over the gas time window [t0, t1] (s since the gas was switched on), every gas
// step (gas_every = 1: every DEM step).
struct Averages {
  double dp_mean = 0, dp_std = 0;  // GasStats::pressure_drop, Pa
  double gas_force = 0;            // sum of the gas force on the particles along Z, / (W D), Pa
  double wall_force = 0;           // Z force of all walls on the particles (Newton), / (W D), Pa
  double height_mean = 0;          // bed height, m (sampled every 0.01 s)
  double height_min = 1e9, height_max = 0;
  double kinetic_max = 0;        // largest kinetic energy over the whole run, J
  double dp_startup_max = 0;     // largest pressure drop before t0 (the start-up), Pa
  double mass_residual_max = 0;  // largest continuity residual, -
  double momentum_change = 0;    // particle momentum along Z at t1 minus at t0, kg m/s
  long samples = 0;
};

Averages run_gas(sim::State& s, const sim::Case& setup, double t0, double t1) {
  sim::enable_gas(s, setup);
  const double area = setup.column.width * setup.column.depth;
  const sim::Vec3 g = sim::gravity_vector(setup.column.angle_deg);
  const std::int64_t first = std::llround(t0 / s.dt), last = std::llround(t1 / s.dt);
  const std::int64_t every_height = std::llround(0.01 / s.dt);
  Averages a;
  double sum = 0, sum2 = 0, gas = 0, walls = 0, pz0 = 0, height_sum = 0;
  long heights = 0;
  for (std::int64_t k = 1; k <= last; ++k) {
    sim::step(s);
    const sim::GasStats& st = s.gas.stats;
    a.mass_residual_max = std::max(a.mass_residual_max, st.mass_residual);
    if (k % every_height == 0 || k == first || k == last) {
      const sim::Diagnostics d = sim::compute_diagnostics(s);
      a.kinetic_max = std::max(a.kinetic_max, d.kinetic_energy);
      if (k == first) pz0 = d.momentum_z;
      if (k >= first) {
        height_sum += d.bed_height;
        ++heights;
        a.height_min = std::min(a.height_min, d.bed_height);
        a.height_max = std::max(a.height_max, d.bed_height);
      }
      if (k == last) a.momentum_change = d.momentum_z - pz0;
    }
    if (k < first) {
      a.dp_startup_max = std::max(a.dp_startup_max, st.pressure_drop);
      continue;
    }
    sum += st.pressure_drop;
    sum2 += st.pressure_drop * st.pressure_drop;
    const sim::Particles& p = s.particles;
    for (std::size_t i = 0; i < p.size(); ++i) {
      gas += p.ext_fz[i];
      // p.fz = contacts + gravity + gas; pair forces cancel in the sum, so what remains after
      // gravity and gas is the force of the walls (distributor, lid, and side-wall friction).
      walls += p.fz[i] - p.ext_fz[i] - g.z / p.inv_mass[i];
    }
    ++a.samples;
  }
  const double n = static_cast<double>(a.samples);
  a.dp_mean = sum / n;
  a.dp_std = std::sqrt(std::max(0.0, sum2 / n - a.dp_mean * a.dp_mean));
  a.gas_force = gas / n / area;
  a.wall_force = walls / n / area;
  a.height_mean = height_sum / static_cast<double>(heights);
  return a;
}

// The averaging window. The start-up: the packed bed's resistance at 2.6 m/s (Ergun 2.0 W at its
// voidage, 1.87-1.90 W measured in the first steps) lifts it as a plug, which rises until ~0.26 s
// and collapses at ~0.45 s (seed 1: centre of mass highest at 0.26 s, bed surface back at 0.07 m at
// 0.44-0.48 s; the other seeds' bed heights alike); from 0.5 s on the bed bubbles with
// a dP std of 33-48 Pa and a slow breathing of ~0.2-0.4 s period. 0.5 s of averaging covers 1-2
// breathing periods. Measured ratio over [0.5, 1.0] s for pouring seeds 1-6: 0.980-0.992 (this
// test: seed 1, 0.980). The window is not arbitrary, though: the start-up synchronises the
// bed's slow cycle, and in a 0.5 m column later windows gave lower means, [1.0, 1.5] s 0.964-0.974
// (seeds 1-4; two of four outside 3%) and [0.5, 2.0] s 0.973-0.986.
constexpr double kWindow0 = 0.5, kWindow1 = 1.0;

TEST(Fluidization, VerticalPlateauEqualsBedWeight) {
  // Tolerance 3%. What the plateau misses in this model, measured with the sums printed below:
  // - the distributor carries ~2% of the weight (the bottom layer, wall-ordered and looser than the
  //   bulk, gets less drag per particle than it weighs and rests on the floor; with wall friction 0
  //   it is 2-4%); side-wall friction is negligible at 2.6 m/s (walls in total ~= distributor);
  // - the gas enters at U/eps and leaves at U: dP = F_gas/A - rho U^2 (1/eps_in - 1) = F_gas/A -
  //   7-10 Pa (0.6-0.8%), the difference between the gas force on the particles and dP below;
  // - the finite window: the particles' momentum change over it, dp_z / (T A), is printed.
  // So the expected ratio is ~0.97-0.99. Once the bed is fluidized any drag law gives its weight:
  // what this checks is the momentum coupling, that the particles feel what the pressure drop says
  // (the pressure-gradient force on them, the drag given back to the gas, the dP diagnostic), not
  // the drag's magnitude (the fixed-bed test below). A missing or doubled pressure force on the
  // particles, a lost interphase force or a bed left resting on the distributor fails.
  const sim::Case setup = bed_case(0.0, kFluidizedU);
  Settled bed = settle(setup);
  const Averages a = run_gas(bed.state, setup, kWindow0, kWindow1);
  const double w = weight_per_area(setup), area = setup.column.width * setup.column.depth;
  std::printf(
      "vertical bed, U = %.1f m/s, window [%.1f, %.1f] s (%ld gas steps): dP mean %.1f Pa, std "
      "%.1f Pa, weight %.1f Pa, ratio %.4f\n",
      kFluidizedU, kWindow0, kWindow1, a.samples, a.dp_mean, a.dp_std, w, a.dp_mean / w);
  std::printf(
      "  gas force on the particles / A: %.4f W; walls (distributor + friction): %.4f W; momentum "
      "change / (T A): %.4f W; start-up peak dP %.4f W\n",
      a.gas_force / w, a.wall_force / w, a.momentum_change / ((kWindow1 - kWindow0) * area) / w,
      a.dp_startup_max / w);
  std::printf("  bed height settled %.4f m, in the window %.4f m (%.4f-%.4f)\n", bed.height,
              a.height_mean, a.height_min, a.height_max);
  EXPECT_NEAR(a.dp_mean / w, 1.0, 0.03);
  // It is fluidized: the packed bed resisted more than its weight at start-up (so it had to
  // expand), and it stands expanded (measured ~1.25x; a fixed bed changes by < 2%).
  EXPECT_GT(a.dp_startup_max, 1.2 * w);
  EXPECT_GT(a.height_mean, 1.1 * bed.height);
  EXPECT_LT(a.mass_residual_max, 1e-12);  // a direct solve: round-off (gas tests)
}

TEST(Fluidization, TiltedPlateauScalesWithCosineAndWallFriction) {
  // The same bed poured, settled and fluidized at 30 degrees. Along the column only g cos(theta)
  // acts; the component g sin(theta) presses the bed on the lower wall, whose Coulomb friction
  // (mu_w = 0.3) can carry up to +-mu_w sin(theta) of the weight along the axis, depending on
  // whether the particles there slide down (circulation) or up. A fully fluidized tilted bed thus
  // has dP/W in [cos - mu_w sin, cos + mu_w sin] = [0.716, 1.016]; the bounds asserted are those
  // widened by the 3% of the vertical test: [0.695, 1.046]. Measured over [0.4, 0.8] s, seeds 1-5:
  // 0.719-0.731 of W (this test: seed 1, 0.719; over the vertical plateau 0.726-0.734): at the low
  // end, the walls carry 14-15% of the weight (the distributor ~4%, the rest lower-wall friction).
  // With wall friction 0 (0.5 m column, 0.5-1.5 s) the ratio was 0.817 (0.94 of cos 30: the rest
  // is gas bypassing along the upper wall and the distributor). Below cos(theta) - mu
  // sin(theta) would mean more bypassing or a defluidized bed; above cos + mu sin, a force that
  // does not exist. W here is the vertical weight: the vertical plateau is W within 3%
  // (VerticalPlateauEqualsBedWeight), and recomputing it would double this test's time.
  const double theta = 30.0 * std::numbers::pi / 180.0;
  const sim::Case setup = bed_case(30.0, kFluidizedU);
  const double mu =
      setup.contact.wall_friction >= 0 ? setup.contact.wall_friction : setup.contact.friction;
  Settled bed = settle(setup);
  // The tilted start-up is shorter: the gas breaks through along the upper wall at once (dP below
  // the weight from ~0.15 s on) and the bed then oscillates regularly with a period of ~0.2 s, so
  // 0.4-0.8 s covers two periods. Measured in a 0.5 m column over [0.3, 0.7], [0.5, 1.0] and
  // [1.0, 2.0] s: 0.724, 0.723, 0.716 of W.
  const double t0 = 0.4, t1 = 0.8;
  const Averages a = run_gas(bed.state, setup, t0, t1);
  const double w = weight_per_area(setup);
  const double ratio = a.dp_mean / w;
  std::printf(
      "tilted 30 deg, U = %.1f m/s, window [%.1f, %.1f] s: dP mean %.1f Pa, std %.1f Pa; over the "
      "vertical weight %.4f (cos 30 = %.4f, cos - mu sin = %.4f, cos + mu sin = %.4f); over the "
      "vertical plateau measured by VerticalPlateauEqualsBedWeight (0.980-0.992 W) %.4f-%.4f\n",
      kFluidizedU, t0, t1, a.dp_mean, a.dp_std, ratio, std::cos(theta),
      std::cos(theta) - mu * std::sin(theta), std::cos(theta) + mu * std::sin(theta), ratio / 0.992,
      ratio / 0.980);
  std::printf("  gas force / A: %.4f W; walls: %.4f W\n", a.gas_force / w, a.wall_force / w);
  EXPECT_GT(ratio, 0.97 * (std::cos(theta) - mu * std::sin(theta)));
  EXPECT_LT(ratio, 1.03 * (std::cos(theta) + mu * std::sin(theta)));
  EXPECT_LT(a.mass_residual_max, 1e-12);
}

TEST(Fluidization, FixedBedBelowMinimumFluidizationFollowsErgun) {
  // U = 1.0 m/s, 0.56 u_mf: the gas carries about a third of the weight, the bed stays packed.
  const sim::Case setup = bed_case(0.0, kFixedU);
  Settled bed = settle(setup);
  // The gas relaxes in milliseconds (eps rho / beta ~ 1e-3 s at 1 m/s); the particles settle onto
  // the lighter load within tens of ms. Average over 0.1-0.2 s.
  const Averages a = run_gas(bed.state, setup, 0.1, 0.2);
  const double w = weight_per_area(setup);
  const sim::Diagnostics end = sim::compute_diagnostics(bed.state);
  // Measured bed voidage: the particles' volume over the bed volume W D h (h from bed_profile).
  const double d = setup.particles.diameter;
  const double solid = setup.particles.count * std::numbers::pi * d * d * d / 6.0;
  const double eps_bed = 1.0 - solid / (setup.column.width * setup.column.depth * a.height_mean);
  const double ergun = ergun_gradient(eps_bed, kFixedU, setup) * a.height_mean;
  // The same law integrated over the gas grid's own row-averaged void fraction (no bed height).
  const sim::GasState& gas = bed.state.gas;
  double ergun_rows = 0;
  for (int k = 0; k < gas.grid.nz; ++k) {
    double e = 0;
    for (int j = 0; j < gas.grid.ny; ++j)
      e += gas.eps[static_cast<std::size_t>(gas.grid.cell(j, k))];
    e /= gas.grid.ny;
    if (e < 0.999) ergun_rows += ergun_gradient(e, kFixedU, setup) * gas.grid.dz;
  }
  std::printf(
      "fixed bed, U = %.1f m/s: dP mean %.1f Pa (std %.2f), weight %.1f Pa (ratio %.4f); bed "
      "height %.4f -> %.4f m (%+.3f%%), voidage %.4f, Ergun %.1f Pa (dP/Ergun %.4f), Ergun over "
      "the grid rows %.1f Pa (dP/that %.4f); kinetic energy settled %.2e J, largest %.2e J\n",
      kFixedU, a.dp_mean, a.dp_std, w, a.dp_mean / w, bed.height, end.bed_height,
      100.0 * (end.bed_height / bed.height - 1.0), eps_bed, ergun, a.dp_mean / ergun, ergun_rows,
      a.dp_mean / ergun_rows, bed.kinetic_energy, a.kinetic_max);
  // Not expanded: the bed height (end, and largest over the run) within 2% of the settled one
  // (measured -0.56 to -0.72%: the bed still creeps down a little, as it does without gas).
  EXPECT_LT(std::fabs(end.bed_height / bed.height - 1.0), 0.02);
  EXPECT_LT(a.height_max / bed.height - 1.0, 0.02);
  // At rest: the kinetic energy (sampled every 0.01 s) stays below M v^2 with v = sqrt(2) x the
  // settling criterion's rms speed (fill.rest_velocity = 0.01 m/s): 3.6e-5 J. Measured 1.0-1.5e-5 J
  // (the seed-dt agitation of the settled bed); the fluidized bed has 2e-3 - 2e-2 J.
  const double mass = setup.particles.density * solid;
  EXPECT_LT(a.kinetic_max, mass * setup.fill.rest_velocity * setup.fill.rest_velocity);
  EXPECT_LT(a.dp_mean, w);
  // Ergun for the measured voidage, 15%: dP is steep in the voidage; at fixed solid volume
  // d ln(dP) / d ln(h) = -3 (1 - eps)/eps = -4.3 for the inertial term (84% of Ergun at 1 m/s),
  // -5.3 for the viscous one, so the bed height's uncertainty of a fraction of a diameter (0.5 mm =
  // 0.7%) alone is ~3%; and the voidage is not uniform: the layers at the side walls and at the
  // distributor are looser (eps ~0.45-0.5 within a diameter) and the gas takes them, so the bed
  // resists less than its mean voidage says. Measured dP/Ergun 0.922-0.926 (seeds 1-5, ASan).
  EXPECT_NEAR(a.dp_mean / ergun, 1.0, 0.15);
  // Over the grid rows (each row's mean void fraction, no bed height involved) the difference is
  // only what the 2-D flow gains by going round the denser cells, measured 0.966-0.969: 10%.
  EXPECT_NEAR(a.dp_mean / ergun_rows, 1.0, 0.10);
  EXPECT_LT(a.mass_residual_max, 1e-12);
}

}  // namespace
