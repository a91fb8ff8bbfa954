// Test scenes for the gas phase: a coupled case of a given box and grid, particles placed by hand,
// deterministic pseudo-random numbers.
#pragma once

#include "sim/case.h"
#include "sim/particles/particles.h"

#include <cmath>
#include <cstdint>

namespace fbtest {

inline constexpr double kRhoG = 1.205, kMu = 1.8e-5;

// A coupled case: width W, depth D, height H, gas.cells = [nx, ny, nz] (nx = 1: [ny, nz]).
inline sim::Case gas_case(double width, double depth, double height, int ny, int nz, int nx = 1) {
  sim::Case setup;
  setup.column.width = width;
  setup.column.depth = depth;
  setup.column.height = height;
  setup.gas.model = sim::GasModel::coupled;
  setup.gas.cells_x = nx;
  setup.gas.cells_y = ny;
  setup.gas.cells_z = nz;
  setup.numerics.threads = 1;
  sim::derive(setup);
  return setup;
}

inline void add_particle(sim::Particles& p, double x, double y, double z, double r, double rho) {
  p.x.push_back(x);
  p.y.push_back(y);
  p.z.push_back(z);
  for (auto* a :
       {&p.vx, &p.vy, &p.vz, &p.wx, &p.wy, &p.wz, &p.fx, &p.fy, &p.fz, &p.tx, &p.ty, &p.tz})
    a->push_back(0.0);
  const double m = rho * 4.0 / 3.0 * M_PI * r * r * r;
  p.radius.push_back(r);
  p.inv_mass.push_back(1.0 / m);
  p.inv_inertia.push_back(1.0 / (0.4 * m * r * r));
  p.group.push_back(0);
  p.id.push_back(static_cast<std::int64_t>(p.id.size()));
  p.wall_touch.push_back(0);
  p.wall_history.insert(p.wall_history.end(), sim::kWallHistory, 0.0);
}

// Deterministic pseudo-random numbers in [0, 1) for test scenes.
inline double hash01(std::uint64_t k) {
  k = (k ^ (k >> 30)) * 0xbf58476d1ce4e5b9ULL;
  k = (k ^ (k >> 27)) * 0x94d049bb133111ebULL;
  return static_cast<double>((k ^ (k >> 31)) >> 11) * 0x1.0p-53;
}

}  // namespace fbtest
