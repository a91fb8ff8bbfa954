#include "sim/particles/particles.h"

#include <algorithm>

namespace sim {

namespace {
template <class T>
void permute_one(std::vector<T>& a, const std::vector<std::uint32_t>& order, std::vector<T>& tmp,
                 int threads) {
  tmp.resize(a.size());
  const std::size_t n = order.size();
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t k = 0; k < n; ++k) tmp[k] = a[order[k]];
  a.swap(tmp);
}
}  // namespace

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
  std::vector<double>& tmp = scratch;
  for (auto* a : {&x, &y, &z, &vx, &vy, &vz, &wx, &wy, &wz, &radius, &inv_mass, &inv_inertia})
    permute_one(*a, order, tmp, threads);
  if (ext_fx.size() == order.size())
    for (auto* a : {&ext_fx, &ext_fy, &ext_fz}) permute_one(*a, order, tmp, threads);
  std::vector<std::int32_t> ti;
  permute_one(group, order, ti, threads);
  std::vector<std::int64_t> tl;
  permute_one(id, order, tl, threads);
  std::vector<std::uint8_t> tb;
  permute_one(wall_touch, order, tb, threads);
  // Only particles that touch a wall hold wall history; the rest is zero.
  tmp.resize(wall_history.size());
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t k = 0; k < order.size(); ++k) {
    double* dst = &tmp[kWallHistory * k];
    if (wall_touch[k]) {
      const double* src = &wall_history[kWallHistory * order[k]];
      for (std::size_t c = 0; c < kWallHistory; ++c) dst[c] = src[c];
    } else {
      for (std::size_t c = 0; c < kWallHistory; ++c) dst[c] = 0.0;
    }
  }
  wall_history.swap(tmp);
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
