// Hand-built DEM scenes for the physics tests: a Case with the default contact law and a box that
// keeps walls away, spheres placed by hand, and lookups by particle id (arrays are reordered by
// every neighbour-list rebuild, so an array index is not an identity).
#pragma once

#include "sim/case.h"
#include "sim/random.h"
#include "sim/state.h"
#include "sim/step.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace fbtest {

// Portable uniform [0, 1) for test scenes (sim::Random started at the raw seed).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : r_(seed ^ 0x9e3779b97f4a7c15ULL) {}
  double uniform() { return r_.uniform(); }

 private:
  sim::Random r_;
};

// Defaults of docs/model.md section 4 (d = 4 mm, rho = 2700, k_n = 800, nu = 0.3), gravity and
// walls as in the column; a short column (0.02 x 0.15 x 0.1 m) so that a scene in its middle is >=
// 8 mm from every wall.
inline sim::Case scene_case(double restitution = 0.9, double friction = 0.3,
                            sim::Fidelity fidelity = sim::Fidelity::resolved) {
  sim::Case setup;
  setup.column.width = 0.15;
  setup.column.depth = 0.02;
  setup.column.height = 0.1;
  setup.particles.count = 2;
  setup.contact.restitution = restitution;
  setup.contact.friction = friction;
  setup.time.fidelity = fidelity;
  setup.numerics.threads = 1;
  sim::derive(setup);
  return setup;
}

struct Ball {
  double x = 0, y = 0, z = 0;
  double vx = 0, vy = 0, vz = 0;
  double wx = 0, wy = 0, wz = 0;
  double radius = 2.0e-3;
};

inline double sphere_mass(double radius, double density) {
  return density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
}

// A state holding `balls` (density from the case), gravity g0 along the case's angle, time step
// dt (0: the case's), started (list built, forces evaluated). uniform: use the equal-mass fast
// path when every radius is equal (false forces the per-pair m* path).
inline sim::State make_scene(const sim::Case& setup, const std::vector<Ball>& balls, double g0,
                             double dt = 0, bool uniform = true) {
  sim::State s = sim::make_state(setup);
  s.g0 = g0;
  s.threads = 1;
  if (dt > 0) s.dt = dt;
  sim::Particles& p = s.particles;
  p.resize(balls.size());
  bool equal = true;
  for (std::size_t i = 0; i < balls.size(); ++i) {
    const Ball& b = balls[i];
    p.x[i] = b.x;
    p.y[i] = b.y;
    p.z[i] = b.z;
    p.vx[i] = b.vx;
    p.vy[i] = b.vy;
    p.vz[i] = b.vz;
    p.wx[i] = b.wx;
    p.wy[i] = b.wy;
    p.wz[i] = b.wz;
    p.radius[i] = b.radius;
    const double m = sphere_mass(b.radius, setup.particles.density);
    p.inv_mass[i] = 1.0 / m;
    p.inv_inertia[i] = 1.0 / (0.4 * m * b.radius * b.radius);
    equal = equal && b.radius == balls[0].radius;
  }
  p.uniform_inv_mass = (uniform && equal && !balls.empty()) ? p.inv_mass[0] : 0.0;
  sim::start(s);
  return s;
}

// The tangential spring-slider of docs/model.md section 2.2 for a test's own reference integration
// of one contact: stretches the spring h by slip dt and returns F_t = -k_t h - eta_t slip, capped
// at mu |F_n| (the spring shortened to match when it slides).
inline double reference_tangential_force(double& h, double slip, double dt, double kt, double eta_t,
                                         double mu, double fn) {
  h += slip * dt;
  double ft = -kt * h - eta_t * slip;
  const double cap = mu * std::fabs(fn);
  if (std::fabs(ft) > cap) {
    ft = std::copysign(cap, ft);
    h = -ft / kt;
  }
  return ft;
}

// A test's own reference integration of one sphere (radius r, mass m, I = 0.4 m r^2) striking the
// floor at normal speed vn and tangential speed vt along +Y, no spin, gravity off: symplectic Euler
// at step dt with the dashpots on the current velocity, until it leaves. law(delta, vz) gives the
// contact's normal force along n = -z (v.n = -vz), its k_t and eta_t.
struct ReferenceContact {
  double fn, kt, eta_t;
};
struct ReferenceRebound {
  double vy, wx, vz;  // after, m/s and rad/s
};
template <class Law>
ReferenceRebound reference_floor_impact(double r, double m, double vn, double vt, double mu,
                                        double dt, Law law) {
  const double inertia = 0.4 * m * r * r;
  double z = r, vz = -vn, vy = vt, wx = 0, h = 0;
  for (long n = 0; n < 1000000000; ++n) {
    const double delta = r - z;
    if (n > 0 && delta <= 0 && vz > 0) break;
    double fz = 0, fy = 0;
    if (delta > 0) {
      const ReferenceContact c = law(delta, vz);
      const double ft = reference_tangential_force(h, vy + r * wx, dt, c.kt, c.eta_t, mu, c.fn);
      fz = -c.fn;
      fy = ft;
    } else {
      h = 0;
    }
    vz += fz / m * dt;
    vy += fy / m * dt;
    wx += r * fy / inertia * dt;  // torque R n x F_t, n = -z: T_x = R F_y
    z += vz * dt;
  }
  return {vy, wx, vz};
}

// Array index of the particle with this id.
inline std::size_t index_of(const sim::Particles& p, std::int64_t id) {
  for (std::size_t k = 0; k < p.size(); ++k)
    if (p.id[k] == id) return k;
  throw std::runtime_error("no particle with this id");
}

}  // namespace fbtest
