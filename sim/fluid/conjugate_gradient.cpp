#include "sim/fluid/conjugate_gradient.h"

#include <algorithm>
#include <cmath>

namespace sim {

namespace {

// y = A x on the 7-point stencil: y_c = diag_c x_c + sum over the six neighbours of the coupling.
void apply(const PressureSystem3& A, const Grid3& g, const double* x, double* y, int threads) {
  const int nx = g.n[0], ny = g.n[1], nz = g.n[2];
  const int sx = 1, sy = nx, sz = nx * ny;
  const double* ux = A.up[0].data();
  const double* uy = A.up[1].data();
  const double* uz = A.up[2].data();
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int c = g.cell(i, j, k);
        double s = A.diag[static_cast<std::size_t>(c)] * x[c];
        if (i + 1 < nx) s += ux[c] * x[c + sx];
        if (i > 0) s += ux[c - sx] * x[c - sx];
        if (j + 1 < ny) s += uy[c] * x[c + sy];
        if (j > 0) s += uy[c - sy] * x[c - sy];
        if (k + 1 < nz) s += uz[c] * x[c + sz];
        if (k > 0) s += uz[c - sz] * x[c - sz];
        y[c] = s;
      }
}

// sum a_c b_c, per layer then the layers in order (the same bits for any thread count).
double dot(const double* a, const double* b, const Grid3& g, std::vector<double>& layer_sums,
           int threads) {
  const int nz = g.n[2], layer = g.columns();
  layer_sums.resize(static_cast<std::size_t>(nz));
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int k = 0; k < nz; ++k) {
    double s = 0;
    const int c0 = k * layer;
    for (int c = c0; c < c0 + layer; ++c) s += a[c] * b[c];
    layer_sums[static_cast<std::size_t>(k)] = s;
  }
  double total = 0;
  for (double s : layer_sums) total += s;
  return total;
}

double max_abs(const std::vector<double>& a) {
  double m = 0;
  for (double v : a) m = std::max(m, std::fabs(v));
  return m;
}

}  // namespace

CgResult conjugate_gradient(PressureSystem3& A, const Grid3& g, std::vector<double>& x,
                            double tolerance, int max_iterations, int threads) {
  const auto n = static_cast<std::size_t>(g.cells());
  std::vector<double>&r = A.r, &z = A.z, &d = A.d, &q = A.q;
  for (auto* v : {&r, &z, &d, &q}) v->resize(n);
  apply(A, g, x.data(), q.data(), threads);
  for (std::size_t c = 0; c < n; ++c) r[c] = A.rhs[c] - q[c];
  CgResult result;
  result.residual = max_abs(r);
  if (result.residual <= tolerance) {
    result.converged = true;
    return result;
  }
  A.multigrid.build(A.diag, A.up, g.n);
  A.multigrid.apply(r.data(), z.data());
  d = z;
  double rz = dot(r.data(), z.data(), g, A.layer_sums, threads);
  for (int it = 1; it <= max_iterations; ++it) {
    apply(A, g, d.data(), q.data(), threads);
    const double alpha = rz / dot(d.data(), q.data(), g, A.layer_sums, threads);
    double worst = 0;
    for (std::size_t c = 0; c < n; ++c) {
      x[c] += alpha * d[c];
      r[c] -= alpha * q[c];
      worst = std::max(worst, std::fabs(r[c]));
    }
    result.iterations = it;
    result.residual = worst;
    if (!std::isfinite(worst)) return result;
    if (worst <= tolerance) {
      result.converged = true;
      return result;
    }
    A.multigrid.apply(r.data(), z.data());
    const double rz_new = dot(r.data(), z.data(), g, A.layer_sums, threads);
    const double beta = rz_new / rz;
    rz = rz_new;
    for (std::size_t c = 0; c < n; ++c) d[c] = z[c] + beta * d[c];
  }
  return result;
}

}  // namespace sim
