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
      double s = li[j];
      for (int k = k0; k < j; ++k) s -= li[k] * lj[k];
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
    double s = x[i];
    for (int k = std::max(0, i - b_); k < i; ++k) s -= li[k] * x[k];
    x[i] = s / li[i];
  }
  for (int i = n_ - 1; i >= 0; --i) {
    const double* li = row(i);
    const double xi = x[i] / li[i];
    x[i] = xi;
    for (int k = std::max(0, i - b_); k < i; ++k) x[k] -= li[k] * xi;
  }
}

}  // namespace sim
