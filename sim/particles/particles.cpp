#include "sim/particles/particles.h"

#include <algorithm>

namespace sim {

void Particles::resize(std::size_t n) {
  for (auto* a : {&x, &y, &z, &vx, &vy, &vz, &wx, &wy, &wz, &fx, &fy, &fz, &tx, &ty, &tz, &radius,
                  &inv_mass, &inv_inertia})
    a->assign(n, 0.0);
  group.assign(n, 0);
  id.resize(n);
  for (std::size_t i = 0; i < n; ++i) id[i] = static_cast<std::int64_t>(i);
  wall_history.assign(kWallHistory * n, 0.0);
  wall_touch.assign(n, 0);
}

void Particles::permute(const std::vector<std::uint32_t>& order, int threads) {
  const std::size_t n = order.size();
  std::vector<double>* fields[] = {&x,        &y,           &z,      &vx,     &vy,
                                   &vz,       &wx,          &wy,     &wz,     &radius,
                                   &inv_mass, &inv_inertia, &ext_fx, &ext_fy, &ext_fz};
  const std::size_t nf = ext_fx.size() == n ? 15 : 12;
  PermuteScratch& w = permute_scratch;
  for (std::size_t f = 0; f < nf; ++f) w.real[f].resize(n);
  w.real[15].resize(wall_history.size());
  w.group.resize(n);
  w.id.resize(n);
  w.wall_touch.resize(n);
  const std::uint32_t* __restrict o = order.data();
  // One parallel region: every thread reorders the same static share of each array in turn, with
  // no barrier between arrays (each writes its own workspace).
#pragma omp parallel num_threads(threads)
  {
    for (std::size_t f = 0; f < nf; ++f) {
      const double* __restrict src = fields[f]->data();
      double* __restrict dst = w.real[f].data();
#pragma omp for schedule(static) nowait
      for (std::size_t k = 0; k < n; ++k) dst[k] = src[o[k]];
    }
#pragma omp for schedule(static) nowait
    for (std::size_t k = 0; k < n; ++k) {
      w.group[k] = group[o[k]];
      w.id[k] = id[o[k]];
      w.wall_touch[k] = wall_touch[o[k]];
    }
    // Only particles that touch a wall hold wall history; the rest is zero.
    const double* __restrict hist = wall_history.data();
    double* __restrict out = w.real[15].data();
#pragma omp for schedule(static) nowait
    for (std::size_t k = 0; k < n; ++k) {
      double* dst = out + kWallHistory * k;
      if (wall_touch[o[k]]) {
        const double* src = hist + kWallHistory * o[k];
        for (std::size_t c = 0; c < kWallHistory; ++c) dst[c] = src[c];
      } else {
        for (std::size_t c = 0; c < kWallHistory; ++c) dst[c] = 0.0;
      }
    }
  }
  for (std::size_t f = 0; f < nf; ++f) fields[f]->swap(w.real[f]);
  wall_history.swap(w.real[15]);
  group.swap(w.group);
  id.swap(w.id);
  wall_touch.swap(w.wall_touch);
}

SpeedStats speed_stats(const Particles& p) {
  double sum2 = 0, max2 = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double v2 = p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i];
    sum2 += v2;
    max2 = std::max(max2, v2);
  }
  return {sum2 / static_cast<double>(std::max<std::size_t>(1, p.size())), max2};
}

}  // namespace sim
