// The derived numbers of the contact law (docs/model.md sections 2 and 2.7), see contact_numbers.h;
// and sim::hertz_constants (sim/case.h), which the contact law shares.
#include "sim/case/contact_numbers.h"

#include "sim/angles.h"
#include "sim/fidelity.h"
#include "sim/hertz.h"

#include <algorithm>
#include <cmath>

namespace sim::casefile {
namespace {

// Model.md section 2: the damping ratio that gives restitution e for a linear spring-dashpot.
double damping_ratio(double restitution) {
  const double log_e = std::log(restitution);
  return -log_e / std::sqrt(kPi * kPi + log_e * log_e);
}

// Duration of a linear spring-dashpot contact, t_c = pi / sqrt(k/m - (eta/2m)^2).
double contact_time(double stiffness, double mass, double eta) {
  const double damped = stiffness / mass - (eta / (2 * mass)) * (eta / (2 * mass));
  return kPi / std::sqrt(damped);
}

// Contacts of a particle in a packed bed, for the packed-bed stability limit.
constexpr double kPackedNeighbours = 6.0;

// Largest stable step of velocity Verlet on a damped oscillator: 2 (sqrt(1 + zeta^2) - zeta) /
// omega_n.
double stability_limit(double zeta, double omega_n) {
  return 2 * (std::sqrt(1 + zeta * zeta) - zeta) / omega_n;
}

// The stiffnesses the limits use: of one pair's impact (p-p, p-w) and of a particle in a packed
// bed (p-p, with kPackedNeighbours of them); the tangential one (p-p).
struct Stiffness {
  double pair_pp = 0, pair_pw = 0, packed = 0;  // normal (tangent) stiffness, N/m
  double k_t = 0;                               // N/m
};

Stiffness linear_numbers(const ContactConfig& contact, Derived& d) {
  const double k_n = contact.stiffness;
  d.zeta_pp = damping_ratio(contact.restitution);
  d.zeta_pw = damping_ratio(contact.wall_restitution);
  d.eta_n_pp = 2 * d.zeta_pp * std::sqrt(d.reduced_mass_pp * k_n);
  d.eta_n_pw = 2 * d.zeta_pw * std::sqrt(d.particle_mass * k_n);
  d.contact_time_pp = contact_time(k_n, d.reduced_mass_pp, d.eta_n_pp);
  d.contact_time_pw = contact_time(k_n, d.particle_mass, d.eta_n_pw);
  return {k_n, k_n, k_n, tangential_stiffness(contact)};
}

// Hertz-Mindlin (hertz.h). A head-on impact at contact.reference_speed gives the contact times
// (the presets' dt) and the packed bed's stiffness: the tangent stiffness S_n = 2 E* sqrt(R*
// delta_max) at its peak overlap (a settled bed's contacts overlap far less; press_hertz_bed
// raises it where the gas presses the bed on the lid). One pair's limit takes an impact at the
// larger of that speed and the largest gas velocity (d.gas_cfl_velocity, filled before): a plug
// the gas lifts strikes at up to U, and S_n grows as v^(2/5). The local damping ratio eta_n / (2
// sqrt(m* S_n)) = g_n / 2 at every overlap. An E not given (0) leaves every number 0: validation
// refuses the case.
Stiffness hertz_numbers(const Case& setup, Derived& d) {
  const ContactConfig& c = setup.contact;
  if (!(c.youngs_modulus > 0) || !(c.reference_speed > 0)) return {};
  const double radius = setup.particles.diameter / 2;
  const HertzConstants h = hertz_constants(c);
  d.hertz_e_star_pp = h.e_star_pp;
  d.hertz_e_star_pw = h.e_star_pw;
  d.zeta_pp = h.g_n_pp / 2;
  d.zeta_pw = h.g_n_pw / 2;
  // The dimensionless impacts, one per dashpot, scaled to each speed and body below.
  const HertzImpact impact_pp = hertz_impact(h.g_n_pp * std::sqrt(1.5), c.clamp_normal);
  const HertzImpact impact_pw =
      h.g_n_pw == h.g_n_pp ? impact_pp : hertz_impact(h.g_n_pw * std::sqrt(1.5), c.clamp_normal);
  const auto pp_at = [&](double v) {
    return hertz_contact(impact_pp, h.e_star_pp, radius / 2, d.reduced_mass_pp, v);
  };
  const auto pw_at = [&](double v) {
    return hertz_contact(impact_pw, h.e_star_pw, radius, d.particle_mass, v);
  };
  const double v = c.reference_speed;
  const HertzContact pp = pp_at(v);
  d.contact_time_pp = pp.duration;
  d.contact_time_pw = pw_at(v).duration;
  d.peak_overlap_pp = pp.peak;
  d.stability_speed = std::max(v, d.gas_cfl_velocity);
  Stiffness s;
  s.packed = 2 * h.e_star_pp * std::sqrt(radius / 2 * pp.peak);
  s.pair_pp = 2 * h.e_star_pp * std::sqrt(radius / 2 * pp_at(d.stability_speed).peak);
  s.pair_pw = 2 * h.e_star_pw * std::sqrt(radius * pw_at(d.stability_speed).peak);
  s.k_t = h.r_t_pp * s.packed;
  d.eta_n_pp = h.g_n_pp * std::sqrt(d.reduced_mass_pp * s.packed);
  d.eta_n_pw = h.g_n_pw * std::sqrt(d.particle_mass * s.pair_pw);
  d.rayleigh_time =
      rayleigh_time(radius, setup.particles.density, Material{c.youngs_modulus, c.poisson});
  return s;
}

// The packed bed's limit at normal stiffness k (N/m).
double packed_limit(const Derived& d, double k) {
  return stability_limit(d.zeta_pp, std::sqrt(kPackedNeighbours * k / d.particle_mass));
}

}  // namespace

void derive_contact(const Case& setup, Derived& d) {
  const ContactConfig& contact = setup.contact;
  const bool hertz = contact.model == ContactModel::hertz;
  const double diameter = setup.particles.diameter;
  const double radius = diameter / 2;
  d.particle_volume = kPi * diameter * diameter * diameter / 6;
  d.particle_mass = setup.particles.density * d.particle_volume;
  d.moment_of_inertia = 0.4 * d.particle_mass * radius * radius;
  d.reduced_mass_pp = d.particle_mass / 2;
  d.hertz_e_star_pp = d.hertz_e_star_pw = d.peak_overlap_pp = d.rayleigh_time = 0;
  d.stability_speed = d.pressed_stiffness = 0;
  const Stiffness s = hertz ? hertz_numbers(setup, d) : linear_numbers(contact, d);
  const double k_n = s.packed;
  d.k_n = k_n;
  d.k_t = s.k_t;
  d.tsuji_dt = 2 * kPi * std::sqrt(d.particle_mass / k_n) / 10;
  // The rotational mode (docs/model.md section 2): Z tangential springs k_t at the contact radius
  // r turn a sphere of inertia I = 0.4 m r^2 back with omega^2 = Z k_t r^2 / I; damped like the
  // tangential dashpot of the pair.
  const double omega_rot = std::sqrt(kPackedNeighbours * d.k_t / (0.4 * d.particle_mass));
  const FidelityPreset& preset = fidelity_preset(setup.time.fidelity);
  d.dt = setup.time.fidelity == Fidelity::custom ? setup.time.dt
                                                 : preset_dt(preset, d.contact_time_pp, omega_rot);
  d.gas_every = setup.time.gas_every > 0 ? setup.time.gas_every : preset.gas_every;
  // One pair (docs/model.md section 2) and, stricter, a particle pressed by kPackedNeighbours
  // neighbours in a packed bed (omega^2 = Z k_n / m): at the pair limit a settled bed blows up
  // (measured at dt 2e-4 s: k_n 2500 N/m and up blow up, 1200 N/m settles; Z = 6 puts the limit at
  // 1410 N/m for the defaults).
  d.stability_limit_pair =
      std::min(stability_limit(d.zeta_pp, std::sqrt(s.pair_pp / d.reduced_mass_pp)),
               stability_limit(d.zeta_pw, std::sqrt(s.pair_pw / d.particle_mass)));
  d.stability_limit = std::min(d.stability_limit_pair, packed_limit(d, k_n));
  d.steps_per_contact = d.dt > 0 ? d.contact_time_pp / d.dt : 0;
  d.rotational_omega_dt = omega_rot * d.dt;
  const double zeta_t = contact.tangential_damping == TangentialDamping::mindlin ? d.zeta_pp : 0;
  d.rotational_limit = stability_limit(zeta_t, omega_rot);
  // A head-on wall strike that overlaps by kBlowUpOverlap d (undamped).
  d.impact_velocity =
      hertz ? (d.hertz_e_star_pw > 0
                   ? hertz_speed_for_overlap(d.hertz_e_star_pw, radius, d.particle_mass,
                                             kBlowUpOverlap * diameter)
                   : 0)
            : kBlowUpOverlap * diameter * std::sqrt(k_n / d.particle_mass);
}

void press_hertz_bed(Derived& d, double diameter, double force) {
  if (!(d.hertz_e_star_pp > 0) || !(force > 0)) return;
  const double r_star = diameter / 4;
  const double delta = hertz_static_overlap(d.hertz_e_star_pp, r_star, force);
  d.pressed_stiffness = 2 * d.hertz_e_star_pp * std::sqrt(r_star * delta);
  if (d.pressed_stiffness > d.k_n)
    d.stability_limit = std::min(d.stability_limit, packed_limit(d, d.pressed_stiffness));
}

}  // namespace sim::casefile

namespace sim {

HertzConstants hertz_constants(const ContactConfig& c) {
  const Material particle{c.youngs_modulus, c.poisson};
  const Material wall{c.wall_youngs_modulus > 0 ? c.wall_youngs_modulus : c.youngs_modulus,
                      c.wall_poisson >= 0 ? c.wall_poisson : c.poisson};
  HertzConstants h;
  h.e_star_pp = effective_youngs_modulus(particle, particle);
  h.e_star_pw = effective_youngs_modulus(particle, wall);
  h.r_t_pp = c.tangential_ratio > 0 ? c.tangential_ratio
                                    : 4 * effective_shear_modulus(particle, particle) / h.e_star_pp;
  h.r_t_pw = c.tangential_ratio > 0 ? c.tangential_ratio
                                    : 4 * effective_shear_modulus(particle, wall) / h.e_star_pw;
  h.g_n_pp = hertz_damping(c.restitution, c.clamp_normal);
  const double restitution_pw = c.wall_restitution > 0 ? c.wall_restitution : c.restitution;
  h.g_n_pw =
      restitution_pw == c.restitution ? h.g_n_pp : hertz_damping(restitution_pw, c.clamp_normal);
  return h;
}

}  // namespace sim
