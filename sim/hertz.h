// The Hertz-Mindlin contact's constants (docs/model.md section 2.7): effective moduli of two
// materials, the dashpot coefficient that gives an exact, speed-independent restitution, and the
// duration and peak overlap of a head-on impact. The force arithmetic is in contact_law.h.
//
// The law. With s = sqrt(R* delta), S_n = 2 E* s the normal tangent stiffness:
//   F_n = -(2/3) S_n delta - g_n sqrt(m* S_n) v_n,         (Hertz, Tsuji's delta^1/4 dashpot)
//   F_t = -k_t xi - g_t sqrt(m* S_n) v_t, k_t = r_t S_n,    (Mindlin's k_t = 8 G* s for r_t =
//   4G*/E*)
// capped at mu |F_n|. Tsuji, Tanaka and Ishida (Powder Technol. 71 (1992) 239) showed that the
// delta^1/4 dashpot gives a restitution that depends on g_n alone. Without clamp_normal that
// relation is g_n = 2 sqrt(5/6) |ln e| / sqrt(ln^2 e + pi^2), the form of LIGGGHTS 3.8.0's hertz
// model (integrating the impact agrees to 1e-6 over e = 0.1-0.98). With clamp_normal (no pull at
// the end of a contact) that g_n gives too high an e (0.55 for 0.5, 0.25 for 0.1), so hertz_damping
// integrates the dimensionless impact and solves for g_n.
#pragma once

namespace sim {

struct Material {
  double youngs_modulus = 0;  // E, Pa
  double poisson = 0;         // nu, -
};

// 1/E* = (1 - nu_1^2)/E_1 + (1 - nu_2^2)/E_2, Pa.
double effective_youngs_modulus(const Material& a, const Material& b);
// 1/G* = (2 - nu_1)/G_1 + (2 - nu_2)/G_2 with G = E / (2 (1 + nu)), Pa.
double effective_shear_modulus(const Material& a, const Material& b);

// The dimensionless head-on impact m* x'' = -K x^1.5 - a sqrt(m* K) x^0.25 x' (K = (4/3) E*
// sqrt(R*)), scaled by the impact speed v and T = (m*/K)^(2/5) v^(-1/5): its restitution, its
// duration in T and its largest overlap in v T. `clamp`: no attractive force (the contact then
// coasts apart at zero force).
struct HertzImpact {
  double restitution = 0;  // -
  double duration = 0;     // t_c / T, -
  double peak = 0;         // delta_max / (v T), -
};
HertzImpact hertz_impact(double a, bool clamp);

// The dashpot coefficient g_n of the law above that gives restitution e (0 < e <= 1; 0 for e = 1):
// the closed form without clamp, else solved on hertz_impact to |e(g_n) - e| < 1e-6.
double hertz_damping(double restitution, bool clamp);

// A head-on impact at relative speed v of two bodies of reduced mass m* (kg) and reduced radius R*
// (m) with effective modulus E* (Pa) and dashpot g_n: its duration (s) and largest overlap (m).
// The dimensionless impact depends on g_n alone: one hertz_impact scales to every speed and
// material.
struct HertzContact {
  double duration = 0;  // s
  double peak = 0;      // m
};
HertzContact hertz_contact(const HertzImpact& impact, double e_star, double r_star, double m_star,
                           double speed);
HertzContact hertz_contact(double e_star, double r_star, double m_star, double g_n, bool clamp,
                           double speed);

// The elastic force at overlap delta (m): K delta^1.5, K = (4/3) E* sqrt(R*), N.
double hertz_force(double e_star, double r_star, double delta);

// The static overlap under a force F (N): delta = (F / K)^(2/3), m.
double hertz_static_overlap(double e_star, double r_star, double force);

// The impact speed at which the undamped overlap reaches delta (m): v^2 = (16/15) E* sqrt(R*)
// delta^2.5 / m*, m/s.
double hertz_speed_for_overlap(double e_star, double r_star, double m_star, double delta);

// Rayleigh wave's transit time across a sphere, T_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766),
// s: the usual step bound of Hertz DEM codes (a fraction 0.1-0.3 of it).
double rayleigh_time(double radius, double density, const Material& m);

}  // namespace sim
