#include "sim/snapshot.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace sim {

GasField gas_field(const GasState& gas) {
  const GasGrid& g = gas.grid;
  GasField f;
  f.ny = g.ny;
  f.nz = g.nz;
  f.dy = g.dy;
  f.dz = g.dz;
  const auto n = static_cast<std::size_t>(g.cells());
  f.eps.assign(gas.eps.begin(), gas.eps.end());
  f.pressure.assign(gas.p.begin(), gas.p.end());
  for (auto* a : {&f.uy, &f.uz, &f.drag_y, &f.drag_z}) a->assign(n, 0.0);
  if (gas.v.empty() || gas.w.empty()) return f;
  const bool coupled = !gas.kv.empty() && !gas.kw.empty();
  // Drag on the gas per volume at a face: sum w c_p (u_p - u) / V = m - k u.
  const auto face_drag = [](const std::vector<double>& k, const std::vector<double>& m,
                            const std::vector<double>& u, int face) {
    const auto i = static_cast<std::size_t>(face);
    return m[i] - k[i] * u[i];
  };
  for (int k = 0; k < g.nz; ++k) {
    for (int j = 0; j < g.ny; ++j) {
      const auto c = static_cast<std::size_t>(g.cell(j, k));
      const int v0 = g.vface(j, k), v1 = g.vface(j + 1, k);
      const int w0 = g.wface(j, k), w1 = g.wface(j, k + 1);
      f.uy[c] = 0.5 * (gas.v[static_cast<std::size_t>(v0)] + gas.v[static_cast<std::size_t>(v1)]);
      f.uz[c] = 0.5 * (gas.w[static_cast<std::size_t>(w0)] + gas.w[static_cast<std::size_t>(w1)]);
      if (coupled) {
        f.drag_y[c] =
            0.5 * (face_drag(gas.kv, gas.mv, gas.v, v0) + face_drag(gas.kv, gas.mv, gas.v, v1));
        f.drag_z[c] =
            0.5 * (face_drag(gas.kw, gas.mw, gas.w, w0) + face_drag(gas.kw, gas.mw, gas.w, w1));
      }
    }
  }
  return f;
}

GasField3 gas_field3(const GasState& gas) {
  GasField3 f;
  if (!gas.three_d) return f;
  const Grid3& g = gas.g3.grid;
  f.nx = g.n[0];
  f.ny = g.n[1];
  f.nz = g.n[2];
  f.slice = gas.view_slice;
  f.dx = g.h[0];
  f.dy = g.h[1];
  f.dz = g.h[2];
  f.eps = gas.g3.eps;
  f.pressure = gas.g3.p;
  std::vector<double>* u[3] = {&f.ux, &f.uy, &f.uz};
  const auto n = static_cast<std::size_t>(g.cells());
  for (int a = 0; a < 3; ++a) {
    u[a]->resize(n);
    const std::vector<double>& faces = gas.g3.vel[a];
    if (faces.size() != g.faces(a)) continue;
    for (int k = 0; k < g.n[2]; ++k)
      for (int j = 0; j < g.n[1]; ++j)
        for (int i = 0; i < g.n[0]; ++i) {
          int q[3] = {i, j, k};
          const double lo = faces[static_cast<std::size_t>(g.face(a, q[0], q[1], q[2]))];
          ++q[a];
          const double hi = faces[static_cast<std::size_t>(g.face(a, q[0], q[1], q[2]))];
          (*u[a])[static_cast<std::size_t>(g.cell(i, j, k))] = 0.5 * (lo + hi);
        }
  }
  return f;
}

int slice_through(double x, double dx, int nx) {
  if (!(x >= 0)) return -1;
  return static_cast<int>(std::clamp(std::floor(x / dx), 0.0, nx - 1.0));
}

GasField view_of(const GasField3& g) {
  GasField v;
  v.ny = g.ny;
  v.nz = g.nz;
  v.dy = g.dy;
  v.dz = g.dz;
  const auto n2 = static_cast<std::size_t>(g.ny) * static_cast<std::size_t>(g.nz);
  const auto nx = static_cast<std::size_t>(g.nx);
  const bool slice = g.slice >= 0 && g.slice < g.nx;
  const std::size_t i0 = slice ? static_cast<std::size_t>(g.slice) : 0, i1 = slice ? i0 + 1 : nx;
  const auto count = static_cast<double>(i1 - i0);
  // The mean over [i0, i1) of a cell-centred array at 2-D cell c (one slice: its value exactly).
  const auto mean = [&](const std::vector<double>& a, std::size_t c) {
    double sum = a[c * nx + i0];
    for (std::size_t i = i0 + 1; i < i1; ++i) sum += a[c * nx + i];
    return sum / count;
  };
  for (auto* a : {&v.eps, &v.pressure, &v.uy, &v.uz, &v.drag_y, &v.drag_z}) a->assign(n2, 0.0);
  const std::pair<const std::vector<double>*, std::vector<double>*> arrays[] = {
      {&g.eps, &v.eps}, {&g.pressure, &v.pressure}, {&g.uy, &v.uy}, {&g.uz, &v.uz}};
  for (const auto& [from, to] : arrays)
    if (from->size() == n2 * nx)
      for (std::size_t c = 0; c < n2; ++c) (*to)[c] = mean(*from, c);
  return v;
}

std::shared_ptr<const Snapshot> take_snapshot(const State& s) {
  auto snap = std::make_shared<Snapshot>();
  const Particles& p = s.particles;
  const std::size_t n = p.size();
  snap->time = s.time;
  snap->step = s.step;
  snap->dt = s.dt;
  snap->angle_deg = s.controls.angle_deg;
  snap->inlet_velocity = s.controls.inlet_velocity;
  snap->box = s.box;
  snap->gravity = gravity_vector(s.controls.angle_deg, s.g0);
  if (s.gas_on) snap->time_since_gas_on = static_cast<double>(s.step - s.gas_step0) * s.dt;
  for (auto* a : {&snap->x, &snap->y, &snap->z, &snap->vx, &snap->vy, &snap->vz, &snap->wx,
                  &snap->wy, &snap->wz, &snap->fx, &snap->fy, &snap->fz, &snap->radius})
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
    snap->fx[k] = p.fx[i];
    snap->fy[k] = p.fy[i];
    snap->fz[k] = p.fz[i];
    snap->radius[k] = p.radius[i];
    snap->group[k] = p.group[i];
  }
  if (s.gas_on) snap->gas = gas_field(s.gas);
  if (s.gas_on && s.gas.three_d) snap->gas3 = gas_field3(s.gas);
  snap->diagnostics = compute_diagnostics(s);
  return snap;
}

}  // namespace sim
