// The gas step as a sequence of named stages (docs/model.md section 3); the stages live in
// coupling/void_fraction, coupling/interphase_force, fluid/momentum, fluid/pressure_projection and
// fluid/boundaries. Here: the set-up, the sequence, and the step's diagnostics.
#include "sim/gas_step.h"

#include "sim/clock.h"
#include "sim/coupling/interphase_force.h"
#include "sim/coupling/void_fraction.h"
#include "sim/fluid/boundaries.h"
#include "sim/fluid/momentum.h"
#include "sim/fluid/pressure_projection.h"
#include "sim/fluid/staggered.h"
#include "sim/particles/particles.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace sim {

GasState make_gas(const Case& setup, bool three_d) {
  GasState g;
  g.grid.ny = setup.gas.cells_y;
  g.grid.nz = setup.gas.cells_z;
  g.grid.dy = setup.column.width / g.grid.ny;
  g.grid.dz = setup.column.height / g.grid.nz;
  g.grid.depth = setup.column.depth;
  g.drag = {setup.gas.drag, setup.particles.diameter, setup.gas.density, setup.gas.viscosity};
  g.density = setup.gas.density;
  g.band_solver = g.grid.ny <= kBandSolverMaxWidth;
  g.eps_floor = setup.gas.eps_floor;
  const auto nc = static_cast<std::size_t>(g.grid.cells());
  g.solid.assign(nc, 0.0);
  g.eps.assign(nc, 1.0);
  g.eps_old.assign(nc, 1.0);
  g.p.assign(nc, 0.0);
  const auto nv = static_cast<std::size_t>((g.grid.ny + 1) * g.grid.nz);
  const auto nw = static_cast<std::size_t>(g.grid.ny * (g.grid.nz + 1));
  g.v.assign(nv, 0.0);
  g.kv.assign(nv, 0.0);
  g.mv.assign(nv, 0.0);
  g.w.assign(nw, 0.0);
  for (auto* a : {&g.work.v_hat, &g.work.dv, &g.work.gpy}) a->assign(nv, 0.0);
  for (auto* a : {&g.work.w_hat, &g.work.dw, &g.work.gpz}) a->assign(nw, 0.0);
  g.kw.assign(nw, 0.0);
  g.mw.assign(nw, 0.0);
  g.inlet.assign(static_cast<std::size_t>(g.grid.ny), 0.0);
  if (three_d || setup.gas.cells_x > 1) {
    make_gas_3d(g, setup.gas.cells_x, setup.column.depth);
    g.view_slice = view_slice_at(g, setup.output.slice_x);
  }
  return g;
}

namespace {

// Gas momentum, drag on the gas (incl. the boundary faces) and the continuity residual of the
// corrected field, into gas.stats; counts the step.
void gas_diagnostics(GasState& gas, double dt) {
  const GasGrid& g = gas.grid;
  const int ny = g.ny, nz = g.nz;
  const double rho = gas.density, vc = g.cell_volume(), dy = g.dy, dz = g.dz;
  const fluid::Fields F{gas};
  GasStats& s = gas.stats;
  double dgy = 0, dgz = 0, my = 0, mz = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j <= ny; ++j) {
      const std::size_t f = static_cast<std::size_t>(g.vface(j, k));
      dgy -= (gas.kv[f] * gas.v[f] - gas.mv[f]) * vc;
      if (j > 0 && j < ny) my += rho * F.ev(j, k) * gas.v[f] * vc;
    }
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j < ny; ++j) {
      const std::size_t f = static_cast<std::size_t>(g.wface(j, k));
      dgz -= (gas.kw[f] * gas.w[f] - gas.mw[f]) * vc;
      if (k > 0 && k < nz) mz += rho * F.ew(j, k) * gas.w[f] * vc;
    }
  s.drag_on_gas_y = dgy;
  s.drag_on_gas_z = dgz;
  s.momentum_y = my;
  s.momentum_z = mz;
  // Continuity residual of the corrected field, per cell, times dt (dimensionless).
  double res = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j) {
      const double fe = j + 1 < ny ? F.ev(j + 1, k) * F.V(j + 1, k) : 0.0;
      const double fw = j > 0 ? F.ev(j, k) * F.V(j, k) : 0.0;
      const double fn = F.ew(j, k + 1) * F.W(j, k + 1);
      const double fs = k > 0 ? F.ew(j, k) * F.W(j, k) : gas.inlet[static_cast<std::size_t>(j)];
      const double r = (F.E1(j, k) - F.E0(j, k)) / dt + (fe - fw) / dy + (fn - fs) / dz;
      res = std::max(res, std::fabs(r) * dt);
    }
  s.mass_residual = res;
  ++s.steps;
}

}  // namespace

void gas_step(GasState& gas, Particles& p, double dt, double inlet_velocity, int threads) {
  set_inlet_flux(gas, inlet_velocity, {}, 0.0);
  gas_step(gas, p, dt, threads);
}

void couple_particles_to_gas(GasState& gas, Particles& p, int threads) {
  const auto t0 = Clock::now();
  // Void fraction, drag coefficients with the slip to the old gas velocity, and those spread to
  // the faces.
  update_void_fraction(gas, p, threads);
  if (!gas.started) start_from_inlet_flow(gas);
  particle_stencils(gas, p, threads);
  drag_coefficients(gas, p, threads);
  drag_to_faces(gas, p, threads);
  gas.stats.coupling_seconds += std::chrono::duration<double>(Clock::now() - t0).count();
}

void solve_gas(GasState& gas, double dt) {
  const auto t0 = Clock::now();
  // Momentum predictor, pressure projection, boundary faces; then the pressure gradient the
  // particles feel.
  momentum_predictor(gas, dt);
  assemble_pressure_equation(gas, dt);
  solve_pressure(gas);
  correct_velocity(gas);
  apply_wall_velocity(gas);
  apply_inlet_velocity(gas);
  interior_pressure_gradient(gas);
  boundary_pressure_gradient(gas);
  gas.stats.solve_seconds += std::chrono::duration<double>(Clock::now() - t0).count();
}

void couple_gas_to_particles(GasState& gas, const ParticleForceSlots& slots, double dt,
                             int threads) {
  const auto t0 = Clock::now();
  // Drag + pressure-gradient force at the new gas field.
  force_on_particles(gas, slots, threads);
  gas_diagnostics(gas, dt);
  gas.stats.coupling_seconds += std::chrono::duration<double>(Clock::now() - t0).count();
}

void gas_step(GasState& gas, Particles& p, double dt, int threads) {
  if (gas.three_d) {
    gas_step_3d(gas, p, dt, threads);
    return;
  }
  couple_particles_to_gas(gas, p, threads);
  solve_gas(gas, dt);
  couple_gas_to_particles(gas, force_slots(p), dt, threads);
}

}  // namespace sim
