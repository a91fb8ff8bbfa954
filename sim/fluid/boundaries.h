// Boundary values of the gas (docs/model.md section 3, boundary conditions):
//  - inlet (z = 0): a fixed superficial velocity U, so the interstitial w = U/eps' on the inlet
//    faces; the pressure there is extrapolated linearly from the two lowest rows;
//  - outlet (z = H): P = 0 half a cell above the top row's centres, zero-gradient convection;
//  - walls (y = 0, W): no flow through them, v = 0 (free slip for w).
// The terms these put in the momentum predictor and the pressure equation stay in those sums
// (momentum.cpp, pressure_projection.cpp); here are the values set on the boundary faces.
#pragma once

#include "sim/fluid/gas_state.h"

namespace sim {

// First gas step: eps_old = eps and the inlet flow everywhere, w = U/eps at every z-face (the
// outlet face takes the top cell's eps).
void start_from_inlet_flow(GasState& gas, double inlet_velocity);

// v = 0 on the wall faces.
void apply_wall_velocity(GasState& gas);

// w = U/eps' on the inlet faces.
void apply_inlet_velocity(GasState& gas, double inlet_velocity);

// The pressure gradient at the inlet faces (against the pressure extrapolated to z = 0) and at the
// outlet faces (against P = 0 half a cell up), into gas.work.gpz; the mean extrapolated inlet
// pressure (the pressure drop over the column, the outlet being at 0) into
// gas.stats.pressure_drop.
void boundary_pressure_gradient(GasState& gas);

}  // namespace sim
