// The gas step: one named call per stage (gas_step.cpp), each stage in the file named for it. The
// scheme and the coupling are described with the state, sim/fluid/gas_state.h.
#pragma once

#include "sim/case.h"
#include "sim/coupling/interphase_force.h"
#include "sim/fluid/gas_state.h"

namespace sim {

// The depth-averaged gas for gas.cells = [ny, nz], the 3-D gas (gas_step_3d.cpp) for [nx, ny, nz]
// with nx > 1, or when three_d is asked for (tests: the 3-D scheme at nx = 1 against the
// depth-averaged one).
GasState make_gas(const Case& setup, bool three_d = false);

// The 3-D grid and fields of gas (its 2-D grid set) with nx cells through the depth.
void make_gas_3d(GasState& gas, int nx, double depth);

// The 3-D gas's slice of cells through the depth that holds x (m from the back wall, clamped into
// the column), or -1 (the depth average) for x < 0.
int view_slice_at(const GasState& gas, double x);

// The 2-D fields show the slice at x (view_slice_at) from now on, refilled at once: what
// output.slice_x does from the start, chosen while the bed runs (the UI's View panel). A view
// only: the 3-D fields and the next steps are the same bits. False (nothing done) for a gas with
// one cell through the depth.
bool set_view_slice(GasState& gas, double x);

// One step of the 3-D gas: the stages of gas_step on gas.g3, then its depth averages into the 2-D
// fields. gas_step calls it when gas.three_d.
void gas_step_3d(GasState& gas, Particles& p, double dt, int threads);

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

// gas_step of the depth-averaged gas in its three parts, for a solve beside the DEM (step_many):
// the coupling in (void fraction, stencils, c_p into p.scratch, the faces' drag terms), the solve
// (the gas alone, on one thread: it reads no particle), and the coupling out into the slots (the
// particles as they were at the coupling in; interphase_force.h). The three in a row are gas_step.
void couple_particles_to_gas(GasState& gas, Particles& p, int threads);
void solve_gas(GasState& gas, double dt);
void couple_gas_to_particles(GasState& gas, const ParticleForceSlots& slots, double dt,
                             int threads);

// The same with a uniform inlet at superficial velocity U (no jets).
void gas_step(GasState& gas, Particles& p, double dt, double inlet_velocity, int threads);

}  // namespace sim
