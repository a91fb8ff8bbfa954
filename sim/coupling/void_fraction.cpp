#include "sim/coupling/void_fraction.h"

#include "sim/angles.h"
#include "sim/coupling/stencil.h"
#include "sim/particles/particles.h"

#include <algorithm>
#include <cmath>

namespace sim {

using namespace coupling;

namespace {

void deposit_particle(const GasGrid& g, double y, double z, double r, double* solid, int off) {
  const double vol = 4.0 / 3.0 * kPi * r * r * r;
  double fy[8], fz[8];
  int j1, k1;
  const int j0 = slab_fractions(y, r, g.dy, g.ny, fy, j1);
  const int k0 = slab_fractions(z, r, g.dz, g.nz, fz, k1);
  for (int k = k0; k <= k1; ++k) {
    double* row = solid + (g.cell(0, k) - off);
    const double vz = vol * fz[k - k0];
    for (int j = j0; j <= j1; ++j) row[j] += vz * fy[j - j0];
  }
}

// deposit_particle for spheres no wider than a cell (2 r <= dy, dz), n of them from index i0: each
// overlaps at most two cells each way, so a fixed 2 x 2 stencil gives the same sums (the second
// cell gets exactly 0 when the sphere does not reach it, 1 - 1 in F). The stencils are worked out
// in a vector loop, then added in particle order.
void deposit_small(const GasGrid& g, const double* __restrict py, const double* __restrict pz,
                   const double* __restrict pr, std::size_t i0, std::size_t n, double* solid,
                   int off) {
  const double inv_dy = 1.0 / g.dy, inv_dz = 1.0 / g.dz, dy = g.dy, dz = g.dz;
  const int ny = g.ny, nz = g.nz;
  int c00[kBlock], cj[kBlock], ck[kBlock];  // cell of the lower corner (band index), steps
  double w00[kBlock], w01[kBlock], w10[kBlock], w11[kBlock];
#pragma omp simd
  for (std::size_t q = 0; q < n; ++q) {
    const std::size_t i = i0 + q;
    const double y = py[i], z = pz[i], r = pr[i], inv_r = 1.0 / r;
    const double vol = 4.0 / 3.0 * kPi * r * r * r;
    const int j0 = std::min(std::max(static_cast<int>(std::floor((y - r) * inv_dy)), 0), ny - 1);
    const int k0 = std::min(std::max(static_cast<int>(std::floor((z - r) * inv_dz)), 0), nz - 1);
    const bool j_in = j0 + 1 < ny, k_in = k0 + 1 < nz;  // else the last cell takes it all
    const double fy0 = j_in ? sphere_below((j0 + 1) * dy - y, inv_r) : 1.0;
    const double fz0 = k_in ? sphere_below((k0 + 1) * dz - z, inv_r) : 1.0;
    const double v0 = vol * fz0, v1 = vol * (1.0 - fz0);
    c00[q] = k0 * ny + j0 - off;
    cj[q] = j_in ? 1 : 0;
    ck[q] = k_in ? ny : 0;
    w00[q] = v0 * fy0;
    w01[q] = v0 * (1.0 - fy0);
    w10[q] = v1 * fy0;
    w11[q] = v1 * (1.0 - fy0);
  }
  for (std::size_t q = 0; q < n; ++q) {
    double* c = solid + c00[q];
    c[0] += w00[q];
    c[cj[q]] += w01[q];
    c[ck[q]] += w10[q];
    c[ck[q] + cj[q]] += w11[q];
  }
}

// Solid volume per cell (gas.solid), summed per block band; also sets the blocks' bands
// (gas.band_k0, band_k1), which the spread of the drag coefficients reuses.
void deposit_all(GasState& gas, const Particles& p, int threads) {
  const GasGrid& g = gas.grid;
  const std::size_t n = p.size(), nb = blocks_of(n);
  const auto row = static_cast<std::size_t>(g.ny);
  block_bands(g, p, gas.band_k0, gas.band_k1, threads);
  const std::size_t total = band_offsets(gas.band_k0, gas.band_k1, row, gas.band_start);
  std::vector<double>& blk = gas.block_scratch;
  blk.assign(total, 0.0);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t b = 0; b < nb; ++b) {
    double* solid = blk.data() + gas.band_start[b];
    const int off = gas.band_k0[b] * g.ny;
    const std::size_t i0 = b * kBlock, i1 = std::min(n, (b + 1) * kBlock);
    double rmax = 0;
    for (std::size_t i = i0; i < i1; ++i) rmax = std::max(rmax, p.radius[i]);
    if (2.0 * rmax <= std::min(g.dy, g.dz)) {
      deposit_small(g, p.y.data(), p.z.data(), p.radius.data(), i0, i1 - i0, solid, off);
    } else {
      for (std::size_t i = i0; i < i1; ++i)
        deposit_particle(g, p.y[i], p.z[i], p.radius[i], solid, off);
    }
  }
  reduce_bands(blk, gas.band_start, gas.band_k0, gas.band_k1, 0, row, g.nz, gas.solid.data(),
               threads);
}

}  // namespace

void void_fraction_from_solid(GasState& gas, const std::vector<double>& solid, double cell_volume,
                              std::vector<double>& eps) {
  gas.stats.floor_cells = 0;
  double sum = 0, mn = 1;
  for (std::size_t c = 0; c < solid.size(); ++c) {
    double e = 1.0 - solid[c] / cell_volume;
    if (e < gas.eps_floor) {
      e = gas.eps_floor;
      ++gas.stats.floor_cells;
    }
    eps[c] = e;
    sum += e;
    mn = std::min(mn, e);
  }
  gas.stats.floor_events += gas.stats.floor_cells;
  gas.stats.eps_mean = sum / static_cast<double>(solid.size());
  gas.stats.eps_min = mn;
}

void update_void_fraction(GasState& gas, const Particles& p, int threads) {
  if (gas.started) gas.eps_old = gas.eps;
  deposit_all(gas, p, threads);
  void_fraction_from_solid(gas, gas.solid, gas.grid.cell_volume(), gas.eps);
}

void deposit_solid_volume(GasState& gas, const Particles& p) {
  deposit_all(gas, p, 1);
  void_fraction_from_solid(gas, gas.solid, gas.grid.cell_volume(), gas.eps);
}

void particle_stencils(GasState& gas, const Particles& p, int threads) {
  const GasGrid& g = gas.grid;
  const std::size_t n = p.size();
  const Offsets oc = cell_offsets(g), ov = vface_offsets(g), ow = wface_offsets(g);
  ParticleStencil& st = gas.stencil;
  for (auto* a : {&st.v_base, &st.w_base}) a->resize(n);
  for (auto* a : {&st.v_wy, &st.v_wz, &st.w_wy, &st.w_wz}) a->resize(n);
  gas.work.eps_p.resize(n);
  gas.work.slip_p.resize(n);
  // One vector loop: the stencils, then the void fraction and the slip at each particle.
  int* __restrict vbase = st.v_base.data();
  int* __restrict wbase = st.w_base.data();
  double* __restrict v_wy = st.v_wy.data();
  double* __restrict v_wz = st.v_wz.data();
  double* __restrict w_wy = st.w_wy.data();
  double* __restrict w_wz = st.w_wz.data();
  double* __restrict eps_p = gas.work.eps_p.data();
  double* __restrict slip_p = gas.work.slip_p.data();
  const double* __restrict py = p.y.data();
  const double* __restrict pz = p.z.data();
  const double* __restrict pvx = p.vx.data();
  const double* __restrict pvy = p.vy.data();
  const double* __restrict pvz = p.vz.data();
  const double* __restrict ge = gas.eps.data();
  const double* __restrict gv = gas.v.data();
  const double* __restrict gw = gas.w.data();
  const double inv_dy = 1.0 / g.dy, inv_dz = 1.0 / g.dz;
#pragma omp parallel for simd schedule(static) num_threads(threads)
  for (std::size_t i = 0; i < n; ++i) {
    int cb, vb, wb;
    double cwy, cwz, vwy, vwz, wwy, wwz;
    stencils(g, inv_dy, inv_dz, py[i], pz[i], cb, cwy, cwz, vb, vwy, vwz, wb, wwy, wwz);
    vbase[i] = vb;
    v_wy[i] = vwy;
    v_wz[i] = vwz;
    wbase[i] = wb;
    w_wy[i] = wwy;
    w_wz[i] = wwz;
    const double eps = interp(ge, cb, cwy, cwz, oc);
    const double gy = interp(gv, vb, vwy, vwz, ov);
    const double gz = interp(gw, wb, wwy, wwz, ow);
    const double sx = pvx[i], sy = gy - pvy[i], sz = gz - pvz[i];
    eps_p[i] = eps;
    slip_p[i] = std::sqrt(sx * sx + sy * sy + sz * sz);
  }
}

}  // namespace sim
