// The contact law (docs/model.md section 2): a linear spring-dashpot in the normal direction and a
// Coulomb-capped tangential spring-dashpot, for particle-particle and particle-wall contacts; or
// Hertz-Mindlin (section 2.7), whose stiffnesses and dashpots grow with sqrt(R* delta) and then
// enter the same arithmetic (hertz_terms below).
// ContactLaw holds its constants, built once from a Case (contact_law.cpp); the force arithmetic is
// here, inline, because it runs inside the vectorised pair loop and the per-particle wall loop of
// dem.cpp (those keep the loops, the sums and the integration). No global state.
#pragma once

#include <algorithm>
#include <cmath>

namespace sim {

struct Case;

struct ContactLaw {
  double k_n = 0;  // normal stiffness, N/m
  double k_t = 0;  // tangential stiffness, N/m
  // Dashpots are eta = c * sqrt(m*), c = 2 zeta sqrt(k); sqrt(m*) is per pair (polydisperse-ready).
  double c_n_pp = 0, c_t_pp = 0;  // particle-particle, sqrt(N s / m... ) i.e. N s m^-1 kg^-1/2
  double c_n_pw = 0, c_t_pw = 0;  // particle-wall (m* = m)
  double mu_pp = 0, mu_pw = 0;    // sliding friction coefficients, -
  double mu_fb = 0;               // ... on the front and back walls (X = 0, X = D), -
  double mu_r = 0;                // rolling resistance coefficient (0: none), -
  bool clamp_normal = false;      // no attractive normal force
  // Hertz-Mindlin (hertz.h): S_n = a sqrt(R* delta), a = 2 E*; k_t = r_t S_n; eta_n = g_n
  // sqrt(m* S_n), eta_t = g_t sqrt(m* S_n). Particle-particle and particle-wall.
  bool hertz = false;
  double a_pp = 0, a_pw = 0;      // 2 E*, Pa
  double r_t_pp = 0, r_t_pw = 0;  // k_t / S_n, -
  double g_n_pp = 0, g_t_pp = 0;  // dashpot coefficients, -
  double g_n_pw = 0, g_t_pw = 0;  // -
};

ContactLaw make_contact_law(const Case& setup);

// The stiffnesses and dashpots of one Hertz-Mindlin contact at overlap delta: s = sqrt(R* delta),
// S_n = a s, k_n = (2/3) S_n (so F_n = k_n delta = (4/3) E* sqrt(R*) delta^1.5), k_t = r_t S_n.
struct HertzTerms {
  double k_n, eta_n, k_t, eta_t;
};
[[gnu::always_inline]] inline HertzTerms hertz_terms(double r_star, double delta, double m_star,
                                                     double a, double r_t, double g_n, double g_t) {
  const double s_n = a * std::sqrt(r_star * delta);
  const double root = std::sqrt(m_star * s_n);
  return {(2.0 / 3.0) * s_n, g_n * root, r_t * s_n, g_t * root};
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

// Rolling resistance (the constant directional torque, "model A" of Ai, Chen, Rotter and Ooi,
// Powder Technol. 206 (2011) 269-282): on i, M = -cap w_t / |w_t|, w_t the tangential part of the
// relative spin w_i - w_j (the twist about n is not resisted), cap = mu_r R* |F_n| with the
// elastic normal force k_n delta. Below a spin of cap / stop (stop = I* / dt, I* the reduced
// moment of inertia) the torque is that which stops the relative spin in one step, so it never
// reverses it: M = -stop w_t (the usual remedy for the constant torque's chatter at rest). The
// torque on j is -M.
struct RollingOut {
  double tx, ty, tz;
};
[[gnu::always_inline]] inline RollingOut rolling_resistance(double nx, double ny, double nz,
                                                            double wrx, double wry, double wrz,
                                                            double cap, double stop) {
  const double wn = wrx * nx + wry * ny + wrz * nz;
  const double tx = wrx - wn * nx, ty = wry - wn * ny, tz = wrz - wn * nz;
  const double w = std::sqrt(tx * tx + ty * ty + tz * tz);
  const double k = w * stop > cap ? cap / w : stop;  // |M| = min(cap, stop |w_t|)
  return {-k * tx, -k * ty, -k * tz};
}

}  // namespace sim
