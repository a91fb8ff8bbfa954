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
  // The lower band of an n x n matrix, b + 1 values per row: row i holds A(i, i - b) ... A(i, i)
  // (entries before column 0 are ignored). Fill it, then factorize().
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
  std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(i) * static_cast<std::size_t>(b_ + 1) +
           static_cast<std::size_t>(j - i + b_);
  }
  // Row i as an array over the column index: row(i)[j] = L(i, j) for i - b <= j <= i.
  double* row(int i) { return band_.data() + static_cast<std::size_t>(i) * b_ + b_; }
  const double* row(int i) const { return band_.data() + static_cast<std::size_t>(i) * b_ + b_; }
  int n_ = 0, b_ = 0;
  std::vector<double> band_;  // L after factorize()
};

}  // namespace sim
