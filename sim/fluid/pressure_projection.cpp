#include "sim/fluid/pressure_projection.h"

#include "sim/fluid/band_cholesky.h"
#include "sim/fluid/staggered.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <stdexcept>

namespace sim {

class PressureSolver {
 public:
  BandCholesky band;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  Eigen::SparseMatrix<double> matrix;
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::VectorXd rhs, solution;
  bool analysed = false;
};

PressureSolverHandle::PressureSolverHandle() : impl_(std::make_unique<PressureSolver>()) {}
PressureSolverHandle::~PressureSolverHandle() = default;
PressureSolverHandle::PressureSolverHandle(const PressureSolverHandle&)
    : impl_(std::make_unique<PressureSolver>()) {}
PressureSolverHandle& PressureSolverHandle::operator=(const PressureSolverHandle&) {
  impl_ = std::make_unique<PressureSolver>();
  return *this;
}
PressureSolverHandle::PressureSolverHandle(PressureSolverHandle&&) noexcept = default;
PressureSolverHandle& PressureSolverHandle::operator=(PressureSolverHandle&&) noexcept = default;
PressureSolver& PressureSolverHandle::get() { return *impl_; }

void assemble_pressure_equation(GasState& gas, double dt) {
  const GasGrid& g = gas.grid;
  const int ny = g.ny, nz = g.nz, nc = g.cells();
  const double dy = g.dy, dz = g.dz;
  const fluid::Fields F{gas};
  const std::vector<double>& v_hat = gas.work.v_hat;
  const std::vector<double>& dv = gas.work.dv;
  const std::vector<double>& w_hat = gas.work.w_hat;
  const std::vector<double>& dw = gas.work.dw;
  PressureSolver& ps = gas.solver.get();
  // Cells are numbered row by row, so the matrix is banded with half bandwidth ny: a band
  // Cholesky factorisation where that band is narrow (the paper's grid: 15), else Eigen's sparse
  // LDL^T with its fill-reducing ordering.
  const bool banded = gas.band_solver;
  ps.triplets.clear();
  if (banded) ps.band.resize(nc, ny);
  ps.rhs.resize(nc);
  auto coefficient = [&](int row, int col, double value) {
    if (!banded)
      ps.triplets.emplace_back(row, col, value);
    else if (col <= row)
      ps.band.at(row, col) = value;
  };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j) {
      const int c = g.cell(j, k);
      double diag = 0, div = 0;
      if (j + 1 < ny) {  // east face (j+1)
        const std::size_t f = static_cast<std::size_t>(g.vface(j + 1, k));
        const double a = F.ev(j + 1, k) * dv[f] / (dy * dy);
        diag += a;
        coefficient(c, g.cell(j + 1, k), -a);
        div += F.ev(j + 1, k) * v_hat[f] / dy;
      }
      if (j > 0) {  // west face (j)
        const std::size_t f = static_cast<std::size_t>(g.vface(j, k));
        const double a = F.ev(j, k) * dv[f] / (dy * dy);
        diag += a;
        coefficient(c, g.cell(j - 1, k), -a);
        div -= F.ev(j, k) * v_hat[f] / dy;
      }
      {  // north face (k+1): interior, or the outlet with P = 0 half a cell above the centre
        const std::size_t f = static_cast<std::size_t>(g.wface(j, k + 1));
        if (k + 1 < nz) {
          const double a = F.ew(j, k + 1) * dw[f] / (dz * dz);
          diag += a;
          coefficient(c, g.cell(j, k + 1), -a);
        } else {
          diag += F.ew(j, k + 1) * dw[f] / (0.5 * dz * dz);
        }
        div += F.ew(j, k + 1) * w_hat[f] / dz;
      }
      if (k > 0) {  // south face (k)
        const std::size_t f = static_cast<std::size_t>(g.wface(j, k));
        const double a = F.ew(j, k) * dw[f] / (dz * dz);
        diag += a;
        coefficient(c, g.cell(j, k - 1), -a);
        div -= F.ew(j, k) * w_hat[f] / dz;
      } else {  // inlet: fixed superficial flux U_j
        div -= gas.inlet[static_cast<std::size_t>(j)] / dz;
      }
      coefficient(c, c, diag);
      ps.rhs[c] = -(F.E1(j, k) - F.E0(j, k)) / dt - div;
    }
}

void solve_pressure(GasState& gas) {
  PressureSolver& ps = gas.solver.get();
  const int nc = gas.grid.cells();
  if (gas.band_solver) {
    if (!ps.band.factorize())
      throw std::runtime_error(
          "gas: the pressure matrix is not positive definite (NaN in the state?)");
    ps.band.solve(ps.rhs.data());
    for (int c = 0; c < nc; ++c) gas.p[static_cast<std::size_t>(c)] = ps.rhs[c];
  } else {
    ps.matrix.resize(nc, nc);
    ps.matrix.setFromTriplets(ps.triplets.begin(), ps.triplets.end());
    if (!ps.analysed) {
      ps.ldlt.analyzePattern(ps.matrix);
      ps.analysed = true;
    }
    ps.ldlt.factorize(ps.matrix);
    if (ps.ldlt.info() != Eigen::Success)
      throw std::runtime_error(
          "gas: the pressure matrix could not be factorised (NaN in the state?)");
    ps.solution = ps.ldlt.solve(ps.rhs);
    for (int c = 0; c < nc; ++c) gas.p[static_cast<std::size_t>(c)] = ps.solution[c];
  }
}

void correct_velocity(GasState& gas) {
  const GasGrid& g = gas.grid;
  const int ny = g.ny, nz = g.nz;
  const double dy = g.dy, dz = g.dz;
  const fluid::Fields F{gas};
  const std::vector<double>& v_hat = gas.work.v_hat;
  const std::vector<double>& dv = gas.work.dv;
  const std::vector<double>& w_hat = gas.work.w_hat;
  const std::vector<double>& dw = gas.work.dw;
  for (int k = 0; k < nz; ++k)
    for (int j = 1; j < ny; ++j) {
      const std::size_t f = static_cast<std::size_t>(g.vface(j, k));
      gas.v[f] = v_hat[f] - dv[f] * (F.P(j, k) - F.P(j - 1, k)) / dy;
    }
  for (int j = 0; j < ny; ++j)
    for (int k = 1; k <= nz; ++k) {
      const std::size_t f = static_cast<std::size_t>(g.wface(j, k));
      gas.w[f] = k == nz ? w_hat[f] - dw[f] * (0.0 - F.P(j, k - 1)) / (0.5 * dz)
                         : w_hat[f] - dw[f] * (F.P(j, k) - F.P(j, k - 1)) / dz;
    }
}

}  // namespace sim
