// Internal to the gas stages (docs/model.md section 3, coupling): the bilinear stencils that take
// grid values to a particle and spread particle values back to the grid with the same weights, and
// the per-block bands in which the per-particle sums are accumulated in a fixed order. Inline:
// the per-particle loops must vectorise.
#pragma once

#include "sim/fluid/gas_state.h"
#include "sim/particles/particles.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace sim::coupling {

// Fraction of a sphere's volume below the plane at signed distance t from its centre (inv_r =
// 1/r). Branch-free (min/max), so that the per-particle loops vectorise.
inline double sphere_below(double t, double inv_r) {
  const double s = std::min(1.0, std::max(-1.0, t * inv_r));
  return 0.5 + 0.75 * s - 0.25 * s * s * s;
}

// The fractions of a sphere (centre c, radius r) in the cells [i h, (i+1) h) of one axis of n
// cells: F(face i+1) - F(face i) in each cell it overlaps (at most 8), the outermost of them taking
// what lies beyond (walls included), so they sum to 1 exactly. Returns the first cell, `last` the
// last.
inline int slab_fractions(double c, double r, double h, int n, double f[8], int& last) {
  const double inv_h = 1.0 / h, inv_r = 1.0 / r;
  const int first = std::clamp(static_cast<int>(std::floor((c - r) * inv_h)), 0, n - 1);
  last = std::min(std::clamp(static_cast<int>(std::floor((c + r) * inv_h)), 0, n - 1), first + 7);
  double below = 0;
  for (int i = first; i < last; ++i) {
    const double v = sphere_below((i + 1) * h - c, inv_r);
    f[i - first] = v - below;
    below = v;
  }
  f[last - first] = 1.0 - below;
  return first;
}

// Bilinear stencil on a lattice with nodes at (i + shift) h, i = 0..n-1 (inv_h = 1/h): base node
// and the weight of the upper one. Outside the nodes the value is held constant; a lattice of one
// node gives weight 0. Branch-free.
inline void lattice(double x, double inv_h, double shift, int n, int& base, double& wt) {
  const double s = x * inv_h - shift;
  const int b = std::min(std::max(static_cast<int>(std::floor(s)), 0), std::max(n - 2, 0));
  base = b;
  wt = n < 2 ? 0.0 : std::min(1.0, std::max(0.0, s - b));
}

// Per-face-type lattice offsets of the upper neighbours (0 where the lattice is one node wide).
struct Offsets {
  int oy, oz;
};

inline double interp(const double* a, int base, double wy, double wz, Offsets o) {
  return (1 - wy) * (1 - wz) * a[base] + wy * (1 - wz) * a[base + o.oy] +
         (1 - wy) * wz * a[base + o.oz] + wy * wz * a[base + o.oy + o.oz];
}

inline void spread(double* a, int base, double wy, double wz, Offsets o, double q) {
  a[base] += (1 - wy) * (1 - wz) * q;
  a[base + o.oy] += wy * (1 - wz) * q;
  a[base + o.oz] += (1 - wy) * wz * q;
  a[base + o.oy + o.oz] += wy * wz * q;
}

inline Offsets cell_offsets(const GasGrid& g) { return {g.ny > 1 ? 1 : 0, g.nz > 1 ? g.ny : 0}; }
inline Offsets vface_offsets(const GasGrid& g) { return {1, g.nz > 1 ? g.ny + 1 : 0}; }
inline Offsets wface_offsets(const GasGrid& g) { return {g.ny > 1 ? 1 : 0, g.ny}; }

// The three bilinear stencils of a point: cells, y-faces, z-faces (base index, upper weights).
inline void stencils(const GasGrid& g, double inv_dy, double inv_dz, double y, double z, int& cb,
                     double& cwy, double& cwz, int& vb, double& vwy, double& vwz, int& wb,
                     double& wwy, double& wwz) {
  int jy, kz;
  // Cells: nodes at ((j + 1/2) dy, (k + 1/2) dz).
  lattice(y, inv_dy, 0.5, g.ny, jy, cwy);
  lattice(z, inv_dz, 0.5, g.nz, kz, cwz);
  cb = g.cell(jy, kz);
  // y-faces: nodes at (j dy, (k + 1/2) dz), j = 0..ny.
  lattice(y, inv_dy, 0.0, g.ny + 1, jy, vwy);
  lattice(z, inv_dz, 0.5, g.nz, kz, vwz);
  vb = g.vface(jy, kz);
  // z-faces: nodes at ((j + 1/2) dy, k dz), k = 0..nz.
  lattice(y, inv_dy, 0.5, g.ny, jy, wwy);
  lattice(z, inv_dz, 0.0, g.nz + 1, kz, wwz);
  wb = g.wface(jy, kz);
}

// Deposits are summed per block of kBlock particles into the block's own band of grid rows (the
// DEM keeps particles sorted by cell, z slowest, so a block covers a few rows), then each row adds
// the bands that cover it in block order: parallel, and the same bits for any thread count.
inline constexpr std::size_t kBlock = 1024;

inline std::size_t blocks_of(std::size_t n) { return (n + kBlock - 1) / kBlock; }

// Rows [k0, k1] (0..nz, covering cells, y-face rows and z-face rows) touched by each block.
inline void block_bands(const GasGrid& g, const Particles& p, std::vector<int>& k0,
                        std::vector<int>& k1, int threads) {
  const std::size_t n = p.size(), nb = blocks_of(n);
  k0.resize(nb);
  k1.resize(nb);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t b = 0; b < nb; ++b) {
    double lo = 1e300, hi = -1e300;
    for (std::size_t i = b * kBlock; i < std::min(n, (b + 1) * kBlock); ++i) {
      lo = std::min(lo, p.z[i] - p.radius[i]);
      hi = std::max(hi, p.z[i] + p.radius[i]);
    }
    k0[b] = std::clamp(static_cast<int>(std::floor(lo / g.dz)) - 1, 0, g.nz);
    k1[b] = std::clamp(static_cast<int>(std::floor(hi / g.dz)) + 1, 0, g.nz);
  }
}

// Start of each block's band in a buffer with row_len values per row.
inline std::size_t band_offsets(const std::vector<int>& k0, const std::vector<int>& k1,
                                std::size_t row_len, std::vector<std::size_t>& start) {
  start.resize(k0.size() + 1);
  start[0] = 0;
  for (std::size_t b = 0; b < k0.size(); ++b)
    start[b + 1] = start[b] + static_cast<std::size_t>(k1[b] - k0[b] + 1) * row_len;
  return start.back();
}

// A block's band stacks its quantities: quantity Q (rows of cols values) starts after the earlier
// ones, lead = the summed row length of those (so at lead * band rows into the band).
// out[k][q] = sum over the blocks covering row k, in block order, of that quantity's value.
inline void reduce_bands(const std::vector<double>& band, const std::vector<std::size_t>& start,
                         const std::vector<int>& k0, const std::vector<int>& k1, std::size_t lead,
                         std::size_t cols, int rows, double* out, int threads) {
  const std::size_t nb = k0.size();
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int k = 0; k < rows; ++k) {
    double* dst = out + static_cast<std::size_t>(k) * cols;
    for (std::size_t q = 0; q < cols; ++q) dst[q] = 0.0;
    for (std::size_t b = 0; b < nb; ++b) {
      if (k < k0[b] || k > k1[b]) continue;
      const auto band_rows = static_cast<std::size_t>(k1[b] - k0[b] + 1);
      const double* src =
          band.data() + start[b] + band_rows * lead + static_cast<std::size_t>(k - k0[b]) * cols;
      for (std::size_t q = 0; q < cols; ++q) dst[q] += src[q];
    }
  }
}

}  // namespace sim::coupling
