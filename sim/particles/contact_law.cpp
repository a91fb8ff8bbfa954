// The contact law's constants from a case (docs/model.md section 2): stiffnesses, the dashpots that
// give the restitution coefficients, friction. The force arithmetic is inline in contact_law.h.
#include "sim/particles/contact_law.h"

#include "sim/angles.h"
#include "sim/case.h"

#include <cmath>

namespace sim {

namespace {
// Damping ratio of a linear spring-dashpot that returns restitution e (exact for the unclamped
// law).
double damping_ratio(double e) {
  const double l = std::log(e);
  return -l / std::sqrt(kPi * kPi + l * l);
}
// Hertz-Mindlin's constants (sim/case.h: hertz_constants); the tangential dashpot has the normal
// one's coefficient on k_t (mindlin) or equals it (normal), as the linear law's.
void fill_hertz(ContactLaw& law, const ContactConfig& c) {
  const HertzConstants h = hertz_constants(c);
  law.hertz = true;
  law.a_pp = 2 * h.e_star_pp;
  law.a_pw = 2 * h.e_star_pw;
  law.r_t_pp = h.r_t_pp;
  law.r_t_pw = h.r_t_pw;
  law.g_n_pp = h.g_n_pp;
  law.g_n_pw = h.g_n_pw;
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
