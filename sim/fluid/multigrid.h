// The preconditioner of the 3-D gas's conjugate-gradient pressure solve: one symmetric V-cycle of
// aggregation multigrid on the 7-point system. Each coarser level merges 2 x 2 x 2 cells (2 along
// an axis of one cell: 1), its operator the Galerkin product R A P with piecewise-constant P (so it
// stays a symmetric 7-point stencil: couplings between two aggregates summed, those inside one
// moved onto the diagonal); a forward Gauss-Seidel sweep before the coarse correction and a
// backward one after it keep the cycle symmetric; the coarsest level (at most kCoarsest cells)
// is solved by the band Cholesky. Serial, so the same bits for any thread count.
#pragma once

#include "sim/fluid/band_cholesky.h"

#include <vector>

namespace sim {

class Multigrid {
 public:
  static constexpr int kCoarsest = 512;  // cells of the level solved directly

  // The levels of the 7-point system (diagonal, coupling to the upper neighbour along each axis)
  // on n[0] x n[1] x n[2] cells numbered (k n1 + j) n0 + i, and the factor of the coarsest. Throws
  // std::runtime_error if the coarsest level is not positive definite.
  void build(const std::vector<double>& diag, const std::vector<double> (&up)[3], const int n[3]);
  // z = M^-1 r: one V-cycle from z = 0.
  void apply(const double* r, double* z);
  int levels() const { return static_cast<int>(levels_.size()); }

 private:
  struct Level {
    int n[3] = {1, 1, 1};
    std::vector<double> diag, up[3];
    std::vector<double> x, b, r;
    int cells() const { return n[0] * n[1] * n[2]; }
  };
  void cycle(std::size_t l);
  std::vector<Level> levels_;
  BandCholesky coarse_;
};

}  // namespace sim
