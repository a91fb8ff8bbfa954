// Gas step, stage 1 (docs/model.md section 3, void fraction): the particles' volume deposited on
// the cells, the void fraction eps = 1 - solid / V_cell (floored), and each particle's place on the
// grid: its bilinear stencils, and the void fraction and slip speed it sees there.
#pragma once

#include "sim/fluid/gas_state.h"

namespace sim {

// eps_old <- eps (once started), then the solid volume per cell and eps at the particles' current
// positions. Sets gas.stats.floor_cells, floor_events, eps_mean, eps_min.
void update_void_fraction(GasState& gas, const Particles& p, int threads);

// eps = 1 - solid / V_cell per cell, floored at gas.eps_floor; the floor's count and the eps
// statistics into gas.stats (both gases).
void void_fraction_from_solid(GasState& gas, const std::vector<double>& solid, double cell_volume,
                              std::vector<double>& eps);

// Only the void fraction (solid volume per cell and eps), e.g. for tests and output.
void deposit_solid_volume(GasState& gas, const Particles& p);

// Per particle: the stencils (gas.stencil), and the interpolated void fraction and slip speed
// |u - u_p| against the current (old) gas velocity (gas.work.eps_p, slip_p).
void particle_stencils(GasState& gas, const Particles& p, int threads);

// The same for the 3-D gas (gas.g3; void_fraction_3d.cpp): the sphere-slab fractions in X as well,
// the trilinear stencils (gas.g3.stencil), and eps_p and the slip in gas.work.
void update_void_fraction_3d(GasState& gas, const Particles& p, int threads);
void particle_stencils_3d(GasState& gas, const Particles& p, int threads);

}  // namespace sim
