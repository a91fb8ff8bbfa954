// Gas-particle drag coefficient beta (model.md section 3): Ergun in dense regions, Wen-Yu in
// dilute ones, with the seed paper's or Gidaspow's constants, or a smooth blend.
#pragma once

#include "sim/case.h"

namespace sim {

struct DragParameters {
  DragModel model = DragModel::seed;
  double diameter = 0;   // d_p, m
  double density = 0;    // rho_g, kg/m^3
  double viscosity = 0;  // mu, Pa s
};

// beta, kg m^-3 s^-1, at void fraction eps and slip speed |v - u_p| (m/s).
//  Ergun (eps <= 0.8):  beta = mu (1-eps)/(d^2 eps) (150 (1-eps) + 1.75 Re),  Re = eps rho |slip|
//  d/mu Wen-Yu (eps > 0.8):  beta = 3/4 C_D mu (1-eps)/d^2 eps^-n Re,  C_D = 24 (1 + 0.15
//  Re^0.687)/Re
//                       (Re <= 1000) else C_inf;  seed: n = 2.7, C_inf = 0.43; Gidaspow: 2.65,
//                       0.44.
//  gidaspow_smooth: phi Wen-Yu + (1-phi) Ergun, phi = 1/2 + atan(262.5 (eps - 0.8))/pi
//                   (the blend of Huilin and Gidaspow 2003).
double drag_beta(const DragParameters& q, double eps, double slip);

// The single-sphere drag coefficient times Re (finite as Re -> 0).
double drag_cd_re(DragModel model, double re);

}  // namespace sim
