// Internal to the gas stages: (j, k) access to the fields of a GasState on the staggered grid
// (docs/model.md section 3). Cells (j, k), y-faces j = 0..ny of row k, z-faces k = 0..nz of
// column j; eps at a face is the mean of its two cells, at the outlet face that of the cell below.
#pragma once

#include "sim/fluid/gas_state.h"

#include <cstddef>

namespace sim::fluid {

struct Fields {
  const GasState& gas;
  double E0(int j, int k) const { return gas.eps_old[cell(j, k)]; }  // eps at the last gas step
  double E1(int j, int k) const { return gas.eps[cell(j, k)]; }      // eps now (eps')
  double V(int j, int k) const { return gas.v[static_cast<std::size_t>(gas.grid.vface(j, k))]; }
  double W(int j, int k) const { return gas.w[static_cast<std::size_t>(gas.grid.wface(j, k))]; }
  double P(int j, int k) const { return gas.p[cell(j, k)]; }
  double ev(int j, int k) const { return 0.5 * (E1(j - 1, k) + E1(j, k)); }  // eps' at y-face
  double ew(int j, int k) const {                                            // eps' at z-face
    return k == gas.grid.nz ? E1(j, k - 1) : 0.5 * (E1(j, k - 1) + E1(j, k));
  }

 private:
  std::size_t cell(int j, int k) const { return static_cast<std::size_t>(gas.grid.cell(j, k)); }
};

}  // namespace sim::fluid
