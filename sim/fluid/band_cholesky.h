// BandCholesky: A = L L^T for a symmetric positive definite matrix with half bandwidth b
// (A(i, j) = 0 for |i - j| > b), in band storage. The gas's pressure equation on an ny x nz grid
// numbered row by row has b = ny: factorising costs n b^2 / 2 multiply-adds and no fill-in
// outside the band, so for the paper's 15 x 100 grid it beats a general sparse factorisation
// (ordering, symbolic pattern, triplet assembly) several times over.
#pragma once

#include <cstddef>
#include <vector>

namespace sim {

class BandCholesky {
 public:
  // The lower band of an n x n matrix, b + 1 values per column: column j holds A(j, j) ...
  // A(j + b, j) (entries past the last row are ignored). Fill it, then factorize().
  void resize(int n, int b);
  double& at(int i, int j) { return band_[index(i, j)]; }  // i - b <= j <= i
  int size() const { return n_; }
  int bandwidth() const { return b_; }

  // In place; false (and the factor unusable) if a pivot is not positive (the matrix is not
  // positive definite, or holds NaN).
  bool factorize();
  // x = A^-1 x, after a successful factorize().
  void solve(double* x) const;

 private:
  std::size_t index(int i, int j) const {  // column-major band (LAPACK's lower band layout)
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(b_ + 1) +
           static_cast<std::size_t>(i - j);
  }
  int n_ = 0, b_ = 0;
  std::vector<double> band_;  // L after factorize()
};

}  // namespace sim
