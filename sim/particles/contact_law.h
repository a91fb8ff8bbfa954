// ContactLaw: the linear spring-dashpot law with Coulomb-capped tangential spring (model.md section
// 2), reduced to the constants the force kernel needs. Built once from a Case; no global state.
#pragma once

namespace sim {

struct Case;

struct ContactLaw {
  double k_n = 0;  // normal stiffness, N/m
  double k_t = 0;  // tangential stiffness, N/m
  // Dashpots are eta = c * sqrt(m*), c = 2 zeta sqrt(k); sqrt(m*) is per pair (polydisperse-ready).
  double c_n_pp = 0, c_t_pp = 0;  // particle-particle, sqrt(N s / m... ) i.e. N s m^-1 kg^-1/2
  double c_n_pw = 0, c_t_pw = 0;  // particle-wall (m* = m)
  double mu_pp = 0, mu_pw = 0;    // sliding friction coefficients, -
  bool clamp_normal = false;      // no attractive normal force
};

ContactLaw make_contact_law(const Case& setup);

}  // namespace sim
