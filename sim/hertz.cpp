// The Hertz-Mindlin contact's constants (docs/model.md section 2.7); see hertz.h.
#include "sim/hertz.h"

#include "sim/angles.h"

#include <cmath>
#include <stdexcept>

namespace sim {

double effective_youngs_modulus(const Material& a, const Material& b) {
  return 1.0 / ((1 - a.poisson * a.poisson) / a.youngs_modulus +
                (1 - b.poisson * b.poisson) / b.youngs_modulus);
}

double effective_shear_modulus(const Material& a, const Material& b) {
  const double g_a = a.youngs_modulus / (2 * (1 + a.poisson));
  const double g_b = b.youngs_modulus / (2 * (1 + b.poisson));
  return 1.0 / ((2 - a.poisson) / g_a + (2 - b.poisson) / g_b);
}

namespace {

// x'' of the dimensionless impact (hertz.h): x^1.5 + a x^0.25 x' pushes the bodies apart.
double acceleration(double x, double v, double a, bool clamp) {
  if (x <= 0) return 0;
  const double q = std::sqrt(std::sqrt(x));
  const double push = x * q * q + a * q * v;
  return clamp && push < 0 ? 0 : -push;
}

// Steps of the dimensionless impact: its undamped duration is 3.2181, so 2^15 steps over it.
// Refining 4x moves the restitution by < 2e-7 and the duration by < 1e-6 (the x^0.25 dashpot is
// not smooth at contact, so the order is below RK4's 4).
constexpr double kStep = 1e-4;

}  // namespace

HertzImpact hertz_impact(double a, bool clamp) {
  if (!(a >= 0) || !std::isfinite(a)) throw std::invalid_argument("hertz_impact: a must be >= 0");
  double x = 0, v = 1, t = 0, peak = 0;
  constexpr int kMostSteps = 100000000;
  for (int n = 0; n < kMostSteps; ++n) {
    // Classical RK4 on (x, v).
    const double h = kStep;
    const double k1x = v, k1v = acceleration(x, v, a, clamp);
    const double k2x = v + 0.5 * h * k1v, k2v = acceleration(x + 0.5 * h * k1x, k2x, a, clamp);
    const double k3x = v + 0.5 * h * k2v, k3v = acceleration(x + 0.5 * h * k2x, k3x, a, clamp);
    const double k4x = v + h * k3v, k4v = acceleration(x + h * k3x, k4x, a, clamp);
    const double x_new = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double v_new = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    peak = std::max(peak, x_new);
    if (x_new <= 0 && n > 0) {
      // Separation inside this step: linear in x for the moment, the velocity there.
      const double f = x / (x - x_new);
      return {-(v + f * (v_new - v)), t + f * h, peak};
    }
    x = x_new;
    v = v_new;
    t += h;
    // Clamped and force-free while still overlapping: the bodies coast apart at v.
    if (clamp && v < 0 && acceleration(x, v, a, clamp) == 0) return {-v, t - x / v, peak};
  }
  throw std::runtime_error("hertz_impact: the bodies never separated");
}

double hertz_damping(double restitution, bool clamp) {
  if (!(restitution > 0 && restitution <= 1))
    throw std::invalid_argument("hertz_damping: restitution must be in (0, 1]");
  if (restitution == 1) return 0;
  const double l = std::log(restitution);
  if (!clamp) return 2 * std::sqrt(5.0 / 6.0) * -l / std::sqrt(l * l + kPi * kPi);
  // e(a) falls from 1 at a = 0 and the clamped law returns more than the unclamped one, so the
  // closed form's a gives e(a) > e: bracket above it, then the Illinois variant of regula falsi
  // (e(a) is smooth: 4-6 impacts where bisection took 35). a = g_n sqrt(3/2) (hertz.h).
  const auto miss = [&](double a) { return hertz_impact(a, clamp).restitution - restitution; };
  double lo = std::sqrt(1.5) * hertz_damping(restitution, false), f_lo = miss(lo);
  double hi = 1.5 * lo, f_hi = miss(hi);
  while (f_hi > 0) {
    lo = hi;
    f_lo = f_hi;
    hi *= 2;
    if (hi > 1e6) throw std::invalid_argument("hertz_damping: restitution too small");
    f_hi = miss(hi);
  }
  for (int n = 0; n < 100 && std::fabs(f_hi) > 1e-9; ++n) {
    const double a = hi - f_hi * (hi - lo) / (f_hi - f_lo);
    const double f = miss(a);
    if (f * f_hi < 0) {
      lo = hi;
      f_lo = f_hi;
    } else {
      f_lo *= 0.5;
    }
    hi = a;
    f_hi = f;
  }
  return hi / std::sqrt(1.5);
}

namespace {
double hertz_k(double e_star, double r_star) { return 4.0 / 3.0 * e_star * std::sqrt(r_star); }
}  // namespace

HertzContact hertz_contact(const HertzImpact& impact, double e_star, double r_star, double m_star,
                           double speed) {
  const double time = std::pow(m_star / hertz_k(e_star, r_star), 0.4) * std::pow(speed, -0.2);
  return {impact.duration * time, impact.peak * speed * time};
}

HertzContact hertz_contact(double e_star, double r_star, double m_star, double g_n, bool clamp,
                           double speed) {
  return hertz_contact(hertz_impact(g_n * std::sqrt(1.5), clamp), e_star, r_star, m_star, speed);
}

double hertz_force(double e_star, double r_star, double delta) {
  return hertz_k(e_star, r_star) * delta * std::sqrt(delta);
}

double hertz_static_overlap(double e_star, double r_star, double force) {
  return std::pow(force / hertz_k(e_star, r_star), 2.0 / 3.0);
}

double hertz_speed_for_overlap(double e_star, double r_star, double m_star, double delta) {
  // Energy: m* v^2 / 2 = (2/5) K delta^2.5.
  return std::sqrt(0.8 * hertz_k(e_star, r_star) * std::pow(delta, 2.5) / m_star);
}

double rayleigh_time(double radius, double density, const Material& m) {
  const double shear = m.youngs_modulus / (2 * (1 + m.poisson));
  return kPi * radius * std::sqrt(density / shear) / (0.1631 * m.poisson + 0.8766);
}

}  // namespace sim
