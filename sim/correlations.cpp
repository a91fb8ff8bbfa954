// The u_mf correlations; see correlations.h.
#include "sim/correlations.h"

#include "sim/checks.h"

#include <cmath>
#include <string>

namespace sim {
namespace {

using checks::number;
using checks::require;
using checks::require_positive;

constexpr double kWenYuC1 = 33.7, kWenYuC2 = 0.0408;  // Wen and Yu (1966), docs/model.md section 6

// Ergun's equation divided by (1 - eps), dP/L / (1 - eps) = a u^2 + b u, after the checks every
// Ergun function makes (`eps_name` names eps in their messages).
struct ErgunTerms {
  double a = 0, b = 0;
};
ErgunTerms ergun_terms(const BedMaterial& m, double eps, const char* eps_name) {
  require_positive(m.particle_diameter, "particle_diameter");
  require_positive(m.gas_density, "gas_density");
  require(m.gas_viscosity >= 0 && std::isfinite(m.gas_viscosity),
          "gas_viscosity: must be >= 0 and finite (got " + number(m.gas_viscosity) + ")");
  require(eps > 0 && eps < 1,
          std::string(eps_name) + ": must be in (0, 1) (got " + number(eps) + ")");
  const double d = m.particle_diameter, eps3 = eps * eps * eps;
  return {1.75 * m.gas_density / (eps3 * d), 150 * m.gas_viscosity * (1 - eps) / (eps3 * d * d)};
}

// The u >= 0 with a u^2 + b u = c (c >= 0), without cancelling.
double positive_root(const ErgunTerms& t, double c) {
  return 2 * c / (t.b + std::sqrt(t.b * t.b + 4 * t.a * c));
}

}  // namespace

double ergun_gradient(const BedMaterial& m, double eps, double u) {
  const ErgunTerms t = ergun_terms(m, eps, "eps");
  require(u >= 0 && std::isfinite(u), "u: must be >= 0 and finite (got " + number(u) + ")");
  return (1 - eps) * (t.a * u + t.b) * u;
}

double ergun_velocity(const BedMaterial& m, double eps, double gradient) {
  const ErgunTerms t = ergun_terms(m, eps, "eps");
  require(gradient >= 0 && std::isfinite(gradient),
          "gradient: must be >= 0 and finite (got " + number(gradient) + ")");
  return positive_root(t, gradient / (1 - eps));
}

double ergun_umf(const BedMaterial& m, double eps_mf, double g_eff) {
  const ErgunTerms t = ergun_terms(m, eps_mf, "eps_mf");
  require(m.particle_density > m.gas_density && std::isfinite(m.particle_density),
          "particle_density: must exceed gas_density (got " + number(m.particle_density) + ")");
  require_positive(g_eff, "g_eff");
  // The buoyant weight (rho_p - rho_g) g_eff (1 - eps) carried, divided by (1 - eps).
  return positive_root(t, (m.particle_density - m.gas_density) * g_eff);
}

double wen_yu_umf(const BedMaterial& m, double g_eff) {
  require_positive(m.particle_diameter, "particle_diameter");
  require_positive(m.gas_density, "gas_density");
  require_positive(m.gas_viscosity, "gas_viscosity");
  require(m.particle_density > m.gas_density && std::isfinite(m.particle_density),
          "particle_density: must exceed gas_density (got " + number(m.particle_density) + ")");
  require_positive(g_eff, "g_eff");
  const double d = m.particle_diameter, mu = m.gas_viscosity;
  const double archimedes =
      m.gas_density * (m.particle_density - m.gas_density) * g_eff * d * d * d / (mu * mu);
  const double re_mf = std::sqrt(kWenYuC1 * kWenYuC1 + kWenYuC2 * archimedes) - kWenYuC1;
  return re_mf * mu / (m.gas_density * d);
}

}  // namespace sim
