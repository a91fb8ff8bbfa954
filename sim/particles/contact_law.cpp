// The contact law's constants from a case (docs/model.md section 2): stiffnesses, the dashpots that
// give the restitution coefficients, friction. The force arithmetic is inline in contact_law.h.
#include "sim/particles/contact_law.h"

#include "sim/angles.h"
#include "sim/case.h"
#include "sim/hertz.h"

#include <cmath>

namespace sim {

namespace {
// Damping ratio of a linear spring-dashpot that returns restitution e (exact for the unclamped
// law).
double damping_ratio(double e) {
  const double l = std::log(e);
  return -l / std::sqrt(kPi * kPi + l * l);
}
// Hertz-Mindlin's constants (hertz.h). k_t / S_n is 4 G*/E* (Mindlin), or
// contact.tangential_ratio; the tangential dashpot has the normal one's coefficient on k_t
// (mindlin) or equals it (normal), as the linear law's.
void fill_hertz(ContactLaw& law, const ContactConfig& c) {
  law.hertz = true;
  const Material particle{c.youngs_modulus, c.poisson};
  const Material wall{c.wall_youngs_modulus > 0 ? c.wall_youngs_modulus : c.youngs_modulus,
                      c.wall_poisson >= 0 ? c.wall_poisson : c.poisson};
  const double e_pp = effective_youngs_modulus(particle, particle);
  const double e_pw = effective_youngs_modulus(particle, wall);
  law.a_pp = 2 * e_pp;
  law.a_pw = 2 * e_pw;
  law.r_t_pp = c.tangential_ratio > 0 ? c.tangential_ratio
                                      : 4 * effective_shear_modulus(particle, particle) / e_pp;
  law.r_t_pw = c.tangential_ratio > 0 ? c.tangential_ratio
                                      : 4 * effective_shear_modulus(particle, wall) / e_pw;
  law.g_n_pp = hertz_damping(c.restitution, c.clamp_normal);
  const double restitution_pw = c.wall_restitution > 0 ? c.wall_restitution : c.restitution;
  law.g_n_pw =
      restitution_pw == c.restitution ? law.g_n_pp : hertz_damping(restitution_pw, c.clamp_normal);
  const bool mindlin = c.tangential_damping == TangentialDamping::mindlin;
  law.g_t_pp = mindlin ? law.g_n_pp * std::sqrt(law.r_t_pp) : law.g_n_pp;
  law.g_t_pw = mindlin ? law.g_n_pw * std::sqrt(law.r_t_pw) : law.g_n_pw;
}

}  // namespace

ContactLaw make_contact_law(const Case& setup) {
  const ContactConfig& c = setup.contact;
  ContactLaw law;
  law.k_n = c.stiffness;
  law.k_t = tangential_stiffness(c);
  const double zeta_pp = damping_ratio(c.restitution);
  const double zeta_pw = damping_ratio(c.wall_restitution > 0 ? c.wall_restitution : c.restitution);
  law.c_n_pp = 2.0 * zeta_pp * std::sqrt(law.k_n);
  law.c_n_pw = 2.0 * zeta_pw * std::sqrt(law.k_n);
  if (c.tangential_damping == TangentialDamping::mindlin) {
    law.c_t_pp = 2.0 * zeta_pp * std::sqrt(law.k_t);
    law.c_t_pw = 2.0 * zeta_pw * std::sqrt(law.k_t);
  } else {
    law.c_t_pp = law.c_n_pp;
    law.c_t_pw = law.c_n_pw;
  }
  law.mu_pp = c.friction;
  law.mu_pw = c.wall_friction >= 0 ? c.wall_friction : c.friction;
  law.mu_fb = c.front_back_friction >= 0 ? c.front_back_friction : law.mu_pw;
  law.mu_r = c.rolling_friction;
  law.clamp_normal = c.clamp_normal;
  if (c.model == ContactModel::hertz) fill_hertz(law, c);
  return law;
}

}  // namespace sim
