// Hertz-Mindlin (docs/model.md section 2.7) against the impact benchmarks of Chung and Ooi
// (Granular Matter 13 (2011) 643-656) and Hertz's theory:
//   1. elastic normal impact of two identical spheres: force against time, peak force and contact
//      time against Hertz (their test 1: glass and limestone spheres of radius 10 mm);
//   2. normal impact with damping: the realised restitution against the input, over a decade of
//      impact speeds, particle-particle and particle-wall, with and without clamp_normal;
//   3. oblique impact on a wall at a constant speed over the incident angles (their alumina
//      sphere, R = 2.5 mm, 3.9 m/s, mu = 0.092): rebound and spin against the Coulomb impulse
//      where the sphere slides throughout, and against an independent integration of the law
//      where it sticks (Maw, Barber and Fawcett's regime, which the curves of Chung and Ooi show);
//   4. the contact time against Hertz over 3 decades of E.
// Hertz's head-on impact at relative speed v, reduced mass m*, radius R*, modulus E*:
//   delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5), F_max = (4/3) E* sqrt(R*) delta_max^1.5,
//   t_c = 2 delta_max / v * integral_0^1 (1 - x^2.5)^-1/2 dx = 2.9432 delta_max / v
// (the integral is 0.4 B(0.4, 0.5) = 1.47158).
#include "sim/case.h"
#include "sim/hertz.h"
#include "sim/state.h"
#include "sim/step.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "dem_scene.h"

namespace {

using fbtest::Ball;
using fbtest::index_of;
using fbtest::make_scene;

constexpr double kPi = std::numbers::pi;

struct Solid {
  double youngs_modulus, poisson, density;
};
// The materials of Chung and Ooi's tests, and the paper's particles on a modulus of the size
// fluidized-bed DEM softens to.
constexpr Solid kGlass{4.8e10, 0.20, 2800};
constexpr Solid kLimestone{2.0e10, 0.25, 2500};
constexpr Solid kAlumina{3.8e11, 0.23, 4000};
constexpr Solid kSoftBed{1.0e7, 0.30, 2700};

// A Hertz-Mindlin case for spheres of radius r; a box 0.2 m wide, deep and tall, walls of the same
// material unless wall_youngs > 0.
sim::Case hertz_case(const Solid& solid, double radius, double restitution, double friction,
                     bool clamp = false, double wall_youngs = -1) {
  sim::Case c;
  c.column.width = c.column.depth = c.column.height = 0.2;
  c.particles.count = 2;
  c.particles.diameter = 2 * radius;
  c.particles.density = solid.density;
  c.contact.model = sim::ContactModel::hertz;
  c.contact.youngs_modulus = solid.youngs_modulus;
  c.contact.poisson = solid.poisson;
  c.contact.wall_youngs_modulus = wall_youngs;
  c.contact.restitution = restitution;
  c.contact.friction = friction;
  c.contact.clamp_normal = clamp;
  c.time.fidelity = sim::Fidelity::resolved;
  c.numerics.threads = 1;
  sim::derive(c);
  return c;
}

double e_star_pp(const Solid& s) { return s.youngs_modulus / (2 * (1 - s.poisson * s.poisson)); }

struct Theory {
  double delta_max, force_max, contact_time;
};
Theory hertz_theory(double e_star, double r_star, double m_star, double v) {
  const double integral = 0.4 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  const double delta = std::pow(15 * m_star * v * v / (16 * e_star * std::sqrt(r_star)), 0.4);
  return {delta, 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(delta, 1.5),
          2 * integral * delta / v};
}

// Hertz's force against the time since first touch, undamped, by RK4 at t_c / 2e5 (independent
// of the simulator and of sim/hertz.cpp).
struct HertzCurve {
  double step = 0;
  std::vector<double> force;
  double at(double t) const {
    if (t <= 0) return 0;
    const double k = t / step;
    const auto i = static_cast<std::size_t>(k);
    if (i + 1 >= force.size()) return 0;
    return force[i] + (k - static_cast<double>(i)) * (force[i + 1] - force[i]);
  }
};
HertzCurve hertz_curve(double e_star, double r_star, double m_star, double v) {
  const double kk = 4.0 / 3.0 * e_star * std::sqrt(r_star);
  HertzCurve c;
  c.step = hertz_theory(e_star, r_star, m_star, v).contact_time / 2e5;
  const auto acc = [&](double x) { return x > 0 ? -kk * x * std::sqrt(x) / m_star : 0.0; };
  double x = 0, u = v;
  const double h = c.step;
  c.force.push_back(0);
  while (true) {
    const double k1x = u, k1u = acc(x);
    const double k2x = u + 0.5 * h * k1u, k2u = acc(x + 0.5 * h * k1x);
    const double k3x = u + 0.5 * h * k2u, k3u = acc(x + 0.5 * h * k2x);
    const double k4x = u + h * k3u, k4u = acc(x + h * k3x);
    x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    u += h / 6 * (k1u + 2 * k2u + 2 * k3u + k4u);
    if (x <= 0) break;
    c.force.push_back(kk * x * std::sqrt(x));
  }
  c.force.push_back(0);
  return c;
}

// A head-on particle-particle impact along Y at relative speed v, gravity off; the gap closes
// after `lead` steps plus `phase` of one. Records the force on the second sphere each step.
struct HeadOn {
  double restitution = 0;   // relative speed after / before
  double contact_time = 0;  // steps in contact x dt, s
  double force_max = 0;     // N
  double curve_error = 0;   // max |F - F_Hertz(t - t_touch)| / F_max over the impact
};
HeadOn head_on(const sim::Case& setup, double v, double dt, const HertzCurve* curve = nullptr,
               double phase = 0.37) {
  const double r = setup.particles.diameter / 2;
  const double c = 0.1, lead = 3.0 + phase, gap = lead * v * dt;
  const Ball a{.x = c, .y = c - r - 0.5 * gap, .z = c, .vy = 0.5 * v, .radius = r};
  const Ball b{.x = c, .y = c + r + 0.5 * gap, .z = c, .vy = -0.5 * v, .radius = r};
  sim::State s = make_scene(setup, {a, b}, 0.0, dt);
  HeadOn out;
  int in_contact = 0;
  bool touched = false;
  for (int n = 1; n < 10000000; ++n) {
    sim::step(s);
    const sim::Particles& p = s.particles;
    const std::size_t ia = index_of(p, 0), ib = index_of(p, 1);
    const bool touching = s.contact_stats.pp_contacts > 0;
    touched = touched || touching;
    in_contact += touching ? 1 : 0;
    const double f = p.fy[ib];
    out.force_max = std::max(out.force_max, f);
    if (curve != nullptr && touching)
      out.curve_error = std::max(out.curve_error, std::fabs(f - curve->at(n * dt - lead * dt)));
    const double vrel = p.vy[ib] - p.vy[ia];
    if (touched && !touching && vrel > 0) {
      out.restitution = vrel / v;
      out.contact_time = in_contact * dt;
      if (out.force_max > 0) out.curve_error /= out.force_max;
      return out;
    }
  }
  ADD_FAILURE() << "the pair never separated";
  return out;
}

// One sphere thrown at the floor, gravity off: the state once it has left the floor.
sim::Particles floor_bounce(const sim::Case& setup, const Ball& ball, double dt) {
  sim::State s = make_scene(setup, {ball}, 0.0, dt);
  bool touched = false;
  for (int n = 0; n < 10000000; ++n) {
    sim::step(s);
    const bool touching = s.contact_stats.pw_contacts > 0;
    touched = touched || touching;
    if (touched && !touching && s.particles.vz[0] > 0) return s.particles;
  }
  ADD_FAILURE() << "the sphere never left the floor";
  return s.particles;
}

// Head-on on the floor at speed v: the restitution.
double head_on_wall(const sim::Case& setup, double v, double dt, double phase = 0.37) {
  const double r = setup.particles.diameter / 2;
  const Ball b{.x = 0.1, .y = 0.1, .z = r + (3.0 + phase) * v * dt, .vz = -v, .radius = r};
  return floor_bounce(setup, b, dt).vz[0] / v;
}

// --- 1. Elastic normal impact of two identical spheres ---

TEST(HertzChungOoi, ElasticImpactOfTwoSpheresFollowsHertzForceAgainstTime) {
  // Glass and limestone spheres, R = 10 mm, 10 m/s relative, e = 1 (no dashpot), dt = t_c/2000.
  // Tolerances: Chung and Ooi's 1% on the contact time and peak force, and on the force curve
  // (max deviation / F_max). The discrete contact is on for whole steps, so the measured time is
  // t_c to within one step (0.05%); velocity Verlet's force lags by O((w dt)^2) ~ 1e-6.
  for (const Solid& solid : {kGlass, kLimestone}) {
    const double r = 0.010, v = 10.0;
    const sim::Case setup = hertz_case(solid, r, 1.0, 0.0);
    const double m = fbtest::sphere_mass(r, solid.density);
    const Theory th = hertz_theory(e_star_pp(solid), r / 2, m / 2, v);
    const HertzCurve curve = hertz_curve(e_star_pp(solid), r / 2, m / 2, v);
    const double dt = th.contact_time / 2000;
    const HeadOn o = head_on(setup, v, dt, &curve);
    std::printf(
        "elastic E = %.3g Pa: t_c %.5g s (Hertz %.5g), F_max %.5g N (Hertz %.5g), e %.6f, "
        "curve error %.2e F_max\n",
        solid.youngs_modulus, o.contact_time, th.contact_time, o.force_max, th.force_max,
        o.restitution, o.curve_error);
    EXPECT_NEAR(o.contact_time, th.contact_time, 0.01 * th.contact_time);
    EXPECT_NEAR(o.force_max, th.force_max, 0.01 * th.force_max);
    EXPECT_LT(o.curve_error, 0.01);
    EXPECT_NEAR(o.restitution, 1.0, 1e-3);
    // The derived contact time (fidelity presets' dt) is Hertz's at contact.reference_speed.
    const Theory ref = hertz_theory(e_star_pp(solid), r / 2, m / 2, 1.0);
    EXPECT_NEAR(setup.derived.contact_time_pp, ref.contact_time, 1e-4 * ref.contact_time);
    EXPECT_NEAR(setup.derived.peak_overlap_pp, ref.delta_max, 1e-4 * ref.delta_max);
  }
}

TEST(HertzChungOoi, ALinearSpringFailsTheForceCurve) {
  // The same impact on the linear law with the stiffness matched to Hertz's contact time: the
  // same t_c, but a sine force curve; the 1% curve test above must tell them apart.
  const double r = 0.010, v = 10.0;
  const double m = fbtest::sphere_mass(r, kGlass.density);
  const Theory th = hertz_theory(e_star_pp(kGlass), r / 2, m / 2, v);
  const HertzCurve curve = hertz_curve(e_star_pp(kGlass), r / 2, m / 2, v);
  sim::Case setup = hertz_case(kGlass, r, 1.0, 0.0);
  setup.contact.model = sim::ContactModel::linear;
  setup.contact.stiffness = (m / 2) * (kPi / th.contact_time) * (kPi / th.contact_time);
  sim::derive(setup);
  const HeadOn o = head_on(setup, v, th.contact_time / 2000, &curve);
  std::printf("linear at Hertz's t_c: t_c %.5g s, curve error %.3f F_max\n", o.contact_time,
              o.curve_error);
  EXPECT_NEAR(o.contact_time, th.contact_time, 0.01 * th.contact_time);
  EXPECT_GT(o.curve_error, 0.05);
}

// --- 2. Normal impact with damping ---

TEST(HertzChungOoi, RestitutionIsTheInputOverADecadeOfImpactSpeeds) {
  // The paper's particles on E = 1e7 Pa; e = 0.3-0.9; impact speeds 0.3, 1 and 3 m/s; dt = t_c(v)
  // / 200 at each speed; particle-particle and particle-wall; unclamped (the closed-form g_n) and
  // clamped (g_n solved on the dimensionless impact). Tolerance 0.01: as for the linear law
  // (tests/sim/test_contact_model.cpp), the dashpot acts on the half-step velocity and the
  // contact switches at whole steps, a first-order error ~ g_n (pi / 200) <= 0.011 at e = 0.3
  // (g_n 0.65); the measured worst case is printed. The speed independence is the point: the
  // spread over the decade must stay within 0.01 too (a dashpot not on delta^1/4 moves e by 0.1
  // over it).
  const double r = 2e-3;
  for (const bool clamp : {false, true})
    for (const double e : {0.3, 0.5, 0.7, 0.9}) {
      const sim::Case setup = hertz_case(kSoftBed, r, e, 0.3, clamp);
      double lo = 2, hi = -1, lo_w = 2, hi_w = -1;
      for (const double v : {0.3, 1.0, 3.0}) {
        const double m = fbtest::sphere_mass(r, kSoftBed.density);
        const double t_pp = sim::hertz_contact(setup.derived.hertz_e_star_pp, r / 2, m / 2,
                                               2 * setup.derived.zeta_pp, clamp, v)
                                .duration;
        const double t_pw = sim::hertz_contact(setup.derived.hertz_e_star_pw, r, m,
                                               2 * setup.derived.zeta_pw, clamp, v)
                                .duration;
        const double pp = head_on(setup, v, t_pp / 200).restitution;
        const double pw = head_on_wall(setup, v, t_pw / 200);
        lo = std::min(lo, pp);
        hi = std::max(hi, pp);
        lo_w = std::min(lo_w, pw);
        hi_w = std::max(hi_w, pw);
        EXPECT_NEAR(pp, e, 0.01) << "p-p, e " << e << ", v " << v << ", clamp " << clamp;
        EXPECT_NEAR(pw, e, 0.01) << "p-w, e " << e << ", v " << v << ", clamp " << clamp;
      }
      std::printf("e %.1f clamp %d: p-p %.4f-%.4f, p-w %.4f-%.4f over 0.3-3 m/s\n", e, clamp, lo,
                  hi, lo_w, hi_w);
      EXPECT_LT(hi - lo, 0.01);
      EXPECT_LT(hi_w - lo_w, 0.01);
    }
}

TEST(HertzDamping, ClosedFormAgreesWithTheIntegratedImpactAndClampSolvesIt) {
  for (const double e : {0.1, 0.3, 0.5, 0.7, 0.9, 0.98}) {
    const double g = sim::hertz_damping(e, false);
    EXPECT_NEAR(sim::hertz_impact(g * std::sqrt(1.5), false).restitution, e, 1e-5) << e;
    const double g_clamped = sim::hertz_damping(e, true);
    EXPECT_NEAR(sim::hertz_impact(g_clamped * std::sqrt(1.5), true).restitution, e, 1e-6) << e;
    // The clamped law needs a stronger dashpot for the same e (no pull at the end).
    EXPECT_GT(g_clamped, g) << e;
  }
  // The undamped impact: duration 2 x 1.47158 x 1.09336 = 3.21807 T, peak (5/4)^(2/5) v T.
  const sim::HertzImpact elastic = sim::hertz_impact(0, false);
  EXPECT_NEAR(elastic.restitution, 1.0, 1e-9);
  EXPECT_NEAR(elastic.peak, std::pow(1.25, 0.4), 1e-7);
  EXPECT_NEAR(
      elastic.duration,
      2 * 0.4 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9) * std::pow(1.25, 0.4), 1e-4);
}

// --- 3. Oblique impact on a wall ---

struct Rebound {
  double vt = 0;  // tangential velocity after, m/s
  double rw = 0;  // R w' in the rolling sense, m/s
  double vn = 0;  // normal velocity after (away from the wall), m/s
};

// Sphere of radius r hits the floor at speed v, incident angle theta from the normal, sliding
// along +Y, no spin; gravity off.
Rebound oblique(const sim::Case& setup, double v, double theta, double dt) {
  const double r = setup.particles.diameter / 2;
  const double vn = v * std::cos(theta), vt = v * std::sin(theta);
  const Ball b{.x = 0.1, .y = 0.05, .z = r + 3.37 * vn * dt, .vy = vt, .vz = -vn, .radius = r};
  const sim::Particles p = floor_bounce(setup, b, dt);
  return {p.vy[0], -r * p.wx[0], p.vz[0]};
}

// The law of docs/model.md section 2.7 for one sphere on a wall, written out again and integrated
// by symplectic Euler at a tiny step (dashpots on the current velocity): what the law predicts.
Rebound oblique_reference(const sim::Case& c, double v, double theta, double dt) {
  const double r = c.particles.diameter / 2, m = fbtest::sphere_mass(r, c.particles.density);
  const double mu = c.contact.wall_friction;
  const double e_star = c.derived.hertz_e_star_pw;
  const double nu = c.contact.poisson, g = c.contact.youngs_modulus / (2 * (1 + nu));
  const double nu_w = c.contact.wall_poisson >= 0 ? c.contact.wall_poisson : nu;
  const double e_w =
      c.contact.wall_youngs_modulus > 0 ? c.contact.wall_youngs_modulus : c.contact.youngs_modulus;
  const double g_w = e_w / (2 * (1 + nu_w));
  const double g_star = 1 / ((2 - nu) / g + (2 - nu_w) / g_w);
  const double ratio = 4 * g_star / e_star;
  const double g_n = sim::hertz_damping(c.contact.wall_restitution, c.contact.clamp_normal);
  const double g_t = g_n * std::sqrt(ratio);
  const bool clamp = c.contact.clamp_normal;
  const fbtest::ReferenceRebound o = fbtest::reference_floor_impact(
      r, m, v * std::cos(theta), v * std::sin(theta), mu, dt, [&](double delta, double vz) {
        const double s_n = 2 * e_star * std::sqrt(r * delta), root = std::sqrt(m * s_n);
        double fn = -(2.0 / 3.0) * s_n * delta + g_n * root * vz;  // along n = -z
        if (clamp) fn = std::min(fn, 0.0);
        return fbtest::ReferenceContact{fn, ratio * s_n, g_t * root};
      });
  return {o.vy, -r * o.wx, o.vz};
}

TEST(HertzChungOoi, ObliqueImpactOnAWallOverTheIncidentAngles) {
  // Alumina sphere on an alumina wall, R = 2.5 mm, 3.9 m/s at 5-85 degrees, mu = 0.092, e = 1 and
  // 0.5, the latter with clamp_normal: the Coulomb cap acts on |F_n|, and the unclamped dashpot's
  // pull at the end of a contact adds 6.7% to the friction impulse at e = 0.5 (measured; 0.2% at
  // e = 0.9 on the linear law), which rigid-body theory does not have. Chung and Ooi's normalised
  // angles: Psi1 = chi tan(theta) / mu and Psi2 = chi (v_t' - R w') / (mu v_n), chi = 2 (1 - nu) /
  // (2 - nu) (printed, for their figure). It slides throughout where tan(theta) >= 3.5 mu (1 + e):
  // there v_t' = v_t - mu (1 + e) v_n and R w' = 2.5 mu (1 + e) v_n, exactly (tolerance 1% of the
  // friction impulse, as for the linear law). Below, it sticks and slips (the tangential rebound of
  // Maw, Barber and Fawcett), which only the law itself predicts: the simulator at t_c/2000 against
  // oblique_reference at t_c/2e5. Each stick-slip switch is placed to a step, moving the impulse by
  // <= mu F_max dt; tolerance: three such switches, as a fraction of v_t (and 2.5x for the spin).
  const double r = 2.5e-3, v = 3.9, mu = 0.092;
  for (const double e : {1.0, 0.5}) {
    const sim::Case setup = hertz_case(kAlumina, r, e, mu, e < 1);
    const double m = fbtest::sphere_mass(r, kAlumina.density);
    const double chi = 2 * (1 - kAlumina.poisson) / (2 - kAlumina.poisson);
    int sliding = 0, sticking = 0;
    for (int deg = 5; deg <= 85; deg += 10) {
      const double theta = deg * kPi / 180, vn = v * std::cos(theta), vt = v * std::sin(theta);
      const double t_c = sim::hertz_contact(setup.derived.hertz_e_star_pw, r, m,
                                            2 * setup.derived.zeta_pw, e < 1, vn)
                             .duration;
      const Rebound o = oblique(setup, v, theta, t_c / 2000);
      const double psi1 = chi * std::tan(theta) / mu, psi2 = chi * (o.vt - o.rw) / (mu * vn);
      const double impulse = mu * (1 + e) * vn;
      if (std::tan(theta) >= 3.5 * mu * (1 + e) * 1.05) {
        ++sliding;
        std::printf("e %.1f theta %2d: Psi1 %6.3f Psi2 %6.3f, R w' %.4f (Coulomb %.4f) sliding\n",
                    e, deg, psi1, psi2, o.rw, 2.5 * impulse);
        EXPECT_NEAR(o.vt, vt - impulse, 0.01 * impulse) << deg;
        EXPECT_NEAR(o.rw, 2.5 * impulse, 0.01 * 2.5 * impulse) << deg;
      } else {
        ++sticking;
        const Rebound ref = oblique_reference(setup, v, theta, t_c / 2e5);
        const Theory th = hertz_theory(setup.derived.hertz_e_star_pw, r, m, vn);
        const double tol = 3 * mu * th.force_max * (t_c / 2000) / (m * vt);
        std::printf("e %.1f theta %2d: Psi1 %6.3f Psi2 %6.3f (reference %6.3f) stick-slip\n", e,
                    deg, psi1, psi2, chi * (ref.vt - ref.rw) / (mu * vn));
        EXPECT_NEAR(o.vt / vt, ref.vt / vt, tol) << deg;
        EXPECT_NEAR(o.rw / vt, ref.rw / vt, 2.5 * tol) << deg;
      }
      EXPECT_NEAR(o.vn / vn, e, 0.01) << deg;
    }
    EXPECT_GE(sliding, 3);
    EXPECT_GE(sticking, 2);
  }
}

// --- 4. Contact time over three decades of E ---

TEST(HertzChungOoi, ContactTimeFollowsHertzOverThreeDecadesOfYoungsModulus) {
  // Two of the paper's particles (d = 4 mm, 2700 kg/m^3, nu 0.3) at 1 m/s, e = 1, E = 1e6-1e9 Pa:
  // t_c within 1% of Hertz (t_c ~ E^-2/5: 15.8x over the range), dt = t_c/1000.
  double first = 0, last = 0;
  for (const double youngs : {1e6, 1e7, 1e8, 1e9}) {
    const Solid solid{youngs, 0.3, 2700};
    const double r = 2e-3, v = 1.0, m = fbtest::sphere_mass(r, solid.density);
    const sim::Case setup = hertz_case(solid, r, 1.0, 0.3);
    const Theory th = hertz_theory(e_star_pp(solid), r / 2, m / 2, v);
    const HeadOn o = head_on(setup, v, th.contact_time / 1000);
    std::printf("E %.0e Pa: t_c %.5g s, Hertz %.5g s (%+.3f%%)\n", youngs, o.contact_time,
                th.contact_time, 100 * (o.contact_time / th.contact_time - 1));
    EXPECT_NEAR(o.contact_time, th.contact_time, 0.01 * th.contact_time) << youngs;
    if (first == 0) first = o.contact_time;
    last = o.contact_time;
  }
  EXPECT_NEAR(first / last, std::pow(1000.0, 0.4), 0.02 * std::pow(1000.0, 0.4));
}

// --- The law's numbers in the case ---

TEST(HertzCase, TheLinearLawIsUntouchedAndHertzHasItsOwnStepLimits) {
  sim::Case linear = fbtest::scene_case();
  const sim::Case hertz = hertz_case(kSoftBed, 2e-3, 0.9, 0.3);
  EXPECT_EQ(linear.derived.k_n, linear.contact.stiffness);
  EXPECT_EQ(linear.derived.rayleigh_time, 0.0);
  // Rayleigh time of the soft bed's particles: pi r sqrt(rho/G) / (0.1631 nu + 0.8766).
  const double g = kSoftBed.youngs_modulus / 2.6;
  EXPECT_NEAR(hertz.derived.rayleigh_time,
              kPi * 2e-3 * std::sqrt(2700 / g) / (0.1631 * 0.3 + 0.8766), 1e-12);
  // The pair limit uses the peak tangent stiffness at the reference impact, S_n = 2 E* sqrt(R*
  // delta_max), with the local damping ratio g_n / 2.
  const double s_n = 2 * e_star_pp(kSoftBed) * std::sqrt(1e-3 * hertz.derived.peak_overlap_pp);
  EXPECT_NEAR(hertz.derived.k_n, s_n, 1e-9 * s_n);
  // A stiffer E gives a shorter contact and a smaller step, as E^-2/5.
  sim::Case stiff = hertz;
  stiff.contact.youngs_modulus *= 1000;
  sim::derive(stiff);
  EXPECT_NEAR(hertz.derived.dt / stiff.derived.dt, std::pow(1000.0, 0.4), 1e-6);
}

}  // namespace
