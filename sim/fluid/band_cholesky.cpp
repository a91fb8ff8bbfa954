#include "sim/fluid/band_cholesky.h"

#include <algorithm>
#include <cmath>

namespace sim {

void BandCholesky::resize(int n, int b) {
  n_ = n;
  b_ = b;
  band_.assign(static_cast<std::size_t>(n) * static_cast<std::size_t>(b + 1), 0.0);
}

bool BandCholesky::factorize() {
  // Row by row: L(i, j) = (A(i, j) - sum_k L(i, k) L(j, k)) / L(j, j), k from max(i, j) - b to
  // j - 1; both rows are contiguous in k.
  for (int i = 0; i < n_; ++i) {
    const int j0 = std::max(0, i - b_);
    double* li = row(i);  // li[k] = L(i, k)
    for (int j = j0; j <= i; ++j) {
      const double* lj = row(j);
      const int k0 = std::max(j0, j - b_);
      // A vector reduction (the sum's order differs from a serial loop only at round-off).
      double dot = 0;
#pragma omp simd reduction(+ : dot)
      for (int k = k0; k < j; ++k) dot += li[k] * lj[k];
      const double s = li[j] - dot;
      if (j < i) {
        li[j] = s / lj[j];
      } else {
        if (!(s > 0.0)) return false;
        li[i] = std::sqrt(s);
      }
    }
  }
  return true;
}

void BandCholesky::solve(double* x) const {
  // L y = x, then L^T x = y (the transpose applied row by row as updates).
  for (int i = 0; i < n_; ++i) {
    const double* li = row(i);
    double dot = 0;
#pragma omp simd reduction(+ : dot)
    for (int k = std::max(0, i - b_); k < i; ++k) dot += li[k] * x[k];
    x[i] = (x[i] - dot) / li[i];
  }
  for (int i = n_ - 1; i >= 0; --i) {
    const double* li = row(i);
    const double xi = x[i] / li[i];
    x[i] = xi;
#pragma omp simd
    for (int k = std::max(0, i - b_); k < i; ++k) x[k] -= li[k] * xi;
  }
}

}  // namespace sim
