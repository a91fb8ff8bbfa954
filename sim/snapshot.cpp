#include "sim/snapshot.h"

namespace sim {

std::shared_ptr<const Snapshot> take_snapshot(const State& s) {
  auto snap = std::make_shared<Snapshot>();
  const Particles& p = s.particles;
  const std::size_t n = p.size();
  snap->time = s.time;
  snap->step = s.step;
  snap->angle_deg = s.controls.angle_deg;
  snap->inlet_velocity = s.controls.inlet_velocity;
  snap->box = s.box;
  for (auto* a : {&snap->x, &snap->y, &snap->z, &snap->vx, &snap->vy, &snap->vz, &snap->wx,
                  &snap->wy, &snap->wz, &snap->radius})
    a->resize(n);
  snap->group.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(p.id[i]);
    snap->x[k] = p.x[i];
    snap->y[k] = p.y[i];
    snap->z[k] = p.z[i];
    snap->vx[k] = p.vx[i];
    snap->vy[k] = p.vy[i];
    snap->vz[k] = p.vz[i];
    snap->wx[k] = p.wx[i];
    snap->wy[k] = p.wy[i];
    snap->wz[k] = p.wz[i];
    snap->radius[k] = p.radius[i];
    snap->group[k] = p.group[i];
  }
  snap->diagnostics = compute_diagnostics(s);
  return snap;
}

}  // namespace sim
