// The u_mf correlations (docs/model.md section 6): Ergun and Wen-Yu for a bed material. Below
// both the case (derive() quotes them) and the analysis (the experiments set them beside the
// measured u_mf). Functions throw std::invalid_argument naming the problem.
#pragma once

namespace sim {

struct BedMaterial {
  double particle_diameter = 0;  // d_p, m
  double particle_density = 0;   // rho_p, kg/m^3
  double gas_density = 0;        // rho_g, kg/m^3
  double gas_viscosity = 0;      // mu, Pa s
};

// Ergun's pressure drop equal to the buoyant bed weight at minimum fluidization (docs/model.md
// section 6, the u_mf values quoted there; the drag law of section 3):
//   (rho_p - rho_g) g_eff (1-eps) = 150 mu (1-eps)^2 U / (eps^3 d^2) + 1.75 rho_g (1-eps) U^2 /
//   (eps^3 d),
// the positive root U. g_eff is g0 for the vertical bed, g0 cos(theta) for "Ergun with g
// cos(theta)". Needs d, rho_g > 0, mu >= 0, 0 < eps_mf < 1, rho_p > rho_g, g_eff > 0.
double ergun_umf(const BedMaterial& material, double eps_mf, double g_eff);

// Ergun's pressure gradient through a fixed bed of void fraction eps at superficial velocity u:
//   dP/L = 150 mu (1-eps)^2 u / (eps^3 d^2) + 1.75 rho_g (1-eps) u^2 / (eps^3 d), Pa/m;
// ergun_velocity is its inverse (the u >= 0 that gives gradient >= 0). Needs d, rho_g > 0,
// mu >= 0, 0 < eps < 1, u >= 0 (gradient >= 0).
double ergun_gradient(const BedMaterial& material, double eps, double u);
double ergun_velocity(const BedMaterial& material, double eps, double gradient);

// Wen and Yu (1966): Re_mf = sqrt(C1^2 + C2 Ar) - C1 with C1 = 33.7, C2 = 0.0408,
// Ar = rho_g (rho_p - rho_g) g_eff d^3 / mu^2, u_mf = Re_mf mu / (rho_g d) (docs/model.md section
// 6: 1.77 m/s for the defaults). Needs d, rho_g, mu, g_eff > 0, rho_p > rho_g.
double wen_yu_umf(const BedMaterial& material, double g_eff);

}  // namespace sim
