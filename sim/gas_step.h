// The gas step: one named call per stage (gas_step.cpp), each stage in the file named for it. The
// scheme and the coupling are described with the state, sim/fluid/gas_state.h.
#pragma once

#include "sim/case.h"
#include "sim/fluid/gas_state.h"

namespace sim {

GasState make_gas(const Case& setup);

// One gas step of length dt with the inlet faces' superficial velocities in gas.inlet (set by
// set_inlet_flux, fluid/boundaries.h), in stages (gas.cpp):
//   void fraction and particle stencils        coupling/void_fraction.h
//   drag coefficients, spread to the faces     coupling/interphase_force.h
//   momentum predictor                         fluid/momentum.h
//   pressure equation, solve, correction       fluid/pressure_projection.h
//   wall and inlet faces                       fluid/boundaries.h
//   force on each particle (drag + pressure gradient) into p.ext_fx/fy/fz, applied by the DEM
//   until the next gas step                    coupling/interphase_force.h
//   diagnostics (gas.stats)
void gas_step(GasState& gas, Particles& p, double dt, int threads);

// The same with a uniform inlet at superficial velocity U (no jets).
void gas_step(GasState& gas, Particles& p, double dt, double inlet_velocity, int threads);

}  // namespace sim
