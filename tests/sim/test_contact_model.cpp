// The contact law of docs/model.md section 2 against its reference values (section 6): head-on
// restitution (particle-particle and wall), the effective-mass dashpot, the clamped-force option,
// the restitution scatter at the seed time step, oblique impacts (sliding and rolling regimes), a
// sphere sliding into rolling, the resting overlap and bounce heights.
//
// Error model used for the tolerances. Velocity Verlet here evaluates the dashpot on the half-step
// velocity, and the contact switches on and off at whole steps, so the dashpot impulse of a contact
// is misplaced by up to about one step: |e_out - e| <~ (eta/m*) dt = 2 zeta omega_0 dt (first order
// in dt). The spring alone (e = 1) is integrated to second order: |e_out - 1| <~ (omega_0 dt)^2/4.
// restitution_error_bound() is the sum. At dt = t_c/20 (omega_0 dt ~ pi/20 for p-p) it is 0.017
// for e = 0.9 and 0.17 for e = 0.2; the measured worst cases over 12 contact phases (printed) are
// 0.0086 and 0.037 (p-p), 0.0063 and 0.020 (wall). The dashpot error is first order: measured
// errors shrink ~10x from t_c/20 to t_c/200 (asserted: > 4x); for e = 1 ~100x or more (> 25x).
#include "sim/case.h"
#include "sim/hertz.h"
#include "sim/particles/contact_law.h"
#include "sim/state.h"
#include "sim/step.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "dem_scene.h"

namespace {

using fbtest::Ball;
using fbtest::index_of;
using fbtest::make_scene;
using fbtest::scene_case;

constexpr double kR = 2.0e-3;  // particle radius, m (d = 4 mm)
constexpr double kRestitutions[] = {0.2, 0.3, 0.5, 0.7, 0.9, 1.0};

double damping_ratio(double e) {
  const double l = std::log(e);
  return -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
}

// See the header comment: first-order dashpot term plus second-order spring term.
double restitution_error_bound(double e, double omega0, double dt) {
  const double w = omega0 * dt;
  return 2.0 * damping_ratio(e) * w + 0.25 * w * w;
}

double mass() { return fbtest::sphere_mass(kR, 2700.0); }
double omega_pp(const sim::Case& c) { return std::sqrt(c.contact.stiffness / (0.5 * mass())); }
double omega_pw(const sim::Case& c) { return std::sqrt(c.contact.stiffness / mass()); }

// Head-on particle-particle impact at relative speed v (gravity off, middle of the box). The gap
// is (2 + phase) v dt, so the contact starts at that fraction of a step. Returns e_out from the
// velocities after separation.
double head_on_pp(const sim::Case& setup, double dt, double v, double phase, bool uniform = true) {
  const double yc = 0.075, xc = 0.01, zc = 0.05;
  const double gap = (2.0 + phase) * v * dt;
  const Ball a{.x = xc, .y = yc - kR - 0.5 * gap, .z = zc, .vy = 0.5 * v};
  const Ball b{.x = xc, .y = yc + kR + 0.5 * gap, .z = zc, .vy = -0.5 * v};
  sim::State s = make_scene(setup, {a, b}, 0.0, dt, uniform);
  bool touched = false;
  for (int n = 0; n < 1000000; ++n) {
    sim::step(s);
    const sim::Particles& p = s.particles;
    const std::size_t ia = index_of(p, 0), ib = index_of(p, 1);
    touched = touched || s.contact_stats.pp_contacts > 0;
    const double vrel = p.vy[ib] - p.vy[ia];
    if (touched && p.y[ib] - p.y[ia] > 2.0 * kR && vrel > 0) return vrel / v;
  }
  ADD_FAILURE() << "the pair never separated";
  return -1;
}

// Head-on impact on the floor at speed v, same phase convention.
double head_on_pw(const sim::Case& setup, double dt, double v, double phase) {
  const double gap = (2.0 + phase) * v * dt;
  sim::State s = make_scene(setup, {Ball{.x = 0.01, .y = 0.075, .z = kR + gap, .vz = -v}}, 0.0, dt);
  bool touched = false;
  for (int n = 0; n < 1000000; ++n) {
    sim::step(s);
    const sim::Particles& p = s.particles;
    touched = touched || s.contact_stats.pw_contacts > 0;
    if (touched && p.z[0] > kR && p.vz[0] > 0) return p.vz[0] / v;
  }
  ADD_FAILURE() << "the particle never left the floor";
  return -1;
}

struct Spread {
  double min = 1e300, max = -1e300, mean = 0, stddev = 0;
  double worst_error(double e) const { return std::max(std::fabs(min - e), std::fabs(max - e)); }
};

Spread spread_of(const std::vector<double>& v) {
  Spread s;
  double sum = 0, sum2 = 0;
  for (double x : v) {
    s.min = std::min(s.min, x);
    s.max = std::max(s.max, x);
    sum += x;
    sum2 += x * x;
  }
  const double n = static_cast<double>(v.size());
  s.mean = sum / n;
  s.stddev = std::sqrt(std::max(0.0, sum2 / n - s.mean * s.mean));
  return s;
}

// e_out over `phases` contact phases (midpoints of equal fractions of a step).
template <class F>
Spread over_phases(int phases, F&& impact) {
  std::vector<double> e;
  for (int k = 0; k < phases; ++k) e.push_back(impact((k + 0.5) / phases));
  return spread_of(e);
}

constexpr int kPhases = 12;

// --- Head-on restitution ---

// At dt = t_c/20 every e_in in 0.2..1 comes back within the error bound, for every contact phase;
// at t_c/200 the worst error is at least 4x smaller (first order: 10x expected; e = 1: second
// order, 100x expected, 25x asserted).
void check_restitution_table(bool wall) {
  std::printf("%s head-on restitution, worst |e_out - e| over %d phases (bound at t_c/20):\n",
              wall ? "particle-wall" : "particle-particle", kPhases);
  for (double e : kRestitutions) {
    const sim::Case setup = scene_case(e, 0.3);
    const double tc = setup.derived.contact_time_pp;  // resolved dt is t_c(p-p)/20 for both
    const double omega = wall ? omega_pw(setup) : omega_pp(setup);
    Spread coarse, fine;
    for (double div : {20.0, 200.0}) {
      const double dt = tc / div;
      const Spread sp = over_phases(kPhases, [&](double phase) {
        return wall ? head_on_pw(setup, dt, 1.0, phase) : head_on_pp(setup, dt, 1.0, phase);
      });
      (div == 20.0 ? coarse : fine) = sp;
    }
    const double bound = restitution_error_bound(e, omega, tc / 20.0);
    std::printf(
        "  e = %.1f: t_c/20 [%.5f, %.5f] err %.2e (bound %.2e) | t_c/200 [%.6f, %.6f] "
        "err %.2e | ratio %.1f\n",
        e, coarse.min, coarse.max, coarse.worst_error(e), bound, fine.min, fine.max,
        fine.worst_error(e), coarse.worst_error(e) / std::max(1e-300, fine.worst_error(e)));
    EXPECT_LE(coarse.worst_error(e), bound) << "e = " << e;
    EXPECT_LE(fine.worst_error(e), restitution_error_bound(e, omega, tc / 200.0)) << "e = " << e;
    const double shrink = e < 1.0 ? 4.0 : 25.0;
    EXPECT_LT(fine.worst_error(e), coarse.worst_error(e) / shrink) << "e = " << e;
  }
}

TEST(HeadOnRestitution, ParticleParticleReturnsInputRestitutionAndConverges) {
  check_restitution_table(false);
}

TEST(HeadOnRestitution, ParticleWallReturnsInputRestitutionAndConverges) {
  check_restitution_table(true);
}

// --- The damping-mass trap (docs/model.md: m instead of m* gives e = 0.861 instead of 0.9) ---

TEST(DampingMass, ParticleParticleDashpotUsesReducedMass) {
  const sim::Case setup = scene_case(0.9, 0.3);
  const sim::ContactLaw law = sim::make_contact_law(setup);
  const double m = mass(), k = setup.contact.stiffness, zeta = damping_ratio(0.9);
  // eta = c sqrt(m*): with m* = m/2 it must be 2 zeta sqrt(k m/2), and with m* = m (walls)
  // 2 zeta sqrt(k m). Pure arithmetic: round-off only.
  EXPECT_NEAR(law.c_n_pp * std::sqrt(0.5 * m), 2.0 * zeta * std::sqrt(0.5 * k * m),
              1e-12 * law.c_n_pp * std::sqrt(m));
  EXPECT_NEAR(law.c_n_pw * std::sqrt(m), 2.0 * zeta * std::sqrt(k * m),
              1e-12 * law.c_n_pw * std::sqrt(m));
  EXPECT_NEAR(setup.derived.eta_n_pp, 2.0 * zeta * std::sqrt(0.5 * k * m),
              1e-12 * setup.derived.eta_n_pp);
  EXPECT_NEAR(setup.derived.reduced_mass_pp, 0.5 * m, 1e-15 * m);
}

TEST(DampingMass, ParticleParticleRestitutionAtSmallStepIsNotTheParticleMassValue) {
  // At t_c/200 the error bound is 1.1e-3 (measured worst 0.9e-3), 35x below the 0.039 the wrong
  // mass would cost. Both the equal-mass fast path and the per-pair m* path are checked.
  const sim::Case setup = scene_case(0.9, 0.3);
  const double dt = setup.derived.contact_time_pp / 200.0;
  const double tol = restitution_error_bound(0.9, omega_pp(setup), dt);
  ASSERT_LT(tol, 0.039 / 10);
  for (bool uniform : {true, false}) {
    const Spread sp =
        over_phases(6, [&](double phase) { return head_on_pp(setup, dt, 1.0, phase, uniform); });
    EXPECT_LE(sp.worst_error(0.9), tol) << (uniform ? "uniform-mass path" : "per-pair m* path");
  }
}

// --- Clamped normal force ---

// Clamping the net normal force at zero ends the contact where k delta + eta v_n first vanishes
// (while still overlapping); from there the spheres fly free. For x = e^{-a t} sin(w t)/w
// (omega_0 = 1, a = zeta, w = sqrt(1 - zeta^2)) that is tan(w t*) = -2 a w / (1 - 2 a^2), and
// e_clamped = -x'(t*) in units of the impact speed.
double clamped_restitution(double e) {
  if (e >= 1.0) return 1.0;
  const double a = damping_ratio(e), w = std::sqrt(1.0 - a * a);
  const double t = (std::numbers::pi - std::atan2(2.0 * a * w, 1.0 - 2.0 * a * a)) / w;
  return -std::exp(-a * t) * (std::cos(w * t) - a / w * std::sin(w * t));
}

TEST(ClampedNormalForce, RaisesRestitutionToTheClampedLawValue) {
  std::printf("clamped normal force, particle-particle, mean e_out over %d phases:\n", kPhases);
  for (double e : kRestitutions) {
    sim::Case plain = scene_case(e, 0.3);
    sim::Case clamped = plain;
    clamped.contact.clamp_normal = true;
    sim::derive(clamped);
    const double tc = plain.derived.contact_time_pp;
    const double e_clamp = clamped_restitution(e);
    for (double div : {20.0, 200.0}) {
      const double dt = tc / div;
      std::vector<double> ep, ec;
      for (int k = 0; k < kPhases; ++k) {
        const double phase = (k + 0.5) / kPhases;
        ep.push_back(head_on_pp(plain, dt, 1.0, phase));
        ec.push_back(head_on_pp(clamped, dt, 1.0, phase));
        // Same trajectory until the force would turn attractive, then less braking: never lower
        // (1e-12: the two runs share every operation up to that point).
        EXPECT_GE(ec.back(), ep.back() - 1e-12) << "e = " << e << ", phase " << phase;
      }
      const Spread sp = spread_of(ep), sc = spread_of(ec);
      std::printf(
          "  e = %.1f t_c/%3.0f: unclamped %.5f clamped %.5f (analytic clamped %.5f, "
          "change %+.2f%%)\n",
          e, div, sp.mean, sc.mean, e_clamp, 100.0 * (sc.mean / sp.mean - 1.0));
      // The clamped contact has the same first-order switching error, plus its end at t* is
      // placed to within a step: the same bound applies.
      EXPECT_LE(sc.worst_error(e_clamp), restitution_error_bound(e, omega_pp(plain), dt))
          << "e = " << e << ", dt = t_c/" << div;
    }
    // The option is a small correction only for elastic contacts: within 1% at the default
    // e = 0.9 (analytic +0.22%), but +62% at e = 0.2.
    if (e >= 0.9) {
      EXPECT_LT(e_clamp / e - 1.0, 0.01);
    }
    ::testing::Test::RecordProperty("clamped_e_" + std::to_string(std::lround(e * 10)),
                                    std::to_string(e_clamp));
  }
}

// --- Seed time step: restitution scatter ---

// dt = 2e-4 s resolves a p-p contact in t_c/dt = 3.7 steps, so e_out depends on where in a step
// the contact begins (docs/model.md: 0.80 .. 1.03, mean 0.91 over 20 phases). 64 phases.
void check_seed_scatter(bool wall) {
  const sim::Case setup = scene_case(0.9, 0.3, sim::Fidelity::paper);
  ASSERT_DOUBLE_EQ(setup.derived.dt, 2.0e-4);
  const Spread sp = over_phases(64, [&](double phase) {
    return wall ? head_on_pw(setup, setup.derived.dt, 1.0, phase)
                : head_on_pp(setup, setup.derived.dt, 1.0, phase);
  });
  std::printf(
      "seed dt 2e-4 s, %s, 64 phases, head-on 1 m/s, e = 0.9: e_out min %.4f max %.4f "
      "mean %.4f std %.4f\n",
      wall ? "particle-wall" : "particle-particle", sp.min, sp.max, sp.mean, sp.stddev);
  EXPECT_GT(sp.max - sp.min, 0.05);  // a real scatter, not a resolved contact
  EXPECT_GT(sp.mean, 0.85);
  EXPECT_LT(sp.mean, 0.97);
  EXPECT_GT(sp.min, 0.7);
  EXPECT_LT(sp.max, 1.1);
}

TEST(SeedTimeStep, ParticleParticleRestitutionScattersWithContactPhase) {
  check_seed_scatter(false);
}

TEST(SeedTimeStep, ParticleWallRestitutionScattersWithContactPhase) { check_seed_scatter(true); }

// --- Oblique impact on the floor (no spin, gravity off) ---

struct Oblique {
  double vt_out = 0;  // tangential velocity after, m/s
  double rw_out = 0;  // R w' in the rolling sense (= vt_out when rolling), m/s
  double e = 0;       // normal restitution
};

// Normal speed vn towards the floor, tangential vt along +Y. Rolling along +Y on the floor
// (normal -Z) means w_x = -v_y / R, so R w' is reported as -R w_x.
Oblique oblique_impact(const sim::Case& setup, double dt, double vn, double vt) {
  const Ball b{.x = 0.01, .y = 0.03, .z = kR + 2.37 * vn * dt, .vy = vt, .vz = -vn};
  sim::State s = make_scene(setup, {b}, 0.0, dt);
  bool touched = false;
  for (int n = 0; n < 1000000; ++n) {
    sim::step(s);
    const sim::Particles& p = s.particles;
    touched = touched || s.contact_stats.pw_contacts > 0;
    if (touched && p.z[0] > kR && p.vz[0] > 0) return {p.vy[0], -kR * p.wx[0], p.vz[0] / vn};
  }
  ADD_FAILURE() << "the particle never left the floor";
  return {};
}

// Independent integration of docs/model.md's law for one sphere on a wall (symplectic Euler,
// dashpots on the current velocity, tiny step): the reference for what the law itself predicts.
Oblique reference_oblique(const sim::Case& c, double vn, double vt, double dt) {
  const double m = mass(), k = c.contact.stiffness;
  const double kt = 2.0 * (1.0 - c.contact.poisson) / (2.0 - c.contact.poisson) * k;
  const double zeta = damping_ratio(c.contact.wall_restitution);
  const double eta_n = 2.0 * zeta * std::sqrt(m * k), eta_t = 2.0 * zeta * std::sqrt(m * kt);
  const fbtest::ReferenceRebound o = fbtest::reference_floor_impact(
      kR, m, vn, vt, c.contact.wall_friction, dt, [&](double delta, double vz) {
        return fbtest::ReferenceContact{-k * delta + eta_n * vz, kt, eta_t};
      });
  return {o.vy, -kR * o.wx, o.vz / vn};
}

constexpr double kMu = 0.3, kE = 0.9;
double psi_threshold() { return 3.5 * (1.0 + kE); }

TEST(ObliqueWallImpact, SlidingRegimeFollowsCoulombImpulse) {
  // psi = 4x the threshold: slides throughout. v_t' = v_t - mu(1+e) v_n, R w' = 2.5 mu(1+e) v_n.
  // Tolerance 1% of the friction impulse mu(1+e) v_n: the realised e at t_c/20 is within 0.3%
  // of 1+e (head-on table), and the Coulomb cap acts on |F_n|, whose impulse exceeds that of F_n
  // by 0.21% at e = 0.9 (the attractive end of the unclamped dashpot).
  const sim::Case setup = scene_case(kE, kMu);
  const double vn = 1.0, vt = 4.0 * psi_threshold() * kMu * vn;
  const Oblique o = oblique_impact(setup, setup.derived.dt, vn, vt);
  const double impulse = kMu * (1.0 + kE) * vn;
  std::printf(
      "oblique, sliding (psi = %.2f): vt' %.5f (expect %.5f), R w' %.5f (expect %.5f), e "
      "%.4f\n",
      vt / (kMu * vn), o.vt_out, vt - impulse, o.rw_out, 2.5 * impulse, o.e);
  EXPECT_NEAR(o.vt_out, vt - impulse, 0.01 * impulse);
  EXPECT_NEAR(o.rw_out, 2.5 * impulse, 0.01 * 2.5 * impulse);
}

TEST(ObliqueWallImpact, RollingRegimeConservesAngularMomentumAboutTheContact) {
  // Friction acts at the contact point, so m v_t R + I w (rolling sense) is unchanged:
  // v_t' + (2/5) R w' = v_t. The kicks give the velocity and the spin the same F_t with the arm R,
  // so this holds to round-off; with rolling it is what fixes 5/7.
  const sim::Case setup = scene_case(kE, kMu);
  for (double f : {0.1, 0.3, 0.6}) {
    const double vn = 1.0, vt = f * psi_threshold() * kMu * vn;
    const Oblique o = oblique_impact(setup, setup.derived.dt, vn, vt);
    EXPECT_NEAR(o.vt_out + 0.4 * o.rw_out, vt, 1e-12 * vt) << "psi/psi_c = " << f;
  }
}

TEST(ObliqueWallImpact, RollingRegimeMatchesIndependentIntegrationOfTheLaw) {
  // The simulator at t_c/2000 against reference_oblique at t_c(p-w)/20000. The stick/slip
  // switches (about three) are each placed to within a step, moving the tangential impulse by at
  // most mu F_n,max dt = (omega dt / psi) m v_t each; R w' carries 2.5x that. Tolerance: three
  // same-signed switches.
  const sim::Case setup = scene_case(kE, kMu);
  const double dt = setup.derived.contact_time_pp / 2000.0;
  const double dt_ref = setup.derived.contact_time_pw / 20000.0;
  for (double f : {0.1, 0.3, 0.6}) {
    const double vn = 1.0, vt = f * psi_threshold() * kMu * vn, psi = vt / (kMu * vn);
    const Oblique o = oblique_impact(setup, dt, vn, vt);
    const Oblique ref = reference_oblique(setup, vn, vt, dt_ref);
    const double tol = 3.0 * omega_pw(setup) * dt / psi;
    std::printf("oblique psi/psi_c = %.1f: sim vt'/vt %.4f Rw'/vt %.4f | reference %.4f %.4f\n", f,
                o.vt_out / vt, o.rw_out / vt, ref.vt_out / vt, ref.rw_out / vt);
    EXPECT_NEAR(o.vt_out / vt, ref.vt_out / vt, tol) << "psi/psi_c = " << f;
    EXPECT_NEAR(o.rw_out / vt, ref.rw_out / vt, 2.5 * tol) << "psi/psi_c = " << f;
  }
}

TEST(ObliqueWallImpact, RollingRegimeLeavesNearFiveSeventhsWithinTangentialRebound) {
  // psi = 0.3x the threshold. Rigid-body theory: leaves rolling, v_t' = R w' = 5/7 v_t. With the
  // tangential spring the contact-point slip u = v_t - R w at exit is not zero but reverses (an
  // elastic tangential rebound, the k_t spring oscillating at 1.7 omega_n against a contact that
  // lasts one half period of omega_n, with light damping). With angular momentum about the contact
  // conserved, v_t' = 5/7 v_t + u_out/3.5 and R w' = 5/7 v_t - 5/7 u_out. The independent
  // integration of the law gives |u_out| <= 0.39 v_t for every psi below the threshold (-0.26 at
  // 0.3x), so the tolerances are 0.4/3.5 = 0.114 v_t and 0.4*5/7 = 0.286 v_t. NOTE: docs/model.md
  // section 6 says it "leaves rolling with v_t' = R w' = 5/7 v_t"; the specified law does not (at
  // 0.3x: v_t'/v_t = 0.64, R w'/v_t = 0.90, matching the independent integration above). That is
  // the tangential rebound of a linear spring (Maw, Barber and Fawcett 1976), not a defect.
  const sim::Case setup = scene_case(kE, kMu);
  const double vn = 1.0, vt = 0.3 * psi_threshold() * kMu * vn;
  const Oblique o = oblique_impact(setup, setup.derived.dt, vn, vt);
  std::printf(
      "oblique, rolling regime (psi/psi_c = 0.3): vt'/vt %.4f R w'/vt %.4f (5/7 = %.4f), "
      "exit slip u_out/u_in %+.3f\n",
      o.vt_out / vt, o.rw_out / vt, 5.0 / 7.0, (o.vt_out - o.rw_out) / vt);
  EXPECT_NEAR(o.vt_out / vt, 5.0 / 7.0, 0.4 / 3.5);
  EXPECT_NEAR(o.rw_out / vt, 5.0 / 7.0, 0.4 * 5.0 / 7.0);
  // Not sliding throughout: the tangential impulse is below the Coulomb limit (1.0021: |F_n|).
  EXPECT_LT(vt - o.vt_out, 0.9 * kMu * (1.0 + kE) * 1.0021 * vn);
}

// --- A sphere sliding on the floor ---

TEST(SlidingOnFloor, EndsRollingAtFiveSeventhsAfterTwoV0OverSevenMuG) {
  // Gravity on, resting at its equilibrium overlap m g/k_n, v0 = 0.5 m/s along +Y, no spin.
  // Friction mu m g decelerates v at mu g and spins up R w at 2.5 mu g: the slip closes at 3.5 mu g
  // and rolling starts at t = 2 v0/(7 mu g) with v = 5/7 v0.
  const sim::Case setup = scene_case(kE, kMu);
  const double m = mass(), g = sim::kGravity, dt = setup.derived.dt;
  const double v0 = 0.5;
  sim::State s = make_scene(
      setup, {Ball{.x = 0.01, .y = 0.02, .z = kR - m * g / setup.contact.stiffness, .vy = v0}}, g);
  const double t_roll = 2.0 * v0 / (7.0 * kMu * g);
  double t_stop = -1;
  const auto steps = static_cast<int>(2.0 * t_roll / dt);
  for (int n = 0; n < steps; ++n) {
    sim::step(s);
    const sim::Particles& p = s.particles;
    const double fn = p.fz[0] + m * g;  // contact normal force (total minus gravity)
    // Sliding while the friction force sits at the Coulomb cap mu F_n.
    if (t_stop < 0 && std::fabs(p.fy[0]) < 0.99 * kMu * fn) t_stop = s.time;
  }
  const sim::Particles& p = s.particles;
  std::printf(
      "sliding on floor: slip stops at %.6f s (expect %.6f s, %+.2f steps), v at 2 t_roll "
      "%.7f (expect %.7f), R w %.7f\n",
      t_stop, t_roll, (t_stop - t_roll) / dt, p.vy[0], 5.0 / 7.0 * v0, -kR * p.wx[0]);
  // The stop is seen at the first whole step after it, and the dashpot lags by half a step: 3
  // steps (0.23% of t_roll).
  EXPECT_NEAR(t_stop, t_roll, 3.0 * dt);
  // After sticking the tangential spring rings with velocity amplitude mu g/omega_t = 0.6 mm/s
  // (0.16% of 5/7 v0), damped at 300/s, i.e. gone by 2 t_roll; tolerance 0.2%.
  EXPECT_NEAR(p.vy[0], 5.0 / 7.0 * v0, 0.002 * 5.0 / 7.0 * v0);
  EXPECT_NEAR(-kR * p.wx[0], 5.0 / 7.0 * v0, 0.002 * 5.0 / 7.0 * v0);
}

// --- The front and back walls' own friction (contact.front_back_friction) ---

// A sphere pressed against the front wall (X = 0) by a steady force m g (no gravity) and sliding
// along +Y at v0: the same sliding-to-rolling history as on the floor, with the front wall's
// friction. Returns the time the slip stops (-1: never) and v_y after 2 t_roll of the mu given.
struct FrontWallSlide {
  double t_stop = -1, vy = 0;
};
FrontWallSlide slide_on_front_wall(const sim::Case& setup, double t_end) {
  const double m = mass(), g = sim::kGravity, dt = setup.derived.dt;
  sim::State s = make_scene(
      setup, {Ball{.x = kR - m * g / setup.contact.stiffness, .y = 0.05, .z = 0.05, .vy = 0.5}},
      0.0);
  sim::Particles& p = s.particles;
  p.ext_fx.assign(1, -m * g);
  p.ext_fy.assign(1, 0.0);
  p.ext_fz.assign(1, 0.0);
  FrontWallSlide out;
  const double mu = setup.contact.front_back_friction;
  for (int n = 0, steps = static_cast<int>(t_end / dt); n < steps; ++n) {
    sim::step(s);
    const double fn = p.fx[0] + m * g;  // the wall's normal force (total minus the push)
    if (out.t_stop < 0 && std::fabs(p.fy[0]) < 0.99 * mu * fn) out.t_stop = s.time;
  }
  out.vy = p.vy[0];
  return out;
}

TEST(FrontBackFriction, TheThinDirectionsWallsSlideWithTheirOwnFriction) {
  // mu = 0.1 on the front and back walls, 0.3 (contact.friction) everywhere else. On the front
  // wall the slip stops at 2 v0 / (7 mu a) and the sphere rolls on at 5/7 v0 (tolerances as on the
  // floor above); with the floor's 0.3 it would stop 3x sooner. At 0 it never stops and keeps v0.
  sim::Case setup = scene_case(kE, kMu);
  setup.column.width = 0.6;  // 0.15 m of travel at v0 over 2 t_roll, clear of the side walls
  setup.contact.front_back_friction = 0.1;
  sim::derive(setup);
  const double v0 = 0.5, g = sim::kGravity, dt = setup.derived.dt;
  const double t_roll = 2.0 * v0 / (7.0 * 0.1 * g);
  const FrontWallSlide slow = slide_on_front_wall(setup, 2.0 * t_roll);
  EXPECT_NEAR(slow.t_stop, t_roll, 3.0 * dt);
  EXPECT_NEAR(slow.vy, 5.0 / 7.0 * v0, 0.002 * 5.0 / 7.0 * v0);
  setup.contact.front_back_friction = 0.0;
  const FrontWallSlide free = slide_on_front_wall(setup, 2.0 * t_roll);
  EXPECT_LT(free.t_stop, 0);
  EXPECT_NEAR(free.vy, v0, 1e-12);
}

TEST(FrontBackFriction, DefaultsToTheWallsFrictionAndLeavesTheFloorsAlone) {
  // Unset (< 0) it resolves to contact.wall_friction; set to 0 the floor keeps wall_friction:
  // a sphere sliding on the floor stops slipping at 2 v0 / (7 mu_wall g) either way.
  sim::Case setup;
  setup.contact.wall_friction = 0.2;
  sim::derive(setup);
  EXPECT_EQ(setup.contact.front_back_friction, 0.2);
  setup = scene_case(kE, kMu);
  setup.contact.front_back_friction = 0.0;
  sim::derive(setup);
  const double m = mass(), g = sim::kGravity, dt = setup.derived.dt, v0 = 0.5;
  sim::State s = make_scene(
      setup, {Ball{.x = 0.01, .y = 0.02, .z = kR - m * g / setup.contact.stiffness, .vy = v0}}, g);
  const double t_roll = 2.0 * v0 / (7.0 * kMu * g);
  double t_stop = -1;
  for (int n = 0, steps = static_cast<int>(2.0 * t_roll / dt); n < steps; ++n) {
    sim::step(s);
    const double fn = s.particles.fz[0] + m * g;
    if (t_stop < 0 && std::fabs(s.particles.fy[0]) < 0.99 * kMu * fn) t_stop = s.time;
  }
  EXPECT_NEAR(t_stop, t_roll, 3.0 * dt);
}

// --- Rolling resistance (contact.rolling_friction) ---

// The overlap of a sphere resting on the floor under its weight w: w / k_n, or Hertz's
// (w / K)^(2/3).
double resting_overlap(const sim::Case& setup, double w) {
  return setup.contact.model == sim::ContactModel::hertz
             ? sim::hertz_static_overlap(setup.derived.hertz_e_star_pw, kR, w)
             : w / setup.contact.stiffness;
}

// Rolling without slip at v0 (R w = v0), the torque mu_r R m g against the spin dissipates
// mu_r m g v; the kinetic energy 7/10 m v^2 falls to 0 over s = 7 v0^2 / (10 mu_r g), at
// constant deceleration 5/7 mu_r g (t = 7 v0 / (5 mu_r g)). The floor's friction keeps the
// sphere rolling (it needs 2/7 mu_r m g, far below mu m g). Tolerance 1%: the normal force is
// m g to within the resting spring's ringing, damped out in 0.05 s; the step's quantisation of
// the stop is 1e-4 of t. Without rolling resistance (mu_r = 0) the sphere keeps 0.99 v0.
void expect_rolling_stop(bool hertz) {
  for (double mu_r : {0.2, 0.0}) {
    sim::Case setup = scene_case(kE, kMu);
    setup.column.width = 0.6;
    setup.contact.rolling_friction = mu_r;
    if (hertz) {
      setup.contact.model = sim::ContactModel::hertz;
      setup.contact.youngs_modulus = 2.4e6;
    }
    sim::derive(setup);
    const double m = mass(), g = sim::kGravity, dt = setup.derived.dt, v0 = 0.5;
    sim::State s = make_scene(setup,
                              {Ball{.x = 0.01,
                                    .y = 0.02,
                                    .z = kR - resting_overlap(setup, m * g),
                                    .vy = v0,
                                    .wx = -v0 / kR}},
                              g);
    const double t_stop = 7.0 * v0 / (5.0 * 0.2 * g), s_stop = 7.0 * v0 * v0 / (10.0 * 0.2 * g);
    double stopped_at = -1;
    for (int n = 0, steps = static_cast<int>(1.2 * t_stop / dt); n < steps; ++n) {
      sim::step(s);
      if (stopped_at < 0 && s.particles.vy[0] < 1e-3 * v0) stopped_at = s.time;
    }
    const sim::Particles& p = s.particles;
    std::printf(
        "rolling (%s), mu_r %.1f: stops at %.4f s after %.4f m (expect %.4f s, %.4f m), v %.2e\n",
        hertz ? "hertz" : "linear", mu_r, stopped_at, p.y[0] - 0.02, t_stop, s_stop, p.vy[0]);
    if (mu_r > 0) {
      EXPECT_NEAR(stopped_at, t_stop, 0.01 * t_stop);
      EXPECT_NEAR(p.y[0] - 0.02, s_stop, 0.01 * s_stop);
      EXPECT_NEAR(p.vy[0], 0.0, 1e-4 * v0);       // at rest, not rolling back
      EXPECT_NEAR(p.wx[0], 0.0, 1e-4 * v0 / kR);  // and not spinning
    } else {
      EXPECT_LT(stopped_at, 0);
      EXPECT_GT(p.vy[0], 0.99 * v0);
    }
  }
}

TEST(RollingResistance, ASphereRollingOnTheFloorStopsAfterSevenV0SquaredOverTenMuRG) {
  expect_rolling_stop(false);
}

// The torque's cap is mu_r R* F_n with the elastic normal force, the weight at rest, on either law:
// the same stop on Hertz-Mindlin (E = 2.4e6 Pa, the linear law's t_c).
TEST(RollingResistance, TheSameStopOnHertzMindlin) { expect_rolling_stop(true); }

TEST(RollingResistance, TwoSpheresRollingOnEachOtherStopTogether) {
  // Two spheres pressed together by F = m g (no gravity), spinning at +w0 and -w0 about an axis
  // across the normal: they roll on each other without slip (r w_i + r w_j = 0). The torque
  // mu_r R* F (R* = r/2) on each against w_i - w_j stops both at t = I w0 / (mu_r R* F), I = 2/5
  // m r^2. Tolerance 1% plus a step, as on the floor; both stop at once and neither turns back.
  sim::Case setup = scene_case(kE, kMu);
  setup.contact.rolling_friction = 0.1;
  sim::derive(setup);
  const double m = mass(), f = m * sim::kGravity, dt = setup.derived.dt, w0 = 100.0;
  const double gap = 2 * kR - f / setup.contact.stiffness;
  sim::State s = make_scene(setup,
                            {Ball{.x = 0.006, .y = 0.05, .z = 0.05, .wy = w0},
                             Ball{.x = 0.006 + gap, .y = 0.05, .z = 0.05, .wy = -w0}},
                            0.0);
  sim::Particles& p = s.particles;
  p.ext_fx = {f, -f};
  p.ext_fy = {0.0, 0.0};
  p.ext_fz = {0.0, 0.0};
  const double inertia = 0.4 * m * kR * kR, t_stop = inertia * w0 / (0.1 * 0.5 * kR * f);
  double stopped_at = -1;
  for (int n = 0, steps = static_cast<int>(1.3 * t_stop / dt); n < steps; ++n) {
    sim::step(s);
    if (stopped_at < 0 && std::fabs(p.wy[0]) < 1e-3 * w0) stopped_at = s.time;
  }
  std::printf("two spheres rolling: stop at %.5f s (expect %.5f), w %.2e %.2e\n", stopped_at,
              t_stop, p.wy[0], p.wy[1]);
  EXPECT_NEAR(stopped_at, t_stop, 0.01 * t_stop + dt);
  EXPECT_NEAR(p.wy[0], 0.0, 1e-4 * w0);
  EXPECT_NEAR(p.wy[1], 0.0, 1e-4 * w0);
}

// --- Resting overlap and bounce heights ---

TEST(RestingOnFloor, OverlapIsWeightOverStiffness) {
  // Released touching the floor at rest: oscillates about m g/k_n with amplitude m g/k_n, damped
  // at zeta omega = 100/s; after 0.15 s the residue is e^-15 = 3e-7 of it. The static balance
  // k delta = m g is exact in the scheme. Tolerance 1e-5 relative.
  const sim::Case setup = scene_case(kE, kMu);
  const double m = mass(), g = sim::kGravity;
  sim::State s = make_scene(setup, {Ball{.x = 0.01, .y = 0.075, .z = kR}}, g);
  const auto steps = static_cast<int>(0.15 / setup.derived.dt);
  for (int n = 0; n < steps; ++n) sim::step(s);
  const double overlap = kR - s.particles.z[0], expect = m * g / setup.contact.stiffness;
  std::printf("resting overlap %.6e m (m g/k_n = %.6e m)\n", overlap, expect);
  EXPECT_NEAR(overlap, expect, 1e-5 * expect);
}

TEST(Bouncing, HeightsFallAsRestitutionSquaredPerBounce) {
  // Dropped from h0 = 0.05 m (gap under the sphere). Free flight under constant gravity is exact in
  // velocity Verlet; the contact (max overlap v/omega = 0.33 mm, 0.7% of h0, and the apex is read
  // above the contact end z = R) returns e up to restitution_error_bound at the impact speed:
  // h_n/h0 = prod e_k^2, relative tolerance 2 n bound/e. The gravity shift of the contact
  // equilibrium (m g/k = 1.1 um against a 0.33 mm overlap) is negligible.
  const sim::Case setup = scene_case(kE, kMu);
  const double g = sim::kGravity, dt = setup.derived.dt, h0 = 0.05;
  sim::State s = make_scene(setup, {Ball{.x = 0.01, .y = 0.075, .z = kR + h0}}, g);
  const double bound = restitution_error_bound(kE, omega_pw(setup), dt);
  std::vector<double> heights;
  double z_max = 0;
  bool rising = false;
  for (int n = 0; n < static_cast<int>(1.0 / dt) && heights.size() < 4; ++n) {
    sim::step(s);
    const double z = s.particles.z[0], vz = s.particles.vz[0];
    if (vz > 0) {
      rising = true;
      z_max = z;
    } else if (rising) {  // apex passed
      rising = false;
      heights.push_back(z_max - kR);
    }
  }
  ASSERT_EQ(heights.size(), 4u);
  for (std::size_t k = 0; k < heights.size(); ++k) {
    const int nb = static_cast<int>(k) + 1;
    const double expect = std::pow(kE, 2 * nb) * h0;
    std::printf("bounce %d: h = %.6f m, e^(2n) h0 = %.6f m, ratio %.5f\n", nb, heights[k], expect,
                heights[k] / expect);
    EXPECT_NEAR(heights[k] / expect, 1.0, 2.0 * nb * bound / kE) << "bounce " << nb;
  }
}

}  // namespace
