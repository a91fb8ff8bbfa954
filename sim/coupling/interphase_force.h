// The interphase momentum exchange (docs/model.md section 3, drag and coupling), both directions:
//  - on the gas: the drag coefficients c_p = V_p beta_p / (1 - eps_p) of the particles, spread to
//    the faces with the particles' interpolation weights as kv = sum w c_p / V and
//    mv = sum w c_p u_p / V (the momentum predictor treats the drag implicitly with them);
//  - on the particles: the drag c_p (u - u_p) at the new gas velocity plus the pressure-gradient
//    force -V_p grad P, both interpolated with the same weights, into p.ext_fx/fy/fz.
// With the same weights both ways, the drag on the gas is exactly minus the drag on the particles.
#pragma once

#include "sim/fluid/gas_state.h"

#include <cstddef>

namespace sim {

// c_p = V_p beta(eps_p, slip_p) / (1 - eps_p) per particle, into p.scratch (eps_p and slip_p from
// particle_stencils).
void drag_coefficients(GasState& gas, Particles& p, int threads);

// c_p and c_p u_p to the faces (gas.kv, mv, kw, mw), summed per block band in block order.
void drag_to_faces(GasState& gas, const Particles& p, int threads);

// Pressure gradient at the interior faces (gas.work.gpy, gpz); the wall faces stay 0, the inlet
// and outlet faces are set by boundary_pressure_gradient.
void interior_pressure_gradient(GasState& gas);

// Where force_on_particles reads the particles (their velocities and radii, as they were when
// the drag coefficients c_p were taken) and writes the force, n particles in the same order.
struct ParticleForceSlots {
  std::size_t n = 0;
  const double *vx = nullptr, *vy = nullptr, *vz = nullptr, *radius = nullptr, *c_p = nullptr;
  double *fx = nullptr, *fy = nullptr, *fz = nullptr;
};

// The slots of p itself: its velocities, radii, c_p (p.scratch) and p.ext_fx/fy/fz (sized here).
ParticleForceSlots force_slots(Particles& p);

// Drag + pressure-gradient force on each particle into the slots' fx, fy, fz (the gas has no X
// velocity: the X drag is -c_p v_x); the totals of the drag into gas.stats.drag_y, drag_z.
void force_on_particles(GasState& gas, const ParticleForceSlots& slots, int threads);

// The same for the 3-D gas (gas.g3; interphase_force_3d.cpp), with the X drag from the gas's own
// X velocity; drag_coefficients above serves both.
void drag_to_faces_3d(GasState& gas, const Particles& p, int threads);
void interior_pressure_gradient_3d(GasState& gas);
void force_on_particles_3d(GasState& gas, Particles& p, int threads);

}  // namespace sim
