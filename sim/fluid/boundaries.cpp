#include "sim/fluid/boundaries.h"

#include "sim/fluid/staggered.h"

#include <algorithm>

namespace sim {

bool jet_open(const InletJet& jet, double t) {
  return t >= jet.start && (jet.duration <= 0 || t < jet.start + jet.duration);
}

void set_inlet_flux(GasState& gas, double inlet_velocity, const std::vector<InletJet>& jets,
                    double t) {
  const GasGrid& g = gas.grid;
  gas.inlet.assign(static_cast<std::size_t>(g.ny), inlet_velocity);
  for (const InletJet& jet : jets) {
    if (!jet_open(jet, t)) continue;
    const double y0 = jet.center - 0.5 * jet.width, y1 = jet.center + 0.5 * jet.width;
    for (int j = 0; j < g.ny; ++j) {
      const double overlap = std::min(y1, (j + 1) * g.dy) - std::max(y0, j * g.dy);
      if (overlap > 0) gas.inlet[static_cast<std::size_t>(j)] += jet.velocity * overlap / g.dy;
    }
  }
  if (gas.three_d) set_inlet_flux_3d(gas, inlet_velocity, jets, t);
}

void start_from_inlet_flow(GasState& gas) {
  const GasGrid& g = gas.grid;
  gas.eps_old = gas.eps;
  for (int k = 0; k <= g.nz; ++k)
    for (int j = 0; j < g.ny; ++j) {
      const int kc = std::min(k, g.nz - 1);
      gas.w[static_cast<std::size_t>(g.wface(j, k))] =
          gas.inlet[static_cast<std::size_t>(j)] / gas.eps[static_cast<std::size_t>(g.cell(j, kc))];
    }
  gas.started = true;
}

void apply_wall_velocity(GasState& gas) {
  const GasGrid& g = gas.grid;
  for (int k = 0; k < g.nz; ++k) {
    gas.v[static_cast<std::size_t>(g.vface(0, k))] = 0.0;
    gas.v[static_cast<std::size_t>(g.vface(g.ny, k))] = 0.0;
  }
}

void apply_inlet_velocity(GasState& gas) {
  const GasGrid& g = gas.grid;
  const fluid::Fields F{gas};
  for (int j = 0; j < g.ny; ++j)
    gas.w[static_cast<std::size_t>(g.wface(j, 0))] =
        gas.inlet[static_cast<std::size_t>(j)] / F.E1(j, 0);
}

void boundary_pressure_gradient(GasState& gas) {
  const GasGrid& g = gas.grid;
  const int ny = g.ny, nz = g.nz;
  const double dz = g.dz;
  const fluid::Fields F{gas};
  std::vector<double>& gpz = gas.work.gpz;
  double p_inlet = 0;
  for (int j = 0; j < ny; ++j) {
    const double p_in = nz > 1 ? F.P(j, 0) + 0.5 * (F.P(j, 0) - F.P(j, 1)) : F.P(j, 0) * 2.0;
    p_inlet += p_in;
    gpz[static_cast<std::size_t>(g.wface(j, 0))] = (F.P(j, 0) - p_in) / (0.5 * dz);
    gpz[static_cast<std::size_t>(g.wface(j, nz))] = (0.0 - F.P(j, nz - 1)) / (0.5 * dz);
  }
  gas.stats.pressure_drop = p_inlet / ny;
}

}  // namespace sim
