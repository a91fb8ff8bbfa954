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
  // Right-looking, column by column (column j holds L(j..j+b, j) contiguously): scale the column
  // by its pivot, then subtract its outer product from the columns to its right. Every inner
  // loop is an independent multiply-add over a contiguous run, so it vectorises.
  const auto w = static_cast<std::size_t>(b_ + 1);
  for (int j = 0; j < n_; ++j) {
    double* cj = &band_[static_cast<std::size_t>(j) * w];  // cj[r] = L(j + r, j)
    if (!(cj[0] > 0.0)) return false;
    const double d = std::sqrt(cj[0]);
    const double inv = 1.0 / d;
    cj[0] = d;
    const int rows = std::min(b_, n_ - 1 - j);  // below the diagonal, inside the matrix
    for (int r = 1; r <= rows; ++r) cj[r] *= inv;
    for (int c = 1; c <= rows; ++c) {  // column j + c: A(j + c + r, j + c) -= L(j+c+r, j) L(j+c, j)
      double* ck = &band_[static_cast<std::size_t>(j + c) * w];
      const double l = cj[c];
      const int len = rows - c;
#pragma omp simd
      for (int r = 0; r <= len; ++r) ck[r] -= cj[c + r] * l;
    }
  }
  return true;
}

void BandCholesky::solve(double* x) const {
  const auto w = static_cast<std::size_t>(b_ + 1);
  // L y = x: forward, a column at a time.
  for (int j = 0; j < n_; ++j) {
    const double* cj = &band_[static_cast<std::size_t>(j) * w];
    const double xj = x[j] / cj[0];
    x[j] = xj;
    const int rows = std::min(b_, n_ - 1 - j);
#pragma omp simd
    for (int r = 1; r <= rows; ++r) x[j + r] -= cj[r] * xj;
  }
  // L^T x = y: backward, a dot product per row of L^T (a column of L).
  for (int j = n_ - 1; j >= 0; --j) {
    const double* cj = &band_[static_cast<std::size_t>(j) * w];
    const int rows = std::min(b_, n_ - 1 - j);
    double s = 0;
    for (int r = 1; r <= rows; ++r) s += cj[r] * x[j + r];
    x[j] = (x[j] - s) / cj[0];
  }
}

}  // namespace sim
