// Gas-particle drag coefficient beta (docs/model.md section 3): Ergun in dense regions, Wen-Yu in
// dilute ones, with the seed paper's or Gidaspow's constants, or a smooth blend.
#pragma once

#include "sim/angles.h"
#include "sim/drag_parameters.h"

#include <cmath>

namespace sim {

// beta, kg m^-3 s^-1, at void fraction eps and slip speed |v - u_p| (m/s), with
//   Re = eps rho_g |slip| d / mu.
// seed and gidaspow switch at eps = 0.8:
//   Ergun  (eps <= 0.8):  beta = mu (1 - eps) / (d^2 eps) (150 (1 - eps) + 1.75 Re)
//   Wen-Yu (eps >  0.8):  beta = 3/4 C_D Re mu (1 - eps) / d^2 eps^-n
//     C_D = 24 (1 + 0.15 Re^0.687) / Re  for Re <= 1000,  C_D = C_inf  above
//     seed:     n = 2.7,  C_inf = 0.43
//     Gidaspow: n = 2.65, C_inf = 0.44
// gidaspow_smooth blends them (Huilin and Gidaspow 2003):
//   beta = phi Wen-Yu + (1 - phi) Ergun,  phi = 1/2 + atan(262.5 (eps - 0.8)) / pi
// Inline: the coupling calls it once per particle and gas step.
inline double drag_beta(const DragParameters& q, double eps, double slip);

// The single-sphere drag coefficient times Re (finite as Re -> 0).
inline double drag_cd_re(DragModel model, double re) {
  const double c_inf = model == DragModel::seed ? 0.43 : 0.44;
  return re <= 1000.0 ? 24.0 * (1.0 + 0.15 * std::pow(re, 0.687)) : c_inf * re;
}

namespace drag_detail {

inline double ergun(const DragParameters& q, double eps, double re) {
  return q.viscosity * (1.0 - eps) / (q.diameter * q.diameter * eps) *
         (150.0 * (1.0 - eps) + 1.75 * re);
}

inline double wen_yu(const DragParameters& q, double eps, double re) {
  const double n = q.model == DragModel::seed ? 2.7 : 2.65;
  return 0.75 * drag_cd_re(q.model, re) * q.viscosity * (1.0 - eps) / (q.diameter * q.diameter) *
         std::pow(eps, -n);
}

}  // namespace drag_detail

inline double drag_beta(const DragParameters& q, double eps, double slip) {
  const double re = eps * q.density * std::fabs(slip) * q.diameter / q.viscosity;
  switch (q.model) {
    case DragModel::seed:
    case DragModel::gidaspow:
      return eps <= 0.8 ? drag_detail::ergun(q, eps, re) : drag_detail::wen_yu(q, eps, re);
    case DragModel::gidaspow_smooth: {
      const double phi = 0.5 + std::atan(262.5 * (eps - 0.8)) / kPi;
      return phi * drag_detail::wen_yu(q, eps, re) + (1.0 - phi) * drag_detail::ergun(q, eps, re);
    }
  }
  return 0.0;
}

}  // namespace sim
