// The 3-D gas's pressure solve on grids too wide for the band Cholesky: conjugate gradients on the
// 7-point system (gas3.h PressureSystem3), matrix-free, preconditioned by one multigrid V-cycle
// (multigrid.h), warm-started from the last step's pressure. Every dot product is summed per grid
// layer (a fixed partition) and the layers in order, so the iterates are the same bits for any
// thread count.
#pragma once

#include "sim/fluid/gas3.h"

namespace sim {

struct CgResult {
  int iterations = 0;
  double residual = 0;  // max |b - A x| over the cells at the end
  bool converged = false;
};

// x <- A^-1 b to max |b - A x| <= tolerance (the equation's units), at most max_iterations.
CgResult conjugate_gradient(PressureSystem3& system, const Grid3& grid, std::vector<double>& x,
                            double tolerance, int max_iterations, int threads);

}  // namespace sim
