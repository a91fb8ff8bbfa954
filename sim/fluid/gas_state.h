// The state of the locally averaged gas (docs/model.md section 3): a 2-D staggered grid in the
// column's Y-Z plane, averaged over the depth X, coupled both ways to the DEM particles. The data
// every stage of the gas step reads and writes; the step itself is in sim/gas_step.h.
//
// Scheme: a non-incremental pressure projection with the interphase drag implicit. Per gas step,
//   (eps' u' - eps u)/dt + div(eps u u) = -(eps'/rho) grad P' + (1/rho) sum_p w_p c_p (u_p - u')/V
// with convection explicit (first-order upwind) and c_p = V_p beta_p/(1 - eps_p). The momentum is
// then linear in the new face velocity, u' = u_hat - D grad P', and continuity at the new time,
// (eps' - eps)/dt + div(eps' u') = 0, gives one symmetric positive definite equation for P' (an
// eps-weighted Laplacian, Dirichlet P = 0 at the outlet). It is solved exactly by a direct
// factorisation, so continuity holds to round-off: a band Cholesky (half bandwidth ny, cells
// numbered row by row) up to kBandSolverMaxWidth cells across, else Eigen's SimplicialLDLT
// (fill-reducing ordering, pattern analysed once).
// SIMPLE with the same lagged convection converges to this solution in its first outer iteration.
//
// Coupling: each particle's volume is split between the cells its sphere overlaps (product of the
// exact sphere-slab fractions in Y and Z: smooth, and the grid total equals the particles' volume).
// Gas velocity, void fraction and pressure gradient reach a particle by bilinear interpolation; the
// drag coefficients go back to the faces with the same weights, so the drag on the gas is exactly
// minus the sum of the drag on the particles.
#pragma once

#include "sim/case.h"
#include "sim/drag_parameters.h"
#include "sim/fluid/gas3.h"

#include <memory>
#include <vector>

namespace sim {

struct Particles;

struct GasGrid {
  int ny = 0, nz = 0;     // cells across W (Y) and along H (Z)
  double dy = 0, dz = 0;  // cell size, m
  double depth = 0;       // D, m (the averaging depth)
  int cells() const { return ny * nz; }
  double cell_volume() const { return dy * dz * depth; }
  int cell(int j, int k) const { return k * ny + j; }         // j across, k up
  int vface(int j, int k) const { return k * (ny + 1) + j; }  // y-face j (0..ny) of row k
  int wface(int j, int k) const { return k * ny + j; }        // z-face k (0..nz) of column j
};

struct GasStats {
  double pressure_drop = 0;                     // inlet minus outlet, Pa
  double eps_mean = 1, eps_min = 1;             // over the cells (after the floor), -
  int floor_cells = 0;                          // cells where the floor acted this step
  std::int64_t floor_events = 0;                // cell-steps at the floor since the start
  double mass_residual = 0;                     // max |continuity residual| dt over the cells, -
  double momentum_y = 0, momentum_z = 0;        // gas momentum rho sum eps u V, kg m/s
  double drag_y = 0, drag_z = 0;                // total drag (beta part) on the particles, N
  double drag_on_gas_y = 0, drag_on_gas_z = 0;  // total drag on the gas incl. boundary faces, N
  double momentum_x = 0, drag_x = 0, drag_on_gas_x = 0;  // the same through the depth (3-D gas)
  int pressure_iterations = 0;  // conjugate-gradient iterations of the last solve (3-D gas)
  std::int64_t pressure_iteration_sum = 0;  // over the steps since the start (not in a checkpoint)
  std::int64_t steps = 0;                   // gas steps taken
  double coupling_seconds = 0;              // wall time in void fraction, stencils, drag, forces, s
  double solve_seconds = 0;                 // wall time in momentum + pressure, s
};

// Grids up to this many cells across solve the pressure by a band Cholesky factorisation (half
// bandwidth = cells across), wider ones by Eigen's sparse LDL^T.
inline constexpr int kBandSolverMaxWidth = 48;

class PressureSolver;  // the factorisations, kept out of this header

// A copyable handle: a copied state gets its own (empty) factorisation.
class PressureSolverHandle {
 public:
  PressureSolverHandle();
  ~PressureSolverHandle();
  PressureSolverHandle(const PressureSolverHandle&);
  PressureSolverHandle& operator=(const PressureSolverHandle&);
  PressureSolverHandle(PressureSolverHandle&&) noexcept;
  PressureSolverHandle& operator=(PressureSolverHandle&&) noexcept;
  PressureSolver& get();

 private:
  std::unique_ptr<PressureSolver> impl_;
};

// Per-particle interpolation stencil, kept between the deposit and the force on the particle.
struct ParticleStencil {
  std::vector<int> v_base, w_base;             // lower-left face of the bilinear stencils
  std::vector<double> v_wy, v_wz, w_wy, w_wz;  // weights of the upper neighbours, -
};

struct GasState {
  GasGrid grid;
  DragParameters drag;
  double density = 0;                  // rho_g, kg/m^3
  double eps_floor = 0;                // -
  std::vector<double> solid;           // solid volume per cell, m^3
  std::vector<double> eps, eps_old;    // void fraction (floored), now and at the last gas step
  std::vector<double> p;               // pressure (without hydrostatics), Pa
  std::vector<double> v, w;            // interstitial gas velocity at y-faces / z-faces, m/s
  std::vector<double> kv, mv, kw, mw;  // sum w c_p / V and sum w c_p u_p / V at the faces
  // Superficial velocity through each inlet face j (eps' w there), m/s: the background U plus
  // the jets open at this step (set_inlet_flux, fluid/boundaries.h). Set before every gas step.
  std::vector<double> inlet;
  ParticleStencil stencil;
  struct Work {  // per-step workspace (not state), kept so that a gas step does not allocate
    std::vector<double> v_hat, dv, w_hat, dw;  // momentum predictor u_hat and D per face
    std::vector<double> gpy, gpz;              // pressure gradient at the faces
    std::vector<double> eps_p, slip_p;         // void fraction and slip speed at each particle
  } work;
  std::vector<double> block_scratch;    // per-block deposit bands (workspace, not state)
  std::vector<int> band_k0, band_k1;    // grid rows covered by each particle block
  std::vector<std::size_t> band_start;  // start of each block's band in block_scratch
  PressureSolverHandle solver;
  bool band_solver = true;  // band Cholesky (grid at most kBandSolverMaxWidth across), else Eigen
                            // (the 3-D gas: else conjugate gradients)
  // The 3-D gas (gas3.h): solved on g3 when three_d; the 2-D fields above then hold its depth
  // averages (eps, eps_old, solid, p, v, w; not kv, mv, kw, mw).
  bool three_d = false;
  Gas3 g3;
  int view_slice = -1;  // the 2-D fields hold the 3-D gas's cells i = view_slice, or (< 0) the mean
  GasStats stats;
  bool started = false;  // eps_old valid
};

}  // namespace sim
