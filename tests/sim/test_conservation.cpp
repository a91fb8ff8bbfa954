// Conservation laws of the DEM step: energy of an elastic frictionless gas (docs/model.md section
// 6), linear momentum of isolated pairs and clusters, and angular momentum (orbital x m v + spin I
// w).
#include "sim/case.h"
#include "sim/diagnostics.h"
#include "sim/state.h"
#include "sim/step.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "dem_scene.h"

namespace {

using fbtest::Ball;
using fbtest::make_scene;
using fbtest::scene_case;

constexpr double kR = 2.0e-3;

using fbtest::Rng;

// n non-overlapping spheres (radius kR) at random in [lo, hi] (centres), velocities uniform in
// [-v, v] per component, spins uniform in [-w, w].
std::vector<Ball> random_cloud(int n, const double lo[3], const double hi[3], double v, double w,
                               std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Ball> balls;
  while (static_cast<int>(balls.size()) < n) {
    Ball b;
    b.x = lo[0] + (hi[0] - lo[0]) * rng.uniform();
    b.y = lo[1] + (hi[1] - lo[1]) * rng.uniform();
    b.z = lo[2] + (hi[2] - lo[2]) * rng.uniform();
    bool free = true;
    for (const Ball& o : balls) {
      const double dx = o.x - b.x, dy = o.y - b.y, dz = o.z - b.z;
      if (dx * dx + dy * dy + dz * dz < 4.0 * kR * kR * 1.0001) {
        free = false;
        break;
      }
    }
    if (!free) continue;
    b.vx = v * (2 * rng.uniform() - 1);
    b.vy = v * (2 * rng.uniform() - 1);
    b.vz = v * (2 * rng.uniform() - 1);
    b.wx = w * (2 * rng.uniform() - 1);
    b.wy = w * (2 * rng.uniform() - 1);
    b.wz = w * (2 * rng.uniform() - 1);
    balls.push_back(b);
  }
  return balls;
}

// Elastic energy of the normal springs, 1/2 k_n delta^2 over every open p-p and wall contact
// (brute force; the tangential springs hold nothing when mu = 0).
double spring_energy(const sim::State& s) {
  const sim::Particles& p = s.particles;
  const double k = s.law.k_n;
  double e = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
      const double delta = p.radius[i] + p.radius[j] - std::sqrt(dx * dx + dy * dy + dz * dz);
      if (delta > 0) e += 0.5 * k * delta * delta;
    }
    const double r = p.radius[i];
    const double walls[6] = {r - p.x[i], p.x[i] + r - s.box.lx, r - p.y[i], p.y[i] + r - s.box.ly,
                             r - p.z[i], p.z[i] + r - s.box.lz};
    for (double delta : walls)
      if (delta > 0) e += 0.5 * k * delta * delta;
  }
  return e;
}

TEST(EnergyConservation, ElasticFrictionlessGasKeepsItsEnergy) {
  // 300 spheres (solid fraction 6.7%) in a closed 0.02 x 0.15 x 0.05 m box, e = 1 and mu = 0 for
  // pairs and walls (no dashpots, no tangential forces), gravity off, velocities up to 1 m/s per
  // component, 2000 steps at t_c/20 (~2900 contacts). At any instant ~30 contacts are open and
  // hold ~4% of the energy in their springs, so the conserved quantity is E = KE + sum 1/2 k
  // delta^2. Tolerance: each elastic contact returns e within |e_out - 1| <= 2.4e-4 (p-p) and
  // 1.1e-3 (wall) at this dt (see test_contact_model), i.e. an energy error of ~2|e_out - 1| of the
  // ~1/150 of E that two particles carry; random signs over ~3000 contacts give ~3e-4. Measured:
  // 8.3e-4 for this cloud (2.5e-4 .. 8.3e-4 over four seeds; ~1e-4 at t_c/40 and ~3e-5 at t_c/80,
  // i.e. second order). Asserted: 2e-3 (an all-same-sign worst case would be ~1e-2; a dashpot or
  // friction leak at e = 1 would be O(1)).
  sim::Case setup = scene_case(1.0, 0.0);
  setup.column.height = 0.05;
  sim::derive(setup);
  const double lo[3] = {kR, kR, kR}, hi[3] = {0.02 - kR, 0.15 - kR, 0.05 - kR};
  sim::State s = make_scene(setup, random_cloud(300, lo, hi, 1.0, 0.0, 7), 0.0);
  const double e0 = sim::compute_diagnostics(s).kinetic_energy + spring_energy(s);
  double worst = 0;
  std::size_t contact_steps = 0;
  for (int n = 1; n <= 2000; ++n) {
    sim::step(s);
    contact_steps += s.contact_stats.pp_contacts + s.contact_stats.pw_contacts;
    if (n % 20 == 0) {
      const sim::Diagnostics d = sim::compute_diagnostics(s);
      worst = std::max(worst, std::fabs((d.kinetic_energy + spring_energy(s)) / e0 - 1.0));
      ASSERT_EQ(d.rotational_energy, 0.0);  // no tangential force, no torque
    }
  }
  const sim::Diagnostics d = sim::compute_diagnostics(s);
  const double drift = (d.kinetic_energy + spring_energy(s)) / e0 - 1.0;
  std::printf(
      "elastic gas: 300 particles, 2000 steps of t_c/20 (%.3f s), %zu contact-steps, %lld "
      "list builds: relative energy drift %.3e, largest excursion %.3e\n",
      s.time, contact_steps, static_cast<long long>(d.list_builds), drift, worst);
  EXPECT_GT(contact_steps, 20000u);  // the gas really collides
  EXPECT_LT(std::fabs(drift), 2e-3);
  EXPECT_LT(worst, 2e-3);
}

struct Totals {
  double p[3] = {0, 0, 0};  // linear momentum, kg m/s
  double l[3] = {0, 0, 0};  // angular momentum about the origin, orbital + spin, kg m^2/s
  double scale_p = 0;       // sum m |v|: round-off scale of p
  double scale_l = 0;       // sum m |x||v| + I |w|: round-off scale of L
};

Totals totals(const sim::Particles& q) {
  Totals t;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const double m = 1.0 / q.inv_mass[i], in = 1.0 / q.inv_inertia[i];
    const double v[3] = {q.vx[i], q.vy[i], q.vz[i]}, x[3] = {q.x[i], q.y[i], q.z[i]};
    const double w[3] = {q.wx[i], q.wy[i], q.wz[i]};
    for (int a = 0; a < 3; ++a) t.p[a] += m * v[a];
    t.l[0] += m * (x[1] * v[2] - x[2] * v[1]) + in * w[0];
    t.l[1] += m * (x[2] * v[0] - x[0] * v[2]) + in * w[1];
    t.l[2] += m * (x[0] * v[1] - x[1] * v[0]) + in * w[2];
    const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    t.scale_p += m * speed;
    t.scale_l += m * std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) * speed +
                 in * std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  }
  return t;
}

// Total torque about the origin of the forces and torques stored in the state: sum x_i x f_i + T_i.
void total_torque(const sim::Particles& q, double tau[3]) {
  tau[0] = tau[1] = tau[2] = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    tau[0] += q.y[i] * q.fz[i] - q.z[i] * q.fy[i] + q.tx[i];
    tau[1] += q.z[i] * q.fx[i] - q.x[i] * q.fz[i] + q.ty[i];
    tau[2] += q.x[i] * q.fy[i] - q.y[i] * q.fx[i] + q.tz[i];
  }
}

// The torque the pair contacts exert on the system, from the stored pair forces: with the arms
// r_i n and r_j n of docs/model.md (T_i = r_i n x F_t), a pair gives (x_i - x_j) x F + (r_i + r_j)
// n x F_t = delta n x F_t, which vanishes only for a frictionless contact.
void overlap_torque(const sim::State& s, double tau[3]) {
  const sim::Particles& q = s.particles;
  const sim::NeighborList& nl = s.neighbors;
  tau[0] = tau[1] = tau[2] = 0;
  for (std::size_t k = 0; k < nl.pairs(); ++k) {
    const std::uint32_t i = nl.owner[k], j = nl.partner[k];
    const double dx = q.x[j] - q.x[i], dy = q.y[j] - q.y[i], dz = q.z[j] - q.z[i];
    const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double delta = q.radius[i] + q.radius[j] - dist;
    if (delta <= 0) continue;
    const double n[3] = {dx / dist, dy / dist, dz / dist};
    const double fn = nl.fx[k] * n[0] + nl.fy[k] * n[1] + nl.fz[k] * n[2];
    const double ft[3] = {nl.fx[k] - fn * n[0], nl.fy[k] - fn * n[1], nl.fz[k] - fn * n[2]};
    tau[0] += delta * (n[1] * ft[2] - n[2] * ft[1]);
    tau[1] += delta * (n[2] * ft[0] - n[0] * ft[2]);
    tau[2] += delta * (n[0] * ft[1] - n[1] * ft[0]);
  }
}

// Runs `steps` steps and checks, against the state before: linear momentum to 1e-12 of sum m|v|;
// angular momentum L^{n+1} - L^n = dt/2 (tau^n + tau^{n+1}), the exact velocity-Verlet balance
// (kick, drift and kick each change x x mv + I w by exactly dt/2 of the current torque), to 1e-12
// of the L scale; tau = delta n x F_t summed over pair contacts (round-off). Returns the relative
// change of L (what the overlap arm costs).
struct Balance {
  double dl = 0;                  // |L_end - L_0|, kg m^2/s
  double spin_change = 0;         // sum I |w_end - w_0|: what friction moved, kg m^2/s
  double max_overlap = 0;         // largest delta/d seen, -
  std::size_t contact_steps = 0;  // sum over steps of the open p-p contacts
};

// Spin of each particle by id (arrays are reordered by list rebuilds).
std::vector<std::array<double, 3>> spins_by_id(const sim::Particles& q) {
  std::vector<std::array<double, 3>> w(q.size());
  for (std::size_t i = 0; i < q.size(); ++i)
    w[static_cast<std::size_t>(q.id[i])] = {q.wx[i], q.wy[i], q.wz[i]};
  return w;
}

Balance run_and_check_balance(sim::State& s, int steps, bool require_no_walls) {
  s.neighbors.record_pair_forces = true;  // for overlap_torque
  const Totals t0 = totals(s.particles);
  const auto w0 = spins_by_id(s.particles);
  double tau_prev[3];
  total_torque(s.particles, tau_prev);
  double predicted[3] = {t0.l[0], t0.l[1], t0.l[2]};
  double worst_tau = 0;
  Balance b;
  for (int n = 0; n < steps; ++n) {
    sim::step(s);
    b.contact_steps += s.contact_stats.pp_contacts;
    b.max_overlap = std::max(b.max_overlap, s.contact_stats.max_overlap);
    if (require_no_walls) {
      EXPECT_EQ(s.contact_stats.pw_contacts, 0u) << "a wall was touched at step " << n;
    }
    double tau[3], tau_pair[3];
    total_torque(s.particles, tau);
    overlap_torque(s, tau_pair);
    for (int a = 0; a < 3; ++a) {
      predicted[a] += 0.5 * s.dt * (tau_prev[a] + tau[a]);
      tau_prev[a] = tau[a];
      worst_tau = std::max(worst_tau, std::fabs(tau[a] - tau_pair[a]));
    }
  }
  const Totals t1 = totals(s.particles);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(t1.p[a], t0.p[a], 1e-12 * t0.scale_p) << "momentum component " << a;
    EXPECT_NEAR(t1.l[a], predicted[a], 1e-12 * t0.scale_l) << "angular momentum component " << a;
  }
  // The stored forces' torque about the origin is exactly the overlap torque of the pairs
  // (round-off of sum x x f, x ~ 0.1 m, f ~ 1 N).
  EXPECT_LT(worst_tau, 1e-12);
  b.dl = std::sqrt((t1.l[0] - t0.l[0]) * (t1.l[0] - t0.l[0]) +
                   (t1.l[1] - t0.l[1]) * (t1.l[1] - t0.l[1]) +
                   (t1.l[2] - t0.l[2]) * (t1.l[2] - t0.l[2]));
  const auto w1 = spins_by_id(s.particles);
  const sim::Particles& q = s.particles;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const auto& a = w0[static_cast<std::size_t>(q.id[i])];
    const auto& c = w1[static_cast<std::size_t>(q.id[i])];
    b.spin_change += std::sqrt((c[0] - a[0]) * (c[0] - a[0]) + (c[1] - a[1]) * (c[1] - a[1]) +
                               (c[2] - a[2]) * (c[2] - a[2])) /
                     q.inv_inertia[i];
  }
  return b;
}

// Two spheres, oblique frictional collision with spin, gravity off, far from the walls.
sim::State oblique_pair(double friction) {
  const sim::Case setup = scene_case(0.9, friction);
  const Ball a{.x = 0.010, .y = 0.070, .z = 0.050, .vx = 0.1, .vy = 0.5, .vz = 0.2, .wz = 80.0};
  const Ball b{
      .x = 0.0115, .y = 0.0745, .z = 0.0515, .vx = -0.1, .vy = -0.4, .vz = -0.1, .wx = -50.0};
  return make_scene(setup, {a, b}, 0.0);
}

TEST(MomentumConservation, FrictionlessPairConservesLinearAndAngularMomentum) {
  // mu = 0: only central forces, so L = sum x x m v + I w is conserved by velocity Verlet exactly
  // (up to round-off), as is p.
  sim::State s = oblique_pair(0.0);
  const Totals t0 = totals(s.particles);
  EXPECT_GT(run_and_check_balance(s, 200, true).contact_steps, 10u);
  const Totals t1 = totals(s.particles);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(t1.l[a], t0.l[a], 1e-12 * t0.scale_l);
}

TEST(MomentumConservation, FrictionalPairConservesMomentumAndAngularMomentumUpToOverlapArm) {
  // With friction p is still conserved to round-off; L changes only by the overlap torque
  // delta n x F_t (docs/model.md's arms r_i, r_j, not the distances r_i - delta/2 to the contact
  // point), checked exactly by the balance. Friction changes the spins by I dw = r n x J_t each,
  // the overlap arm L by delta n x J_t: |dL| <= (delta_max/d) sum I |dw| for one contact.
  sim::State s = oblique_pair(0.3);
  const Balance b = run_and_check_balance(s, 200, true);
  EXPECT_GT(b.contact_steps, 10u);
  std::printf(
      "frictional pair: |dL| = %.3e kg m^2/s = %.4f of the spin change sum I|dw| = %.3e "
      "(max overlap %.4f d)\n",
      b.dl, b.dl / b.spin_change, b.spin_change, b.max_overlap);
  EXPECT_GT(b.spin_change, 0.0);
  EXPECT_LE(b.dl, b.max_overlap * b.spin_change);
}

// n spheres (random_cloud, spins <= 100 rad/s) in a cube of side `cube` centred in a cubic box of
// side `box`, e = 0.9, mu = 0.3, gravity off: a cluster no wall touches while it spreads.
sim::State centred_cluster(double box, double cube, int n, double v, std::uint64_t seed) {
  sim::Case setup = scene_case(0.9, 0.3);
  setup.column.width = setup.column.depth = setup.column.height = box;
  sim::derive(setup);
  const double a = 0.5 * (box - cube), c = a + cube;
  const double lo[3] = {a, a, a}, hi[3] = {c, c, c};
  return make_scene(setup, random_cloud(n, lo, hi, v, 100.0, seed), 0.0);
}

TEST(MomentumConservation, ClusterSpanningSeveralForceBlocksConservesMomentum) {
  // 6000 spheres (solid fraction 0.20) in a 10 cm cube in the middle of a 0.3 m box: three force
  // blocks of sim::kPairBlock owners whose bands overlap (pairs reach into the next block), so a
  // particle near a block edge sums two bands. Same checks as the small cluster: momentum to
  // round-off, the velocity-Verlet angular balance, and the per-particle forces' torque against
  // the recorded per-pair forces (a contribution lost or doubled between bands fails all three).
  sim::State s = centred_cluster(0.3, 0.1, 6000, 0.3, 13);
  const sim::NeighborList& nl = s.neighbors;
  ASSERT_EQ(nl.block_reach.size(), 3u);
  ASSERT_LT(nl.block_cover[1], 1u) << "block 0's pairs should reach into block 1";
  const Balance b = run_and_check_balance(s, 400, true);
  std::printf("6000-particle cluster: 400 steps, %zu contact-steps, %lld list builds\n",
              b.contact_steps, static_cast<long long>(s.neighbors.builds));
  EXPECT_GT(b.contact_steps, 20000u);
}

TEST(MomentumConservation, IsolatedFrictionalClusterConservesMomentum) {
  // 150 spheres in a 5 cm cube in the middle of a 0.2 m box, speeds <= 0.2 m/s per component and
  // spins <= 100 rad/s, e = 0.9, mu = 0.3, gravity off; 2000 steps (75 ms) move nobody more than
  // 2.6 cm, so no wall is touched (checked every step).
  sim::State s = centred_cluster(0.2, 0.05, 150, 0.2, 11);
  const Balance b = run_and_check_balance(s, 2000, true);
  std::printf(
      "cluster: 150 particles, 2000 steps, %zu contact-steps, %lld list builds: |dL| = "
      "%.3e = %.4f of the spin change sum I|dw| (max overlap %.4f d)\n",
      b.contact_steps, static_cast<long long>(s.neighbors.builds), b.dl, b.dl / b.spin_change,
      b.max_overlap);
  EXPECT_GT(b.contact_steps, 500u);
  // Many contacts: the per-contact bound summed; spins changed by several contacts can partly
  // cancel in sum I|dw|, so this is an estimate, not a bound: asserted with a factor 2.
  EXPECT_LE(b.dl, 2.0 * b.max_overlap * b.spin_change);
}

}  // namespace
