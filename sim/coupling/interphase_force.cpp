#include "sim/coupling/interphase_force.h"

#include "sim/angles.h"
#include "sim/coupling/drag_model.h"
#include "sim/coupling/stencil.h"
#include "sim/particles/particles.h"

#include <algorithm>
#include <cmath>

namespace sim {

using namespace coupling;

void drag_coefficients(GasState& gas, Particles& p, int threads) {
  const std::size_t n = p.size();
  std::vector<double>& cp = p.scratch;  // c_p per particle
  cp.resize(n);
  // Not a vector loop: drag_beta branches between Ergun and Wen-Yu and calls pow in dilute cells.
  const DragParameters drag = gas.drag;
  const double* __restrict eps_p = gas.work.eps_p.data();
  const double* __restrict slip_p = gas.work.slip_p.data();
  const double* __restrict pr = p.radius.data();
  double* __restrict c = cp.data();
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t i = 0; i < n; ++i) {
    const double r = pr[i], eps = eps_p[i];
    const double vol = 4.0 / 3.0 * kPi * r * r * r;
    c[i] = vol * drag_beta(drag, eps, slip_p[i]) / std::max(1.0 - eps, 1e-6);
  }
}

void drag_to_faces(GasState& gas, const Particles& p, int threads) {
  const GasGrid& g = gas.grid;
  const int ny = g.ny, nz = g.nz;
  const std::size_t n = p.size(), nb = blocks_of(n);
  const Offsets ov = vface_offsets(g), ow = wface_offsets(g);
  const ParticleStencil& st = gas.stencil;
  const std::vector<double>& cp = p.scratch;
  const auto nv = static_cast<std::size_t>(ny + 1), nw = static_cast<std::size_t>(ny);
  const std::size_t row = 2 * nv + 2 * nw;  // a band stacks kv, mv (nv per row), kw, mw (nw)
  const std::size_t total = band_offsets(gas.band_k0, gas.band_k1, row, gas.band_start);
  std::vector<double>& blk = gas.block_scratch;
  blk.assign(total, 0.0);
  const double inv_vc = 1.0 / g.cell_volume();
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t b = 0; b < nb; ++b) {
    const int k0 = gas.band_k0[b];
    const auto rows = static_cast<std::size_t>(gas.band_k1[b] - k0 + 1);
    double* kv = blk.data() + gas.band_start[b];
    double* mv = kv + rows * nv;
    double* kw = mv + rows * nv;
    double* mw = kw + rows * nw;
    const int ov_off = k0 * (ny + 1), ow_off = k0 * ny;  // global face index -> band index
    const int* __restrict vbase = st.v_base.data();
    const int* __restrict wbase = st.w_base.data();
    const double* __restrict v_wy = st.v_wy.data();
    const double* __restrict v_wz = st.v_wz.data();
    const double* __restrict w_wy = st.w_wy.data();
    const double* __restrict w_wz = st.w_wz.data();
    const double* __restrict pvy = p.vy.data();
    const double* __restrict pvz = p.vz.data();
    for (std::size_t i = b * kBlock; i < std::min(n, (b + 1) * kBlock); ++i) {
      const double c = cp[i] * inv_vc;
      spread(kv, vbase[i] - ov_off, v_wy[i], v_wz[i], ov, c);
      spread(mv, vbase[i] - ov_off, v_wy[i], v_wz[i], ov, c * pvy[i]);
      spread(kw, wbase[i] - ow_off, w_wy[i], w_wz[i], ow, c);
      spread(mw, wbase[i] - ow_off, w_wy[i], w_wz[i], ow, c * pvz[i]);
    }
  }
  const auto& s = gas.band_start;
  const auto& b0 = gas.band_k0;
  const auto& b1 = gas.band_k1;
  reduce_bands(blk, s, b0, b1, 0, nv, nz, gas.kv.data(), threads);
  reduce_bands(blk, s, b0, b1, nv, nv, nz, gas.mv.data(), threads);
  reduce_bands(blk, s, b0, b1, 2 * nv, nw, nz + 1, gas.kw.data(), threads);
  reduce_bands(blk, s, b0, b1, 2 * nv + nw, nw, nz + 1, gas.mw.data(), threads);
}

void interior_pressure_gradient(GasState& gas) {
  const GasGrid& g = gas.grid;
  const int ny = g.ny, nz = g.nz;
  const double dy = g.dy, dz = g.dz;
  auto P = [&](int j, int k) { return gas.p[static_cast<std::size_t>(g.cell(j, k))]; };
  std::vector<double>& gpy = gas.work.gpy;  // zero on the wall faces, never written there
  std::vector<double>& gpz = gas.work.gpz;
  for (int k = 0; k < nz; ++k)
    for (int j = 1; j < ny; ++j)
      gpy[static_cast<std::size_t>(g.vface(j, k))] = (P(j, k) - P(j - 1, k)) / dy;
  for (int j = 0; j < ny; ++j)
    for (int k = 1; k < nz; ++k)
      gpz[static_cast<std::size_t>(g.wface(j, k))] = (P(j, k) - P(j, k - 1)) / dz;
}

ParticleForceSlots force_slots(Particles& p) {
  const std::size_t n = p.size();
  if (p.ext_fx.size() != n) {
    p.ext_fx.assign(n, 0.0);
    p.ext_fy.assign(n, 0.0);
    p.ext_fz.assign(n, 0.0);
  }
  return {n,
          p.vx.data(),
          p.vy.data(),
          p.vz.data(),
          p.radius.data(),
          p.scratch.data(),
          p.ext_fx.data(),
          p.ext_fy.data(),
          p.ext_fz.data()};
}

void force_on_particles(GasState& gas, const ParticleForceSlots& slots, int threads) {
  const GasGrid& g = gas.grid;
  const std::size_t n = slots.n;
  const Offsets ov = vface_offsets(g), ow = wface_offsets(g);
  const ParticleStencil& st = gas.stencil;
  double drag_y = 0, drag_z = 0;
  const int* __restrict vbase = st.v_base.data();
  const int* __restrict wbase = st.w_base.data();
  const double* __restrict v_wy = st.v_wy.data();
  const double* __restrict v_wz = st.v_wz.data();
  const double* __restrict w_wy = st.w_wy.data();
  const double* __restrict w_wz = st.w_wz.data();
  const double* __restrict gv = gas.v.data();
  const double* __restrict gw = gas.w.data();
  const double* __restrict ggy = gas.work.gpy.data();
  const double* __restrict ggz = gas.work.gpz.data();
  const double* __restrict c = slots.c_p;
  const double* __restrict pr = slots.radius;
  const double* __restrict pvx = slots.vx;
  const double* __restrict pvy = slots.vy;
  const double* __restrict pvz = slots.vz;
  double* __restrict efx = slots.fx;
  double* __restrict efy = slots.fy;
  double* __restrict efz = slots.fz;
#pragma omp parallel for simd schedule(static) num_threads(threads) reduction(+ : drag_y, drag_z)
  for (std::size_t i = 0; i < n; ++i) {
    const double gy = interp(gv, vbase[i], v_wy[i], v_wz[i], ov);
    const double gz = interp(gw, wbase[i], w_wy[i], w_wz[i], ow);
    const double dpy = interp(ggy, vbase[i], v_wy[i], v_wz[i], ov);
    const double dpz = interp(ggz, wbase[i], w_wy[i], w_wz[i], ow);
    const double r = pr[i];
    const double vol = 4.0 / 3.0 * kPi * r * r * r;
    const double fy = c[i] * (gy - pvy[i]), fz = c[i] * (gz - pvz[i]);
    drag_y += fy;
    drag_z += fz;
    efx[i] = -c[i] * pvx[i];  // the depth-averaged gas has no X velocity
    efy[i] = fy - vol * dpy;
    efz[i] = fz - vol * dpz;
  }
  gas.stats.drag_y = drag_y;
  gas.stats.drag_z = drag_z;
}

}  // namespace sim
