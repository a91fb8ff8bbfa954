// The 3-D gas's pressure projection (pressure_projection.h): the same eps'-weighted Laplacian as
// the depth-averaged gas with a third direction, on the 7-point stencil; solved by the band
// Cholesky where a layer has at most kBandSolverMaxWidth cells, else by conjugate gradients.
#include "sim/fluid/conjugate_gradient.h"
#include "sim/fluid/pressure_projection.h"

#include <stdexcept>
#include <string>

namespace sim {

namespace {

// eps' at face q normal to axis a: the mean of its two cells; at the outlet, the cell below.
double face_eps(const Gas3& g3, int a, int i, int j, int k) {
  const Grid3& g = g3.grid;
  int lo[3] = {i, j, k};
  lo[a] -= 1;
  const double below = g3.eps[static_cast<std::size_t>(g.cell(lo[0], lo[1], lo[2]))];
  if (a == 2 && k == g.n[2]) return below;
  return 0.5 * (below + g3.eps[static_cast<std::size_t>(g.cell(i, j, k))]);
}

}  // namespace

void assemble_pressure_equation_3d(GasState& gas, double dt, int threads) {
  Gas3& g3 = gas.g3;
  const Grid3& g = g3.grid;
  PressureSystem3& A = g3.pressure;
  const auto nc = static_cast<std::size_t>(g.cells());
  A.diag.assign(nc, 0.0);
  for (auto& up : A.up) up.assign(nc, 0.0);
  A.rhs.resize(nc);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const int q[3] = {i, j, k};
        const auto c = static_cast<std::size_t>(g.cell(i, j, k));
        double diag = 0, div = 0;
        for (int a = 0; a < 3; ++a) {
          const std::vector<double>& hat = g3.work.hat[a];
          const std::vector<double>& dcoef = g3.work.dcoef[a];
          const double h = g.h[a];
          int p[3] = {i, j, k};
          p[a] += 1;
          const auto fp = static_cast<std::size_t>(g.face(a, p[0], p[1], p[2]));
          if (q[a] + 1 < g.n[a]) {  // the face ahead: interior
            const double e = face_eps(g3, a, p[0], p[1], p[2]);
            const double coef = e * dcoef[fp] / (h * h);
            diag += coef;
            A.up[a][c] = -coef;
            div += e * hat[fp] / h;
          } else if (a == 2) {  // the outlet, P = 0 half a cell above the centre
            const double e = face_eps(g3, a, p[0], p[1], p[2]);
            diag += e * dcoef[fp] / (0.5 * h * h);
            div += e * hat[fp] / h;
          }
          const auto fm = static_cast<std::size_t>(g.face(a, i, j, k));
          if (q[a] > 0) {  // the face behind: interior
            const double e = face_eps(g3, a, i, j, k);
            diag += e * dcoef[fm] / (h * h);
            div -= e * hat[fm] / h;
          } else if (a == 2) {  // the inlet: the superficial flux of this column
            div -= g3.inlet[static_cast<std::size_t>(g.column(i, j))] / h;
          }
        }
        A.diag[c] = diag;
        A.rhs[c] = -(g3.eps[c] - g3.eps_old[c]) / dt - div;
      }
}

void solve_pressure_3d(GasState& gas, double dt, int threads) {
  Gas3& g3 = gas.g3;
  const Grid3& g = g3.grid;
  PressureSystem3& A = g3.pressure;
  const int nc = g.cells();
  if (gas.band_solver) {
    const int layer = g.columns(), row = g.n[0];
    A.band.resize(nc, layer);
    for (int c = 0; c < nc; ++c) {
      const auto u = static_cast<std::size_t>(c);
      A.band.at(c, c) = A.diag[u];
      if (c >= 1 && c % row != 0) A.band.at(c, c - 1) = A.up[0][u - 1];
      if (c >= row && (c / row) % g.n[1] != 0) A.band.at(c, c - row) = A.up[1][u - row];
      if (c >= layer) A.band.at(c, c - layer) = A.up[2][static_cast<std::size_t>(c - layer)];
    }
    if (!A.band.factorize())
      throw std::runtime_error(
          "gas: the pressure matrix is not positive definite (NaN in the state?)");
    g3.p = A.rhs;
    A.band.solve(g3.p.data());
    g3.iterations = 0;
    return;
  }
  // Continuity to kMassTolerance3 per cell and step: the residual of the pressure equation is the
  // continuity residual divided by dt.
  const int most = 20 * (g.n[0] + g.n[1] + g.n[2]) + 1000;
  // One thread: an iteration's sweeps are too short to share (fork and join cost more than they
  // save: Jacobi-preconditioned, 3.6x slower on 2 threads for 5 x 15 x 200 cells).
  (void)threads;
  const CgResult result = conjugate_gradient(A, g, g3.p, kMassTolerance3 / dt, most, 1);
  g3.iterations = result.iterations;
  if (!result.converged)
    throw std::runtime_error("gas: the 3-D pressure solve did not converge in " +
                             std::to_string(result.iterations) +
                             " conjugate-gradient iterations (continuity residual " +
                             std::to_string(result.residual * dt) +
                             "; NaN in the state, or a grid too fine for the step)");
}

void correct_velocity_3d(GasState& gas, int threads) {
  Gas3& g3 = gas.g3;
  const Grid3& g = g3.grid;
  for (int a = 0; a < 3; ++a) {
    const int m0 = g.n[0] + (a == 0), m1 = g.n[1] + (a == 1), m2 = g.n[2] + (a == 2);
    const std::vector<double>& hat = g3.work.hat[a];
    const std::vector<double>& dcoef = g3.work.dcoef[a];
    std::vector<double>& u = g3.vel[a];
    const double h = g.h[a];
#pragma omp parallel for schedule(static) num_threads(threads)
    for (int k = 0; k < m2; ++k)
      for (int j = 0; j < m1; ++j)
        for (int i = 0; i < m0; ++i) {
          const int q[3] = {i, j, k};
          const bool outlet = a == 2 && k == g.n[2];
          if (q[a] == 0 || (q[a] == g.n[a] && !outlet)) continue;
          int lo[3] = {i, j, k};
          lo[a] -= 1;
          const double p_lo = g3.p[static_cast<std::size_t>(g.cell(lo[0], lo[1], lo[2]))];
          const auto f = static_cast<std::size_t>(g.face(a, i, j, k));
          u[f] = outlet ? hat[f] - dcoef[f] * (0.0 - p_lo) / (0.5 * h)
                        : hat[f] - dcoef[f] *
                                       (g3.p[static_cast<std::size_t>(g.cell(i, j, k))] - p_lo) / h;
        }
  }
}

}  // namespace sim
