// The 3-D gas's step (gas_step.h): the depth-averaged step's stages on the 3-D grid (gas.g3), then
// the depth averages into the GasState's 2-D fields, which the renderer, the analyses, the state
// checks and the files read.
#include "sim/clock.h"
#include "sim/coupling/interphase_force.h"
#include "sim/coupling/void_fraction.h"
#include "sim/fluid/boundaries.h"
#include "sim/fluid/momentum.h"
#include "sim/fluid/pressure_projection.h"
#include "sim/gas_step.h"
#include "sim/particles/particles.h"
#include "sim/snapshot.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace sim {

void make_gas_3d(GasState& gas, int nx, double depth) {
  Gas3& g3 = gas.g3;
  Grid3& g = g3.grid;
  g.n[0] = nx;
  g.n[1] = gas.grid.ny;
  g.n[2] = gas.grid.nz;
  g.h[0] = depth / nx;
  g.h[1] = gas.grid.dy;
  g.h[2] = gas.grid.dz;
  const auto nc = static_cast<std::size_t>(g.cells());
  g3.solid.assign(nc, 0.0);
  g3.eps.assign(nc, 1.0);
  g3.eps_old.assign(nc, 1.0);
  g3.p.assign(nc, 0.0);
  for (int a = 0; a < 3; ++a) {
    const std::size_t nf = g.faces(a);
    for (auto* v :
         {&g3.vel[a], &g3.k[a], &g3.m[a], &g3.work.hat[a], &g3.work.dcoef[a], &g3.work.gp[a]})
      v->assign(nf, 0.0);
  }
  g3.inlet.assign(static_cast<std::size_t>(g.columns()), 0.0);
  gas.three_d = true;
  gas.band_solver = g.columns() <= kBandSolverMaxWidth;
}

namespace {

// Momentum, drag on the gas and the continuity residual of the corrected field, into gas.stats.
void gas_diagnostics_3d(GasState& gas, double dt) {
  const Gas3& g3 = gas.g3;
  const Grid3& g = g3.grid;
  const double rho = gas.density, vc = g.cell_volume();
  double drag[3] = {0, 0, 0}, momentum[3] = {0, 0, 0};
  for (int a = 0; a < 3; ++a) {
    const int m0 = g.n[0] + (a == 0), m1 = g.n[1] + (a == 1), m2 = g.n[2] + (a == 2);
    for (int k = 0; k < m2; ++k)
      for (int j = 0; j < m1; ++j)
        for (int i = 0; i < m0; ++i) {
          const auto f = static_cast<std::size_t>(g.face(a, i, j, k));
          drag[a] -= (g3.k[a][f] * g3.vel[a][f] - g3.m[a][f]) * vc;
          const int q[3] = {i, j, k};
          if (q[a] == 0 || q[a] == g.n[a]) continue;
          int lo[3] = {i, j, k};
          lo[a] -= 1;
          const double e = 0.5 * (g3.eps[static_cast<std::size_t>(g.cell(lo[0], lo[1], lo[2]))] +
                                  g3.eps[static_cast<std::size_t>(g.cell(i, j, k))]);
          momentum[a] += rho * e * g3.vel[a][f] * vc;
        }
  }
  GasStats& s = gas.stats;
  s.drag_on_gas_x = drag[0];
  s.drag_on_gas_y = drag[1];
  s.drag_on_gas_z = drag[2];
  s.momentum_x = momentum[0];
  s.momentum_y = momentum[1];
  s.momentum_z = momentum[2];
  // Continuity of the corrected field per cell, times dt: (eps' - eps)/dt + div(eps' u').
  double res = 0;
  auto flux = [&](int a, int i, int j, int k) {  // eps' u' through face (i, j, k) normal to a
    const int q[3] = {i, j, k};
    if (a == 2 && k == 0) return g3.inlet[static_cast<std::size_t>(g.column(i, j))];
    if (q[a] == 0 || (a != 2 && q[a] == g.n[a])) return 0.0;
    int lo[3] = {i, j, k};
    lo[a] -= 1;
    const double below = g3.eps[static_cast<std::size_t>(g.cell(lo[0], lo[1], lo[2]))];
    const double e = a == 2 && k == g.n[2]
                         ? below
                         : 0.5 * (below + g3.eps[static_cast<std::size_t>(g.cell(i, j, k))]);
    return e * g3.vel[a][static_cast<std::size_t>(g.face(a, i, j, k))];
  };
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const auto c = static_cast<std::size_t>(g.cell(i, j, k));
        const double r = (g3.eps[c] - g3.eps_old[c]) / dt +
                         (flux(0, i + 1, j, k) - flux(0, i, j, k)) / g.h[0] +
                         (flux(1, i, j + 1, k) - flux(1, i, j, k)) / g.h[1] +
                         (flux(2, i, j, k + 1) - flux(2, i, j, k)) / g.h[2];
        res = std::max(res, std::fabs(r) * dt);
      }
  s.mass_residual = res;
  s.pressure_iterations = g3.iterations;
  s.pressure_iteration_sum += g3.iterations;
  ++s.steps;
}

// The view of the 3-D gas in the 2-D fields: the depth averages of the cells' and the y- and
// z-faces' values (the solid volume summed over the depth), or the slice of cells i = view_slice
// (its solid volume times nx, so that eps = 1 - solid / V_cell of the 2-D cell still holds); and
// the inlet's depth average.
void fill_view(GasState& gas) {
  const Gas3& g3 = gas.g3;
  const Grid3& g = g3.grid;
  const GasGrid& g2 = gas.grid;
  const int nx = g.n[0];
  const bool slice = gas.view_slice >= 0 && gas.view_slice < nx;
  const int i0 = slice ? gas.view_slice : 0, i1 = slice ? gas.view_slice + 1 : nx;
  const double inv = 1.0 / (i1 - i0);
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j) {
      double solid = 0, eps = 0, eps_old = 0, p = 0;
      for (int i = i0; i < i1; ++i) {
        const auto c = static_cast<std::size_t>(g.cell(i, j, k));
        solid += g3.solid[c];
        eps += g3.eps[c];
        eps_old += g3.eps_old[c];
        p += g3.p[c];
      }
      const auto c2 = static_cast<std::size_t>(g2.cell(j, k));
      gas.solid[c2] = solid * inv * nx;
      gas.eps[c2] = eps * inv;
      gas.eps_old[c2] = eps_old * inv;
      gas.p[c2] = p * inv;
    }
  auto average = [&](int a, int j, int k) {
    double s = 0;
    for (int i = i0; i < i1; ++i) s += g3.vel[a][static_cast<std::size_t>(g.face(a, i, j, k))];
    return s * inv;
  };
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j <= g.n[1]; ++j)
      gas.v[static_cast<std::size_t>(g2.vface(j, k))] = average(1, j, k);
  for (int k = 0; k <= g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      gas.w[static_cast<std::size_t>(g2.wface(j, k))] = average(2, j, k);
  for (int j = 0; j < g.n[1]; ++j) {
    double s = 0;
    for (int i = 0; i < nx; ++i) s += g3.inlet[static_cast<std::size_t>(g.column(i, j))];
    gas.inlet[static_cast<std::size_t>(j)] = s / nx;
  }
}

}  // namespace

int view_slice_at(const GasState& gas, double x) {
  return slice_through(x, gas.g3.grid.h[0], gas.g3.grid.n[0]);
}

bool set_view_slice(GasState& gas, double x) {
  if (!gas.three_d) return false;
  gas.view_slice = view_slice_at(gas, x);
  fill_view(gas);
  return true;
}

void gas_step_3d(GasState& gas, Particles& p, double dt, int threads) {
  const auto t0 = Clock::now();
  // Coupling, particles to gas.
  update_void_fraction_3d(gas, p, threads);
  if (!gas.started) start_from_inlet_flow_3d(gas);
  particle_stencils_3d(gas, p, threads);
  drag_coefficients(gas, p, threads);
  drag_to_faces_3d(gas, p, threads);
  const auto t1 = Clock::now();
  // The gas.
  momentum_predictor_3d(gas, dt, threads);
  assemble_pressure_equation_3d(gas, dt, threads);
  solve_pressure_3d(gas, dt, threads);
  correct_velocity_3d(gas, threads);
  apply_boundary_velocity_3d(gas);
  const auto t2 = Clock::now();
  // Coupling, gas to particles.
  interior_pressure_gradient_3d(gas);
  boundary_pressure_gradient_3d(gas);
  force_on_particles_3d(gas, p, threads);
  gas_diagnostics_3d(gas, dt);
  fill_view(gas);
  const auto t3 = Clock::now();
  GasStats& s = gas.stats;
  s.coupling_seconds += std::chrono::duration<double>((t1 - t0) + (t3 - t2)).count();
  s.solve_seconds += std::chrono::duration<double>(t2 - t1).count();
}

}  // namespace sim
