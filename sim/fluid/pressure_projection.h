// Gas step, pressure projection (docs/model.md section 3, gas equations): continuity at the new
// time, (eps' - eps)/dt + div(eps' u') = 0 with u' = u_hat - D grad P', is one symmetric positive
// definite equation for P' (an eps'-weighted Laplacian; Dirichlet P = 0 half a cell above the
// outlet row, the superficial flux U through the inlet). It is solved exactly by a direct
// factorisation, so continuity holds to round-off: a band Cholesky (cells numbered row by row,
// half bandwidth ny) up to kBandSolverMaxWidth cells across, else Eigen's SimplicialLDLT
// (fill-reducing ordering, pattern analysed once). Then the face velocities are corrected.
#pragma once

#include "sim/fluid/gas_state.h"

namespace sim {

// The matrix and right-hand side of the pressure equation, from eps, eps_old, u_hat and D:
//   (sum a) P_C - sum a_nb P_nb = -(eps' - eps)/dt - div(eps' u_hat),  a_f = eps'_f D_f / h^2.
void assemble_pressure_equation(GasState& gas, double dt);

// Factorise and solve into gas.p. Throws std::runtime_error if the matrix cannot be factorised.
void solve_pressure(GasState& gas);

// u' = u_hat - D grad P' at the interior faces and the outlet face (against P = 0 half a cell
// above the outlet row). The wall and inlet faces are set by boundaries.h.
void correct_velocity(GasState& gas);

// The 3-D gas (gas.g3, pressure_3d.cpp): continuity is held to this (|residual| dt per cell) when
// conjugate gradients solve it; the band Cholesky holds it to round-off.
inline constexpr double kMassTolerance3 = 1e-10;

// The 7-point system (gas.g3.pressure) from eps, eps_old, u_hat and D, as above.
void assemble_pressure_equation_3d(GasState& gas, double dt, int threads);

// Into gas.g3.p: the band Cholesky when gas.band_solver, else conjugate gradients warm-started from
// the last step's pressure (gas.g3.iterations). Throws std::runtime_error if neither succeeds.
void solve_pressure_3d(GasState& gas, double dt, int threads);

// u' = u_hat - D grad P' at the interior faces and the outlet faces of the 3-D gas.
void correct_velocity_3d(GasState& gas, int threads);

}  // namespace sim
