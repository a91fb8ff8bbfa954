// The 3-D gas's boundary values (boundaries.h): the same inlet, outlet and wall conditions as the
// depth-averaged gas, with the inlet per column (i, j) and walls at X = 0, D as well as Y = 0, W.
#include "sim/fluid/boundaries.h"

#include <algorithm>

namespace sim {

namespace {

// The fraction of [lo, hi) that [a, b) covers, times (hi - lo)'s reciprocal.
double covered(double a, double b, double lo, double hi) {
  return std::max(0.0, std::min(b, hi) - std::max(a, lo)) / (hi - lo);
}

}  // namespace

void set_inlet_flux_3d(GasState& gas, double inlet_velocity, const std::vector<InletJet>& jets,
                       double t) {
  Gas3& g3 = gas.g3;
  const Grid3& g = g3.grid;
  g3.inlet.assign(static_cast<std::size_t>(g.columns()), inlet_velocity);
  const double depth = g.h[0] * g.n[0];
  for (const InletJet& jet : jets) {
    if (!jet_open(jet, t)) continue;
    const double y0 = jet.center - 0.5 * jet.width, y1 = jet.center + 0.5 * jet.width;
    const bool whole = jet.x_width <= 0;
    const double x0 = whole ? 0.0 : jet.x_center - 0.5 * jet.x_width;
    const double x1 = whole ? depth : jet.x_center + 0.5 * jet.x_width;
    for (int j = 0; j < g.n[1]; ++j) {
      const double fy = covered(y0, y1, j * g.h[1], (j + 1) * g.h[1]);
      if (fy <= 0) continue;
      for (int i = 0; i < g.n[0]; ++i) {
        const double fx = covered(x0, x1, i * g.h[0], (i + 1) * g.h[0]);
        if (fx > 0) g3.inlet[static_cast<std::size_t>(g.column(i, j))] += jet.velocity * fy * fx;
      }
    }
  }
}

void start_from_inlet_flow_3d(GasState& gas) {
  Gas3& g3 = gas.g3;
  const Grid3& g = g3.grid;
  g3.eps_old = g3.eps;
  for (int k = 0; k <= g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const int kc = std::min(k, g.n[2] - 1);
        g3.vel[2][static_cast<std::size_t>(g.face(2, i, j, k))] =
            g3.inlet[static_cast<std::size_t>(g.column(i, j))] /
            g3.eps[static_cast<std::size_t>(g.cell(i, j, kc))];
      }
  gas.started = true;
}

void apply_boundary_velocity_3d(GasState& gas) {
  Gas3& g3 = gas.g3;
  const Grid3& g = g3.grid;
  const int nx = g.n[0], ny = g.n[1], nz = g.n[2];
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j) {
      g3.vel[0][static_cast<std::size_t>(g.face(0, 0, j, k))] = 0.0;
      g3.vel[0][static_cast<std::size_t>(g.face(0, nx, j, k))] = 0.0;
    }
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i) {
      g3.vel[1][static_cast<std::size_t>(g.face(1, i, 0, k))] = 0.0;
      g3.vel[1][static_cast<std::size_t>(g.face(1, i, ny, k))] = 0.0;
    }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      g3.vel[2][static_cast<std::size_t>(g.face(2, i, j, 0))] =
          g3.inlet[static_cast<std::size_t>(g.column(i, j))] /
          g3.eps[static_cast<std::size_t>(g.cell(i, j, 0))];
}

void boundary_pressure_gradient_3d(GasState& gas) {
  Gas3& g3 = gas.g3;
  const Grid3& g = g3.grid;
  const int nx = g.n[0], ny = g.n[1], nz = g.n[2];
  const double dz = g.h[2];
  auto P = [&](int i, int j, int k) { return g3.p[static_cast<std::size_t>(g.cell(i, j, k))]; };
  std::vector<double>& gpz = g3.work.gp[2];
  double p_inlet = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double p_in = nz > 1 ? P(i, j, 0) + 0.5 * (P(i, j, 0) - P(i, j, 1)) : P(i, j, 0) * 2.0;
      p_inlet += p_in;
      gpz[static_cast<std::size_t>(g.face(2, i, j, 0))] = (P(i, j, 0) - p_in) / (0.5 * dz);
      gpz[static_cast<std::size_t>(g.face(2, i, j, nz))] = (0.0 - P(i, j, nz - 1)) / (0.5 * dz);
    }
  gas.stats.pressure_drop = p_inlet / g.columns();
}

}  // namespace sim
