// The 3-D gas's void fraction and particle stencils (void_fraction.h): each particle's volume split
// between the cells its sphere overlaps by the product of the exact sphere-slab fractions in X, Y
// and Z (the grid total equals the particles' volume), eps per cell, and the trilinear stencils.
#include "sim/angles.h"
#include "sim/coupling/stencil_3d.h"
#include "sim/coupling/void_fraction.h"
#include "sim/particles/particles.h"

#include <algorithm>
#include <cmath>

namespace sim {

using namespace coupling;

namespace {

void deposit_particle(const Grid3& g, double x, double y, double z, double r, double* solid,
                      int off) {
  const double vol = 4.0 / 3.0 * kPi * r * r * r;
  double fx[8], fy[8], fz[8];
  int i1, j1, k1;
  const int i0 = slab_fractions(x, r, g.h[0], g.n[0], fx, i1);
  const int j0 = slab_fractions(y, r, g.h[1], g.n[1], fy, j1);
  const int k0 = slab_fractions(z, r, g.h[2], g.n[2], fz, k1);
  for (int k = k0; k <= k1; ++k)
    for (int j = j0; j <= j1; ++j) {
      double* row = solid + (g.cell(0, j, k) - off);
      const double vzy = vol * fz[k - k0] * fy[j - j0];
      for (int i = i0; i <= i1; ++i) row[i] += vzy * fx[i - i0];
    }
}

void deposit_all(GasState& gas, const Particles& p, int threads) {
  Gas3& g3 = gas.g3;
  const Grid3& g = g3.grid;
  const std::size_t n = p.size(), nb = blocks_of(n);
  const auto layer = static_cast<std::size_t>(g.columns());
  block_bands(gas.grid, p, gas.band_k0, gas.band_k1, threads);
  const std::size_t total = band_offsets(gas.band_k0, gas.band_k1, layer, gas.band_start);
  std::vector<double>& blk = gas.block_scratch;
  blk.assign(total, 0.0);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t b = 0; b < nb; ++b) {
    double* solid = blk.data() + gas.band_start[b];
    const int off = gas.band_k0[b] * g.columns();
    for (std::size_t i = b * kBlock; i < std::min(n, (b + 1) * kBlock); ++i)
      deposit_particle(g, p.x[i], p.y[i], p.z[i], p.radius[i], solid, off);
  }
  reduce_bands(blk, gas.band_start, gas.band_k0, gas.band_k1, 0, layer, g.n[2], g3.solid.data(),
               threads);
}

}  // namespace

void update_void_fraction_3d(GasState& gas, const Particles& p, int threads) {
  if (gas.started) gas.g3.eps_old = gas.g3.eps;
  deposit_all(gas, p, threads);
  void_fraction_from_solid(gas, gas.g3.solid, gas.g3.grid.cell_volume(), gas.g3.eps);
}

void particle_stencils_3d(GasState& gas, const Particles& p, int threads) {
  Gas3& g3 = gas.g3;
  const Grid3& g = g3.grid;
  const std::size_t n = p.size();
  Stencil3& st = g3.stencil;
  for (int a = 0; a < 3; ++a) {
    st.base[a].resize(n);
    st.wx[a].resize(n);
    st.wy[a].resize(n);
    st.wz[a].resize(n);
  }
  gas.work.eps_p.resize(n);
  gas.work.slip_p.resize(n);
  const Offsets3 oc = offsets3(g, -1);
  Offsets3 of[3];
  for (int a = 0; a < 3; ++a) of[a] = offsets3(g, a);
  const double inv_h[3] = {1.0 / g.h[0], 1.0 / g.h[1], 1.0 / g.h[2]};
  const double* ge = g3.eps.data();
  const double* pv[3] = {p.vx.data(), p.vy.data(), p.vz.data()};
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t i = 0; i < n; ++i) {
    const double x = p.x[i], y = p.y[i], z = p.z[i];
    double cwx, cwy, cwz;
    const int cb = stencil3(g, -1, inv_h, x, y, z, cwx, cwy, cwz);
    double slip2 = 0;
    for (int a = 0; a < 3; ++a) {
      double wx, wy, wz;
      const int b = stencil3(g, a, inv_h, x, y, z, wx, wy, wz);
      st.base[a][i] = b;
      st.wx[a][i] = wx;
      st.wy[a][i] = wy;
      st.wz[a][i] = wz;
      const double s = interp3(g3.vel[a].data(), b, wx, wy, wz, of[a]) - pv[a][i];
      slip2 += s * s;
    }
    gas.work.eps_p[i] = interp3(ge, cb, cwx, cwy, cwz, oc);
    gas.work.slip_p[i] = std::sqrt(slip2);
  }
}

}  // namespace sim
