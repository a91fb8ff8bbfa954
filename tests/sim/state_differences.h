// Every value of two states that differs in any bit (tests of runs that must be the same bits).
#pragma once

#include "sim/state.h"

#include <cstddef>
#include <cstring>
#include <vector>

namespace test_support {

// Every value that differs in any bit between two states (particles in array order: a resumed
// state must also keep the order).
inline std::size_t differences(const sim::State& a, const sim::State& b) {
  std::size_t diff = 0;
  const auto count = [&diff](const auto& u, const auto& v) {
    if (u.size() != v.size()) {
      diff += 1000000;
      return;
    }
    for (std::size_t i = 0; i < u.size(); ++i)
      diff += std::memcmp(&u[i], &v[i], sizeof(u[i])) == 0 ? 0 : 1;
  };
  const sim::Particles &p = a.particles, &q = b.particles;
  for (auto m : {&sim::Particles::x, &sim::Particles::y, &sim::Particles::z, &sim::Particles::vx,
                 &sim::Particles::vy, &sim::Particles::vz, &sim::Particles::wx, &sim::Particles::wy,
                 &sim::Particles::wz, &sim::Particles::fx, &sim::Particles::ext_fx,
                 &sim::Particles::ext_fy, &sim::Particles::ext_fz, &sim::Particles::wall_history})
    count(p.*m, q.*m);
  count(p.id, q.id);
  // A spring is state only where its pair touched (elsewhere the rebuild leaves stale values
  // that the next contact overwrites with 0).
  const auto springs = [](const sim::NeighborList& nl) {
    std::vector<double> h(nl.hx.size());
    for (std::size_t k = 0; k < h.size(); ++k) h[k] = nl.contact[k] ? nl.hx[k] + nl.hz[k] : 0.0;
    return h;
  };
  count(springs(a.neighbors), springs(b.neighbors));
  count(a.neighbors.contact, b.neighbors.contact);
  count(a.gas.p, b.gas.p);
  count(a.gas.v, b.gas.v);
  count(a.gas.w, b.gas.w);
  count(a.gas.eps, b.gas.eps);
  diff += a.step == b.step ? 0 : 1;
  diff += a.time == b.time ? 0 : 1;
  diff += a.neighbors.builds == b.neighbors.builds ? 0 : 1;
  return diff;
}

}  // namespace test_support
