#include "sim/analysis/restitution.h"

#include "sim/angles.h"
#include "sim/state.h"
#include "sim/step.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace sim {
namespace {

// One impact: e_out for a contact that starts `phase` of a step after the first step.
double head_on(const Case& pair_case, double speed, double phase) {
  State s = make_state(pair_case);
  s.g0 = 0;
  s.threads = 1;
  const double r = pair_case.particles.diameter / 2;
  const double dt = s.dt;
  const double gap = (2.0 + phase) * speed * dt;
  const double xc = pair_case.column.depth / 2, yc = pair_case.column.width / 2;
  const double zc = pair_case.column.height / 2;
  Particles& p = s.particles;
  p.resize(2);
  const double mass = pair_case.particles.density * kPi * 8 * r * r * r / 6;
  for (std::size_t i = 0; i < 2; ++i) {
    const double side = i == 0 ? -1.0 : 1.0;
    p.id[i] = static_cast<std::int64_t>(i);
    p.group[i] = 0;
    p.x[i] = xc;
    p.y[i] = yc + side * (r + 0.5 * gap);
    p.z[i] = zc;
    p.vx[i] = p.vz[i] = p.wx[i] = p.wy[i] = p.wz[i] = 0;
    p.vy[i] = -side * 0.5 * speed;
    p.radius[i] = r;
    p.inv_mass[i] = 1 / mass;
    p.inv_inertia[i] = 1 / (0.4 * mass * r * r);
  }
  p.uniform_inv_mass = 1 / mass;
  start(s);
  bool touched = false;
  // The contact lasts t_c; a few contact times bound the whole impact.
  const auto most = static_cast<long>(
      std::ceil((4 * pair_case.derived.contact_time_pp + 4 * gap / speed) / dt) + 100);
  for (long n = 0; n < most; ++n) {
    step(s);
    touched = touched || s.contact_stats.pp_contacts > 0;
    const std::size_t a = p.id[0] == 0 ? 0 : 1, b = 1 - a;
    const double separation = p.y[b] - p.y[a], v_rel = p.vy[b] - p.vy[a];
    if (touched && separation > 2 * r && v_rel > 0) return v_rel / speed;
  }
  throw std::invalid_argument("realised_restitution: the pair never separated");
}

}  // namespace

RestitutionStats realised_restitution(const Case& setup, int phases, double speed) {
  if (phases < 1) throw std::invalid_argument("realised_restitution: phases must be >= 1");
  if (!(speed > 0)) throw std::invalid_argument("realised_restitution: speed must be > 0");
  Case pair_case = setup;
  pair_case.particles.count = 2;
  pair_case.particles.from.clear();
  pair_case.gas.model = GasModel::none;
  pair_case.numerics.threads = 1;
  derive(pair_case);
  std::vector<double> e;
  for (int k = 0; k < phases; ++k) e.push_back(head_on(pair_case, speed, (k + 0.5) / phases));
  RestitutionStats out;
  out.phases = phases;
  double sum = 0, sum2 = 0;
  for (double x : e) sum += x, sum2 += x * x;
  out.mean = sum / phases;
  out.sd = std::sqrt(std::max(0.0, sum2 / phases - out.mean * out.mean));
  out.min = *std::min_element(e.begin(), e.end());
  out.max = *std::max_element(e.begin(), e.end());
  return out;
}

}  // namespace sim
