// The contact law (docs/model.md section 2): a linear spring-dashpot in the normal direction and a
// Coulomb-capped tangential spring-dashpot, for particle-particle and particle-wall contacts.
// ContactLaw holds its constants, built once from a Case (contact_law.cpp); the force arithmetic is
// here, inline, because it runs inside the vectorised pair loop and the per-particle wall loop of
// dem.cpp (those keep the loops, the sums and the integration). No global state.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace sim {

struct Case;

struct ContactLaw {
  double k_n = 0;  // normal stiffness, N/m
  double k_t = 0;  // tangential stiffness, N/m
  // Dashpots are eta = c * sqrt(m*), c = 2 zeta sqrt(k); sqrt(m*) is per pair (polydisperse-ready).
  double c_n_pp = 0, c_t_pp = 0;  // particle-particle, sqrt(N s / m... ) i.e. N s m^-1 kg^-1/2
  double c_n_pw = 0, c_t_pw = 0;  // particle-wall (m* = m)
  double mu_pp = 0, mu_pw = 0;    // sliding friction coefficients, -
  bool clamp_normal = false;      // no attractive normal force
};

ContactLaw make_contact_law(const Case& setup);

// The constants of one kind of contact, as the kernels use them (copied out of the law before a
// loop, so that they stay in registers).
struct ContactConstants {
  double k_n, c_n, k_t, c_t, mu;  // stiffnesses, dashpots per sqrt(m*), friction
  bool clamp;                     // no attractive normal force
};

inline ContactConstants pair_constants(const ContactLaw& law) {
  return {law.k_n, law.c_n_pp, law.k_t, law.c_t_pp, law.mu_pp, law.clamp_normal};
}
inline ContactConstants wall_constants(const ContactLaw& law) {
  return {law.k_n, law.c_n_pw, law.k_t, law.c_t_pw, law.mu_pw, law.clamp_normal};
}

// Force on i, and n x F_t (the torque on i is r_i times it; the same for the other body).
struct ContactOut {
  double fx, fy, fz, gx, gy, gz;
};

// One linear spring-dashpot contact. n is the unit normal from i to the other body, delta > 0 the
// overlap, (vrx, vry, vrz) = v_i - v_j, (sx, sy, sz) = r_i w_i + r_j w_j, so the relative velocity
// at the contact point is v_rel + s x n. eta_n, eta_t are the dashpots (c sqrt(m*)). h is the
// tangential spring, updated in place. Branch-free (selects only) so that the pair loop vectorises.
[[gnu::always_inline]] inline ContactOut linear_contact(
    double nx, double ny, double nz, double delta, double vrx, double vry, double vrz, double sx,
    double sy, double sz, double k_n, double eta_n, double k_t, double eta_t, double mu, bool clamp,
    double dt, double& hx, double& hy, double& hz) {
  // Normal: F_n = (-k_n delta - eta_n v_rel.n) n on i.
  const double vn = vrx * nx + vry * ny + vrz * nz;
  double fn = -k_n * delta - eta_n * vn;
  fn = clamp ? std::min(fn, 0.0) : fn;
  // Slip velocity: relative velocity at the contact point minus its normal part.
  double vcx = vrx + (sy * nz - sz * ny);
  double vcy = vry + (sz * nx - sx * nz);
  double vcz = vrz + (sx * ny - sy * nx);
  const double vcn = vcx * nx + vcy * ny + vcz * nz;
  vcx -= vcn * nx;
  vcy -= vcn * ny;
  vcz -= vcn * nz;
  // Rotate the spring into the current tangent plane: project it, and restore its length. The
  // normal turns by a small angle per step, so hn << |h| and 1/sqrt(1 - hn^2/h^2) is
  // 1 + hn^2/(2 h^2) to fourth order in the angle. Then stretch it by the slip of this step.
  const double h2 = hx * hx + hy * hy + hz * hz;
  const double hn = hx * nx + hy * ny + hz * nz;
  const double s = 1.0 + 0.5 * hn * hn / (h2 + 1e-300);
  hx = (hx - hn * nx) * s + vcx * dt;
  hy = (hy - hn * ny) * s + vcy * dt;
  hz = (hz - hn * nz) * s + vcz * dt;
  double ftx = -k_t * hx - eta_t * vcx;
  double fty = -k_t * hy - eta_t * vcy;
  double ftz = -k_t * hz - eta_t * vcz;
  // Coulomb: |F_t| <= mu |F_n|; when sliding, cap the force and shorten the spring to match.
  const double ft2 = ftx * ftx + fty * fty + ftz * ftz;
  const double cap = mu * std::fabs(fn);
  const bool slide = ft2 > cap * cap;
  const double scale = slide ? cap / std::sqrt(ft2) : 1.0;
  ftx *= scale;
  fty *= scale;
  ftz *= scale;
  const double inv_kt = 1.0 / k_t;
  hx = slide ? -ftx * inv_kt : hx;
  hy = slide ? -fty * inv_kt : hy;
  hz = slide ? -ftz * inv_kt : hz;
  return {fn * nx + ftx,       fn * ny + fty,       fn * nz + ftz,
          ny * ftz - nz * fty, nz * ftx - nx * ftz, nx * fty - ny * ftx};
}

// Two spheres at separation d = x_j - x_i with radii summing to rsum touch.
[[gnu::always_inline]] inline bool spheres_touch(double dx, double dy, double dz, double rsum) {
  return dx * dx + dy * dy + dz * dz < rsum * rsum;
}

// Particle-particle contact of touching spheres i, j: d = x_j - x_i, radii ri, rj, (vrx, vry, vrz)
// = v_i - v_j, (sx, sy, sz) = r_i w_i + r_j w_j, sqrt_mstar = sqrt(m_i m_j / (m_i + m_j)). Returns
// the force on i (j gets minus it) and n x F_t (both get it); the overlap into delta.
[[gnu::always_inline]] inline ContactOut pair_contact(const ContactConstants& c, double sqrt_mstar,
                                                      double dx, double dy, double dz, double ri,
                                                      double rj, double vrx, double vry, double vrz,
                                                      double sx, double sy, double sz, double dt,
                                                      double& hx, double& hy, double& hz,
                                                      double& delta) {
  const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
  const double inv = 1.0 / dist;
  delta = ri + rj - dist;
  return linear_contact(dx * inv, dy * inv, dz * inv, delta, vrx, vry, vrz, sx, sy, sz, c.k_n,
                        c.c_n * sqrt_mstar, c.k_t, c.c_t * sqrt_mstar, c.mu, c.clamp, dt, hx, hy,
                        hz);
}

// The six walls of the box [0, lx] x [0, ly] x [0, lz], in the order x = 0, x = lx, y = 0, y = ly,
// z = 0, z = lz: the outward normal (from the particle to the wall).
inline constexpr double kWallNormal[6][3] = {{-1, 0, 0}, {1, 0, 0},  {0, -1, 0},
                                             {0, 1, 0},  {0, 0, -1}, {0, 0, 1}};

// Overlaps of a sphere at pos with radius r with the six walls (box lengths len), and the bit mask
// (1 << wall) of the walls it touches.
[[gnu::always_inline]] inline std::uint8_t wall_overlaps(const double pos[3], const double len[3],
                                                         double r, double delta[6]) {
  std::uint8_t touch = 0;
  for (int a = 0; a < 3; ++a) {
    delta[2 * a] = r - pos[a];
    delta[2 * a + 1] = pos[a] + r - len[a];
    if (delta[2 * a] > 0) touch |= static_cast<std::uint8_t>(1u << (2 * a));
    if (delta[2 * a + 1] > 0) touch |= static_cast<std::uint8_t>(1u << (2 * a + 1));
  }
  return touch;
}

// Particle-wall contact with wall w at overlap delta: v the particle's velocity, (sx, sy, sz) =
// r w_p, sqrt_m = sqrt(m) (the wall is immovable: m* = m). h is the contact's tangential spring.
[[gnu::always_inline]] inline ContactOut wall_contact(const ContactConstants& c, double sqrt_m,
                                                      int w, double delta, double vx, double vy,
                                                      double vz, double sx, double sy, double sz,
                                                      double dt, double& hx, double& hy,
                                                      double& hz) {
  return linear_contact(kWallNormal[w][0], kWallNormal[w][1], kWallNormal[w][2], delta, vx, vy, vz,
                        sx, sy, sz, c.k_n, c.c_n * sqrt_m, c.k_t, c.c_t * sqrt_m, c.mu, c.clamp, dt,
                        hx, hy, hz);
}

}  // namespace sim
