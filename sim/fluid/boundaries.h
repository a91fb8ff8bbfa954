// Boundary values of the gas (docs/model.md section 3, boundary conditions):
//  - inlet (z = 0): a fixed superficial velocity per face, U_j = U plus the jets open over it, so
//    the interstitial w = U_j/eps' on the inlet faces; the pressure there is extrapolated
//    linearly from the two lowest rows;
//  - outlet (z = H): P = 0 half a cell above the top row's centres, zero-gradient convection;
//  - walls (y = 0, W): no flow through them, v = 0 (free slip for w).
// The terms these put in the momentum predictor and the pressure equation stay in those sums
// (momentum.cpp, pressure_projection.cpp); here are the values set on the boundary faces.
#pragma once

#include "sim/fluid/gas_state.h"

namespace sim {

// The inlet stage: gas.inlet[j] = U + the sum over the jets open at time t (s since the gas went
// on: start <= t < start + duration, or from start on with duration 0) of the jet's velocity
// times the fraction of face j it covers. A jet's flux is split exactly between the faces it
// overlaps, so the flux through the distributor is (U W + sum v_jet width_jet) D.
void set_inlet_flux(GasState& gas, double inlet_velocity, const std::vector<InletJet>& jets,
                    double t);

// Whether a jet is open at time t (s since the gas went on).
bool jet_open(const InletJet& jet, double t);

// First gas step: eps_old = eps and the inlet flow everywhere, w = U_j/eps at every z-face of
// column j (the outlet face takes the top cell's eps).
void start_from_inlet_flow(GasState& gas);

// v = 0 on the wall faces.
void apply_wall_velocity(GasState& gas);

// w = U_j/eps' on the inlet faces.
void apply_inlet_velocity(GasState& gas);

// The pressure gradient at the inlet faces (against the pressure extrapolated to z = 0) and at the
// outlet faces (against P = 0 half a cell up), into gas.work.gpz; the mean extrapolated inlet
// pressure (the pressure drop over the column, the outlet being at 0) into
// gas.stats.pressure_drop.
void boundary_pressure_gradient(GasState& gas);

// The same for the 3-D gas (gas.g3; boundaries_3d.cpp): the inlet per column (i, j), a jet over
// [x_center - x_width/2, x_center + x_width/2] through the depth (the whole depth when x_width is
// 0), split exactly between the faces it overlaps.
void set_inlet_flux_3d(GasState& gas, double inlet_velocity, const std::vector<InletJet>& jets,
                       double t);
void start_from_inlet_flow_3d(GasState& gas);
// u = 0 on the X walls, v = 0 on the Y walls, w = U_ij/eps' on the inlet faces.
void apply_boundary_velocity_3d(GasState& gas);
void boundary_pressure_gradient_3d(GasState& gas);

}  // namespace sim
