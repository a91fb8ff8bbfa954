#include "sim/fluid/multigrid.h"

#include <algorithm>
#include <stdexcept>

namespace sim {

namespace {

// The coarse index of fine index i along an axis of n cells (merged in pairs when n > 1).
inline int coarse_of(int i, int n) { return n > 1 ? i / 2 : i; }

// One Gauss-Seidel sweep on a level, forward (c = 0, 1, ...) or backward.
template <class L>
void sweep(L& v, bool forward) {
  const int nx = v.n[0], ny = v.n[1], nz = v.n[2];
  const int sy = nx, sz = nx * ny, nc = nx * ny * nz;
  const double* ux = v.up[0].data();
  const double* uy = v.up[1].data();
  const double* uz = v.up[2].data();
  double* x = v.x.data();
  const double* b = v.b.data();
  for (int t = 0; t < nc; ++t) {
    const int c = forward ? t : nc - 1 - t;
    const int i = c % nx, j = (c / nx) % ny, k = c / sz;
    double s = b[c];
    if (i + 1 < nx) s -= ux[c] * x[c + 1];
    if (i > 0) s -= ux[c - 1] * x[c - 1];
    if (j + 1 < ny) s -= uy[c] * x[c + sy];
    if (j > 0) s -= uy[c - sy] * x[c - sy];
    if (k + 1 < nz) s -= uz[c] * x[c + sz];
    if (k > 0) s -= uz[c - sz] * x[c - sz];
    x[c] = s / v.diag[static_cast<std::size_t>(c)];
  }
}

// r = b - A x on a level.
template <class L>
void residual(L& v) {
  const int nx = v.n[0], ny = v.n[1], nz = v.n[2];
  const int sy = nx, sz = nx * ny;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int c = (k * ny + j) * nx + i;
        const auto u = static_cast<std::size_t>(c);
        double s = v.diag[u] * v.x[u];
        if (i + 1 < nx) s += v.up[0][u] * v.x[u + 1];
        if (i > 0) s += v.up[0][u - 1] * v.x[u - 1];
        if (j + 1 < ny) s += v.up[1][u] * v.x[u + static_cast<std::size_t>(sy)];
        if (j > 0) s += v.up[1][u - static_cast<std::size_t>(sy)] * v.x[u - sy];
        if (k + 1 < nz) s += v.up[2][u] * v.x[u + static_cast<std::size_t>(sz)];
        if (k > 0) s += v.up[2][u - static_cast<std::size_t>(sz)] * v.x[u - sz];
        v.r[u] = v.b[u] - s;
      }
}

}  // namespace

void Multigrid::build(const std::vector<double>& diag, const std::vector<double> (&up)[3],
                      const int n[3]) {
  levels_.resize(1);
  Level& fine = levels_[0];
  for (int a = 0; a < 3; ++a) fine.n[a] = n[a];
  fine.diag = diag;
  for (int a = 0; a < 3; ++a) fine.up[a] = up[a];
  while (levels_.back().cells() > kCoarsest) {
    const Level& f = levels_.back();
    Level c;
    for (int a = 0; a < 3; ++a) c.n[a] = f.n[a] > 1 ? (f.n[a] + 1) / 2 : 1;
    if (c.cells() == f.cells()) break;
    const auto nc = static_cast<std::size_t>(c.cells());
    c.diag.assign(nc, 0.0);
    for (auto& u : c.up) u.assign(nc, 0.0);
    for (int k = 0; k < f.n[2]; ++k)
      for (int j = 0; j < f.n[1]; ++j)
        for (int i = 0; i < f.n[0]; ++i) {
          const int q[3] = {i, j, k};
          const auto fc = static_cast<std::size_t>((k * f.n[1] + j) * f.n[0] + i);
          int cq[3];
          for (int a = 0; a < 3; ++a) cq[a] = coarse_of(q[a], f.n[a]);
          const auto cc = static_cast<std::size_t>((cq[2] * c.n[1] + cq[1]) * c.n[0] + cq[0]);
          c.diag[cc] += f.diag[fc];
          for (int a = 0; a < 3; ++a) {
            if (q[a] + 1 >= f.n[a]) continue;
            const double coupling = f.up[a][fc];
            if (coarse_of(q[a] + 1, f.n[a]) == cq[a])
              c.diag[cc] += 2.0 * coupling;  // inside one aggregate
            else
              c.up[a][cc] += coupling;
          }
        }
    levels_.push_back(std::move(c));
  }
  for (Level& v : levels_) {
    const auto cells = static_cast<std::size_t>(v.cells());
    v.x.assign(cells, 0.0);
    v.b.assign(cells, 0.0);
    v.r.assign(cells, 0.0);
  }
  // The coarsest level, factorised (half bandwidth one layer).
  const Level& last = levels_.back();
  const int nc = last.cells(), row = last.n[0], layer = last.n[0] * last.n[1];
  coarse_.resize(nc, layer);
  for (int c = 0; c < nc; ++c) {
    const auto u = static_cast<std::size_t>(c);
    coarse_.at(c, c) = last.diag[u];
    if (c % row != 0) coarse_.at(c, c - 1) = last.up[0][u - 1];
    if (c >= row && (c / row) % last.n[1] != 0) coarse_.at(c, c - row) = last.up[1][u - row];
    if (c >= layer) coarse_.at(c, c - layer) = last.up[2][static_cast<std::size_t>(c - layer)];
  }
  if (!coarse_.factorize())
    throw std::runtime_error(
        "gas: the coarse pressure matrix is not positive definite (NaN in the state?)");
}

void Multigrid::cycle(std::size_t l) {
  Level& v = levels_[l];
  if (l + 1 == levels_.size()) {
    v.x = v.b;
    coarse_.solve(v.x.data());
    return;
  }
  std::fill(v.x.begin(), v.x.end(), 0.0);
  sweep(v, true);
  residual(v);
  Level& c = levels_[l + 1];
  std::fill(c.b.begin(), c.b.end(), 0.0);
  for (int k = 0; k < v.n[2]; ++k)
    for (int j = 0; j < v.n[1]; ++j)
      for (int i = 0; i < v.n[0]; ++i) {
        const auto cc = static_cast<std::size_t>(
            (coarse_of(k, v.n[2]) * c.n[1] + coarse_of(j, v.n[1])) * c.n[0] + coarse_of(i, v.n[0]));
        c.b[cc] += v.r[static_cast<std::size_t>((k * v.n[1] + j) * v.n[0] + i)];
      }
  cycle(l + 1);
  for (int k = 0; k < v.n[2]; ++k)
    for (int j = 0; j < v.n[1]; ++j)
      for (int i = 0; i < v.n[0]; ++i) {
        const auto cc = static_cast<std::size_t>(
            (coarse_of(k, v.n[2]) * c.n[1] + coarse_of(j, v.n[1])) * c.n[0] + coarse_of(i, v.n[0]));
        v.x[static_cast<std::size_t>((k * v.n[1] + j) * v.n[0] + i)] += c.x[cc];
      }
  sweep(v, false);
}

void Multigrid::apply(const double* r, double* z) {
  Level& fine = levels_[0];
  fine.b.assign(r, r + fine.cells());
  cycle(0);
  std::copy(fine.x.begin(), fine.x.end(), z);
}

}  // namespace sim
