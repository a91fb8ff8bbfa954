// The 3-D gas's interphase momentum exchange (interphase_force.h): c_p and c_p u_p spread to the
// x-, y- and z-faces with the trilinear weights, and the drag and pressure-gradient force on each
// particle read back with the same weights (so the drag on the gas is minus that on the particles).
#include "sim/angles.h"
#include "sim/coupling/interphase_force.h"
#include "sim/coupling/stencil_3d.h"
#include "sim/particles/particles.h"

#include <algorithm>

namespace sim {

using namespace coupling;

void drag_to_faces_3d(GasState& gas, const Particles& p, int threads) {
  Gas3& g3 = gas.g3;
  const Grid3& g = g3.grid;
  const std::size_t n = p.size(), nb = blocks_of(n);
  const Stencil3& st = g3.stencil;
  const std::vector<double>& cp = p.scratch;
  // A face row (one k) of each axis: (nx+1) ny, nx (ny+1), nx ny faces. A band stacks k, m per
  // axis: k_x, m_x, k_y, m_y, k_z, m_z.
  std::size_t len[3], lead[6];
  for (int a = 0; a < 3; ++a)
    len[a] =
        static_cast<std::size_t>(g.n[0] + (a == 0)) * static_cast<std::size_t>(g.n[1] + (a == 1));
  lead[0] = 0;
  for (int q = 1; q < 6; ++q) lead[q] = lead[q - 1] + len[(q - 1) / 2];
  const std::size_t row = lead[5] + len[2];
  const std::size_t total = band_offsets(gas.band_k0, gas.band_k1, row, gas.band_start);
  std::vector<double>& blk = gas.block_scratch;
  blk.assign(total, 0.0);
  Offsets3 of[3];
  for (int a = 0; a < 3; ++a) of[a] = offsets3(g, a);
  const double inv_vc = 1.0 / g.cell_volume();
  const double* pv[3] = {p.vx.data(), p.vy.data(), p.vz.data()};
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t b = 0; b < nb; ++b) {
    const int k0 = gas.band_k0[b];
    const auto rows = static_cast<std::size_t>(gas.band_k1[b] - k0 + 1);
    double* band = blk.data() + gas.band_start[b];
    for (int a = 0; a < 3; ++a) {
      double* kf = band + rows * lead[2 * a];
      double* mf = band + rows * lead[2 * a + 1];
      const int off = k0 * static_cast<int>(len[a]);  // global face index -> band index
      for (std::size_t i = b * kBlock; i < std::min(n, (b + 1) * kBlock); ++i) {
        const double c = cp[i] * inv_vc;
        const int base = st.base[a][i] - off;
        spread3(kf, base, st.wx[a][i], st.wy[a][i], st.wz[a][i], of[a], c);
        spread3(mf, base, st.wx[a][i], st.wy[a][i], st.wz[a][i], of[a], c * pv[a][i]);
      }
    }
  }
  const auto& s = gas.band_start;
  for (int a = 0; a < 3; ++a) {
    const int rows = g.n[2] + (a == 2);
    reduce_bands(blk, s, gas.band_k0, gas.band_k1, lead[2 * a], len[a], rows, g3.k[a].data(),
                 threads);
    reduce_bands(blk, s, gas.band_k0, gas.band_k1, lead[2 * a + 1], len[a], rows, g3.m[a].data(),
                 threads);
  }
}

void interior_pressure_gradient_3d(GasState& gas) {
  Gas3& g3 = gas.g3;
  const Grid3& g = g3.grid;
  for (int a = 0; a < 3; ++a) {
    const int m0 = g.n[0] + (a == 0), m1 = g.n[1] + (a == 1), m2 = g.n[2] + (a == 2);
    std::vector<double>& gp = g3.work.gp[a];
    for (int k = 0; k < m2; ++k)
      for (int j = 0; j < m1; ++j)
        for (int i = 0; i < m0; ++i) {
          const int q[3] = {i, j, k};
          if (q[a] == 0 || q[a] == g.n[a]) continue;  // walls, inlet, outlet: set elsewhere
          int lo[3] = {i, j, k};
          lo[a] -= 1;
          gp[static_cast<std::size_t>(g.face(a, i, j, k))] =
              (g3.p[static_cast<std::size_t>(g.cell(i, j, k))] -
               g3.p[static_cast<std::size_t>(g.cell(lo[0], lo[1], lo[2]))]) /
              g.h[a];
        }
  }
}

void force_on_particles_3d(GasState& gas, Particles& p, int threads) {
  Gas3& g3 = gas.g3;
  const Grid3& g = g3.grid;
  const std::size_t n = p.size();
  const Stencil3& st = g3.stencil;
  if (p.ext_fx.size() != n) {
    p.ext_fx.assign(n, 0.0);
    p.ext_fy.assign(n, 0.0);
    p.ext_fz.assign(n, 0.0);
  }
  Offsets3 of[3];
  for (int a = 0; a < 3; ++a) of[a] = offsets3(g, a);
  const double* c = p.scratch.data();
  const double* pv[3] = {p.vx.data(), p.vy.data(), p.vz.data()};
  double* ext[3] = {p.ext_fx.data(), p.ext_fy.data(), p.ext_fz.data()};
  double drag[3] = {0, 0, 0};
  for (int a = 0; a < 3; ++a) {
    const double* u = g3.vel[a].data();
    const double* gp = g3.work.gp[a].data();
    const int* base = st.base[a].data();
    const double* wx = st.wx[a].data();
    const double* wy = st.wy[a].data();
    const double* wz = st.wz[a].data();
    double* f_out = ext[a];
    const double* v = pv[a];
    double total = 0;
#pragma omp parallel for simd schedule(static) num_threads(threads) reduction(+ : total)
    for (std::size_t i = 0; i < n; ++i) {
      const double gu = interp3(u, base[i], wx[i], wy[i], wz[i], of[a]);
      const double dp = interp3(gp, base[i], wx[i], wy[i], wz[i], of[a]);
      const double r = p.radius[i];
      const double vol = 4.0 / 3.0 * kPi * r * r * r;
      const double f = c[i] * (gu - v[i]);
      total += f;
      f_out[i] = f - vol * dp;
    }
    drag[a] = total;
  }
  gas.stats.drag_x = drag[0];
  gas.stats.drag_y = drag[1];
  gas.stats.drag_z = drag[2];
}

}  // namespace sim
