// The 3-D gas (gas.cells = [nx, ny, nz], docs/model.md section 3.10): the same locally averaged
// equations as the depth-averaged gas (gas_state.h), on a staggered grid with nx cells through the
// depth D as well, walls on all four sides (u = 0 at X = 0, D; v = 0 at Y = 0, W). The state of a
// GasState whose grid has nx > 1 (or that a test built on this path at nx = 1); the 2-D fields of
// the GasState then hold its depth averages, which the renderer, the analyses and the files read.
//
// Numbering: cell (i, j, k) = (k ny + j) nx + i, i through the depth fastest, so that the pressure
// matrix is banded with half bandwidth nx ny. x-faces i = 0..nx, y-faces j = 0..ny and z-faces
// k = 0..nz are numbered the same way with that direction one longer.
#pragma once

#include "sim/fluid/band_cholesky.h"
#include "sim/fluid/multigrid.h"

#include <cstddef>
#include <vector>

namespace sim {

struct Grid3 {
  int n[3] = {0, 0, 0};     // cells through D (X), across W (Y), along H (Z)
  double h[3] = {0, 0, 0};  // cell sizes, m
  int cells() const { return n[0] * n[1] * n[2]; }
  int columns() const { return n[0] * n[1]; }  // inlet faces, one per (i, j)
  double cell_volume() const { return h[0] * h[1] * h[2]; }
  int cell(int i, int j, int k) const { return (k * n[1] + j) * n[0] + i; }
  int column(int i, int j) const { return j * n[0] + i; }
  // Face (i, j, k) normal to axis a (0 X, 1 Y, 2 Z): index q[a] runs 0..n[a].
  int face(int a, int i, int j, int k) const {
    const int m0 = n[0] + (a == 0), m1 = n[1] + (a == 1);
    return (k * m1 + j) * m0 + i;
  }
  std::size_t faces(int a) const {
    return static_cast<std::size_t>(n[0] + (a == 0)) * static_cast<std::size_t>(n[1] + (a == 1)) *
           static_cast<std::size_t>(n[2] + (a == 2));
  }
};

// Per-particle trilinear stencils on the three face lattices: base face and the weights of the
// upper neighbours along X, Y, Z.
struct Stencil3 {
  std::vector<int> base[3];
  std::vector<double> wx[3], wy[3], wz[3];
};

// The pressure system of the 3-D gas as a 7-point stencil: the diagonal and the coupling of each
// cell to its upper neighbour along each axis (the matrix is symmetric), the right-hand side, and
// the solvers' workspaces: the band factor (half bandwidth nx ny, grids up to
// kBandSolverMaxWidth cells in a layer) or the multigrid-preconditioned conjugate gradients'.
struct PressureSystem3 {
  std::vector<double> diag, up[3];
  std::vector<double> rhs;
  BandCholesky band;
  Multigrid multigrid;                         // the conjugate gradients' preconditioner
  std::vector<double> r, z, d, q, layer_sums;  // conjugate-gradient workspace
};

struct Gas3 {
  Grid3 grid;
  std::vector<double> solid;         // solid volume per cell, m^3
  std::vector<double> eps, eps_old;  // void fraction (floored), now and at the last gas step
  std::vector<double> p;             // pressure (without hydrostatics), Pa
  std::vector<double> vel[3];        // interstitial gas velocity at the x-, y-, z-faces, m/s
  std::vector<double> k[3], m[3];    // sum w c_p / V and sum w c_p u_p / V at the faces
  std::vector<double> inlet;         // superficial velocity through each inlet face, m/s
  Stencil3 stencil;
  struct Work {                                   // per-step workspace
    std::vector<double> hat[3], dcoef[3], gp[3];  // predictor u_hat, D, pressure gradient
  } work;
  PressureSystem3 pressure;
  int iterations = 0;  // conjugate-gradient iterations of the last solve (0: the band Cholesky)
};

}  // namespace sim
