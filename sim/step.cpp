#include "sim/step.h"

#include "sim/angles.h"
#include "sim/clock.h"
#include "sim/fluid/boundaries.h"
#include "sim/gas_step.h"
#include "sim/particles/static_share.h"
#include "sim/random.h"

#include <omp.h>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <sstream>

namespace sim {

namespace {

using Clock = sim::Clock;
void rebuild(State& s) {
  rebuild_neighbor_list(s.particles, s.neighbors, s.box, s.skin, s.threads);
}

[[noreturn]] void report_blow_up(const State& s, const std::string& what) {
  std::ostringstream os;
  os << "blow-up at t = " << s.time << " s (step " << s.step << "): " << what
     << ". The time step is too large for this contact law or the forcing, or the springs too "
        "soft for it (a plug the gas presses on or throws at the lid: docs/model.md section 2.6); "
        "lower time.dt, use time.fidelity = \"resolved\", soften the inlet schedule, lower U or "
        "stiffen contact.stiffness (contact.youngs_modulus with contact.model = \"hertz\").";
  throw BlowUpError(os.str());
}

void check_particles(const State& s) {
  const Particles& p = s.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!inside(s.box, p.x[i], p.y[i], p.z[i], p.radius[i])) {
      std::ostringstream os;
      os << "particle " << p.id[i] << " is at (" << p.x[i] << ", " << p.y[i] << ", " << p.z[i]
         << ") m, outside the column";
      report_blow_up(s, os.str());
    }
  }
}

// The reference displacement of the list for the next step: the mean displacement of every 16th
// particle, summed in index order. On several threads each thread adds the samples of its own
// share of the particles (the share of the static loops, whose cache lines it holds), continuing
// the running sum of the thread before it: the same sum as a serial loop, without one core reading
// the other core's lines just before that core writes them again.
void follow_common_motion(State& s) {
  const Particles& p = s.particles;
  NeighborList& nl = s.neighbors;
  const std::size_t n = p.size();
  if (n == 0) return;
  double sx = 0, sy = 0, sz = 0;
  auto add_samples = [&](std::size_t lo, std::size_t hi) {
    for (std::size_t i = (lo + 15) / 16 * 16; i < hi; i += 16) {
      sx += p.x[i] - nl.x0[i];
      sy += p.y[i] - nl.y0[i];
      sz += p.z[i] - nl.z0[i];
    }
  };
  if (s.threads <= 1) {
    add_samples(0, n);
  } else {
#pragma omp parallel num_threads(s.threads)
    {
      const auto t = static_cast<std::size_t>(omp_get_thread_num());
      const auto nth = static_cast<std::size_t>(omp_get_num_threads());
      const ItemRange share = static_share(n, t, nth);
      for (std::size_t u = 0; u < nth; ++u) {
        if (u == t) add_samples(share.lo, share.hi);
#pragma omp barrier
      }
    }
  }
  const auto count = static_cast<double>((n + 15) / 16);
  nl.shift_x = sx / count;
  nl.shift_y = sy / count;
  nl.shift_z = sz / count;
}

// glibc serves blocks above its mmap threshold (128 kB at first) from fresh mappings, so every
// particle array of a large bed (20,000 doubles = 160 kB) starts on a page boundary. The kernels
// walk 10-20 such arrays in step, all at the same offset within a page: they compete for the same
// cache sets and loads alias stores 4 kB apart. Measured on the default bed: 12-20% slower than
// the same state allocated from the heap. Serve them from the heap instead (idempotent; glibc
// caps the threshold at 32 MB).
void large_arrays_from_heap() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
#endif
}

void set_inlet(State& s) {
  if (!s.inlet_schedule.empty())
    s.controls.inlet_velocity = scheduled_velocity(s.inlet_schedule, s.time - s.gas_time0);
  set_inlet_flux(s.gas, s.controls.inlet_velocity, s.inlet_jets, s.time - s.gas_time0);
}

void check_gas(const State& s) {
  const double dp = s.gas.stats.pressure_drop;
  if (!std::isfinite(dp) || !(s.gas.stats.mass_residual < 1e-3)) {
    std::ostringstream os;
    os << "the gas solution is not finite or does not conserve mass (pressure drop " << dp
       << " Pa, continuity residual " << s.gas.stats.mass_residual << ")";
    report_blow_up(s, os.str());
  }
}

void advance_gas(State& s) {
  set_inlet(s);
  gas_step(s.gas, s.particles, s.dt * s.gas_every, s.threads);
  check_gas(s);
}

// A gas step in two halves, the solve beside the next step's pair forces (step_many). Begun: the
// inlet and the coupling in, at the end of a step, with the particles' velocities kept for the
// coupling out (the next kick changes them).
void begin_gas(State& s) {
  set_inlet(s);
  couple_particles_to_gas(s.gas, s.particles, s.threads);
  const Particles& p = s.particles;
  PendingGas& g = s.pending_gas;
  const std::size_t n = p.size();
  for (auto* a : {&g.vx, &g.vy, &g.vz}) a->resize(n);
  const double* __restrict vx = p.vx.data();
  const double* __restrict vy = p.vy.data();
  const double* __restrict vz = p.vz.data();
  double* __restrict kx = g.vx.data();
  double* __restrict ky = g.vy.data();
  double* __restrict kz = g.vz.data();
#pragma omp parallel for simd schedule(static) num_threads(s.threads)
  for (std::size_t i = 0; i < n; ++i) {
    kx[i] = vx[i];
    ky[i] = vy[i];
    kz[i] = vz[i];
  }
  g.builds = s.neighbors.builds;
  g.on = true;
}

// Ended, once solved: the force on the particles in their order at the coupling in. If the list
// was rebuilt since (it reorders the particles; order[new] = old), the radii are put back into
// that order first and the force into the new one after.
void end_gas(State& s) {
  PendingGas& g = s.pending_gas;
  g.on = false;
  Particles& p = s.particles;
  const ParticleForceSlots own = force_slots(p);
  ParticleForceSlots slots = own;
  slots.vx = g.vx.data();
  slots.vy = g.vy.data();
  slots.vz = g.vz.data();
  const bool reordered = s.neighbors.builds != g.builds;
  const std::uint32_t* __restrict order = s.neighbors.scratch.order.data();
  const std::size_t n = p.size();
  if (reordered) {
    for (auto* a : {&g.radius, &g.fx, &g.fy, &g.fz}) a->resize(n);
    double* __restrict r = g.radius.data();
#pragma omp parallel for schedule(static) num_threads(s.threads)
    for (std::size_t k = 0; k < n; ++k) r[order[k]] = own.radius[k];
    slots.radius = g.radius.data();
    slots.fx = g.fx.data();
    slots.fy = g.fy.data();
    slots.fz = g.fz.data();
  }
  couple_gas_to_particles(s.gas, slots, s.dt * s.gas_every, s.threads);
  if (reordered) {
#pragma omp parallel for schedule(static) num_threads(s.threads)
    for (std::size_t k = 0; k < n; ++k) {
      own.fx[k] = g.fx[order[k]];
      own.fy[k] = g.fy[order[k]];
      own.fz[k] = g.fz[order[k]];
    }
  }
  check_gas(s);
}

// Wall time between successive marks, each added to the timer of the stage that just ended.
class Lap {
 public:
  void to(double& timer) {
    const Clock::time_point t = Clock::now();
    timer += std::chrono::duration<double>(t - last_).count();
    last_ = t;
  }
  // The time since the last mark counts for no stage.
  void skip() { last_ = Clock::now(); }

 private:
  Clock::time_point last_ = Clock::now();
};

// The stages of step(), in order.

// Half kick and drift (v += dt/2 f/m, x += dt v); a particle out of the box (or NaN) is a blow-up.
DriftResult kick_and_drift(State& s, Lap& lap) {
  const DriftResult d = kick_drift(s.particles, s.neighbors, s.box, s.dt, s.threads);
  lap.to(s.timers.integration);
  if (d.out_of_box) check_particles(s);
  return d;
}

// Rebuild the neighbour list once a particle has moved half the skin (relative to the common
// motion the list follows); else follow the common motion.
void update_neighbors(State& s, const DriftResult& d, Lap& lap) {
  if (d.max_displacement2 > 0.25 * s.neighbors.skin * s.neighbors.skin)
    rebuild(s);
  else
    follow_common_motion(s);
  lap.to(s.timers.neighbors);
}

// Particle-particle contact forces into the list's block bands. A gas step begun at the end of the
// last step is solved beside them and then ended (its time in gas.stats, not in the stage timers).
void pair_forces(State& s, Lap& lap) {
  if (!s.pending_gas.on) {
    s.contact_stats = compute_pair_forces(s.particles, s.neighbors, s.law, s.dt, s.threads);
    lap.to(s.timers.contacts);
    return;
  }
  const double dt_gas = s.dt * s.gas_every;
  s.contact_stats = compute_pair_forces_beside(s.particles, s.neighbors, s.law, s.dt, s.threads,
                                               [&s, dt_gas] { solve_gas(s.gas, dt_gas); });
  lap.to(s.timers.contacts);
  end_gas(s);
  lap.skip();
}

// Per particle: the pair forces gathered, wall contacts, gravity and the gas force (p.ext_f*), then
// (if kick) the second half kick.
void gather(State& s, bool kick) {
  const Vec3 g = gravity_vector(s.controls.angle_deg, s.g0);
  gather_forces_and_kick(s.particles, s.neighbors, s.law, s.box, g, s.dt, kick, s.threads,
                         s.contact_stats);
}

void gather_and_kick(State& s, Lap& lap) {
  gather(s, true);
  lap.to(s.timers.integration);
}

void advance_time(State& s) {
  s.time += s.dt;
  ++s.step;
}

// The gas steps every gas_every DEM steps, counted from enable_gas.
bool gas_due(const State& s) { return s.gas_on && (s.step - s.gas_step0) % s.gas_every == 0; }

// An overlap above half a diameter is a blow-up (the time step is too large for the forcing).
void check_overlaps(const State& s) {
  if (!(s.contact_stats.max_overlap <= kBlowUpOverlap)) {
    std::ostringstream os;
    os << "a contact overlaps by " << s.contact_stats.max_overlap
       << " of a particle diameter (limit " << kBlowUpOverlap << ")";
    report_blow_up(s, os.str());
  }
}

// One step; with defer_gas a gas step due at its end is only begun (begin_gas), and the next
// step's pair_forces solves and ends it.
void one_step(State& s, bool defer_gas) {
  Lap lap;
  const DriftResult d = kick_and_drift(s, lap);  // timers.integration
  update_neighbors(s, d, lap);                   // timers.neighbors
  pair_forces(s, lap);                           // timers.contacts (a pending gas step ended)
  gather_and_kick(s, lap);                       // timers.integration
  advance_time(s);
  if (gas_due(s)) defer_gas ? begin_gas(s) : advance_gas(s);
  check_overlaps(s);
}

}  // namespace

void enable_gas(State& s, const Case& setup) {
  s.gas = make_gas(setup);
  s.gas_on = true;
  s.gas_every = setup.derived.gas_every;
  s.inlet_schedule = setup.inlet.schedule;
  s.inlet_jets = setup.inlet.jets;
  s.gas_time0 = s.time;
  s.gas_step0 = s.step;
  s.controls.inlet_velocity = inlet_velocity(setup.inlet, 0.0);
  advance_gas(s);
}

Vec3 gravity_vector(double angle_deg, double g0) {
  const double th = sim::radians(angle_deg);
  return {0.0, g0 * std::sin(th), -g0 * std::cos(th)};
}

State make_state(const Case& setup) {
  large_arrays_from_heap();
  State s;
  s.law = make_contact_law(setup);
  s.box = {setup.column.depth, setup.column.width, setup.column.height};
  s.controls.angle_deg = setup.column.angle_deg;
  s.controls.inlet_velocity = setup.inlet.velocity;
  s.dt = setup.derived.dt;
  // At most the cores there are: more OpenMP threads than cores only wait on each other (1024 on
  // 2 cores made no progress in 90 s). omp_get_num_procs honours the process's CPU affinity.
  const int cores = std::max(1, omp_get_num_procs());
  s.threads =
      setup.numerics.threads > 0 ? std::min(setup.numerics.threads, cores) : omp_get_max_threads();
  s.skin = setup.numerics.skin * setup.particles.diameter;
  return s;
}

void pour(State& s, const Case& setup) {
  const int n = setup.particles.count;
  const double d = setup.particles.diameter, r = 0.5 * d;
  const double lx = s.box.lx, ly = s.box.ly;
  const double vp = kPi * d * d * d / 6.0;
  const double h_fill =
      std::min(s.box.lz, n * vp / (setup.fill.packing_fraction * lx * ly) + 2.0 * r);
  Particles& p = s.particles;
  p.resize(static_cast<std::size_t>(n));

  // Hash grid with cells of one diameter: overlap candidates are in the 27 surrounding cells.
  const int gx = std::max(1, static_cast<int>(lx / d)), gy = std::max(1, static_cast<int>(ly / d)),
            gz = std::max(1, static_cast<int>(h_fill / d));
  std::vector<std::vector<int>> cells(static_cast<std::size_t>(gx) * gy * gz);
  auto cell_index = [&](double x, double y, double z, int& ix, int& iy, int& iz) {
    ix = std::clamp(static_cast<int>(x / lx * gx), 0, gx - 1);
    iy = std::clamp(static_cast<int>(y / ly * gy), 0, gy - 1);
    iz = std::clamp(static_cast<int>(z / h_fill * gz), 0, gz - 1);
  };
  Random rng(setup.particles.seed);
  const double mass = setup.particles.density * vp;
  const std::int64_t max_attempts = 2000LL * n + 100000;
  std::int64_t attempts = 0;
  for (int placed = 0; placed < n;) {
    if (++attempts > max_attempts) {
      std::ostringstream os;
      os << "pouring: placed only " << placed << " of " << n
         << " particles without overlap; lower fill.packing_fraction ("
         << setup.fill.packing_fraction << ") or particles.count, or raise column.height";
      throw std::runtime_error(os.str());
    }
    const double x = r + (lx - d) * rng.uniform();
    const double y = r + (ly - d) * rng.uniform();
    const double z = r + (h_fill - d) * rng.uniform();
    int ix, iy, iz;
    cell_index(x, y, z, ix, iy, iz);
    bool free = true;
    for (int cz = std::max(0, iz - 1); free && cz <= std::min(gz - 1, iz + 1); ++cz)
      for (int cy = std::max(0, iy - 1); free && cy <= std::min(gy - 1, iy + 1); ++cy)
        for (int cx = std::max(0, ix - 1); free && cx <= std::min(gx - 1, ix + 1); ++cx)
          for (int j : cells[(static_cast<std::size_t>(cz) * gy + cy) * gx + cx]) {
            const double dx = p.x[j] - x, dy = p.y[j] - y, dz = p.z[j] - z;
            if (dx * dx + dy * dy + dz * dz < d * d) {
              free = false;
              break;
            }
          }
    if (!free) continue;
    p.x[placed] = x;
    p.y[placed] = y;
    p.z[placed] = z;
    p.radius[placed] = r;
    p.inv_mass[placed] = 1.0 / mass;
    p.inv_inertia[placed] = 1.0 / (0.4 * mass * r * r);
    cells[(static_cast<std::size_t>(iz) * gy + iy) * gx + ix].push_back(placed);
    ++placed;
  }
  p.uniform_inv_mass = 1.0 / mass;
  start(s);
}

void start(State& s) {
  s.neighbors = NeighborList{};
  rebuild(s);
  s.contact_stats = compute_pair_forces(s.particles, s.neighbors, s.law, s.dt, s.threads);
  gather(s, false);
}

void step(State& s) { one_step(s, false); }

void step_many(State& s, std::int64_t count) {
  s.pending_gas.on = false;  // none survives a blow-up thrown from a step that had one
  const bool beside = gas_solves_beside(s);
  for (std::int64_t k = 0; k < count; ++k) one_step(s, beside && k + 1 < count);
}

bool gas_solves_beside(const State& s) { return s.threads >= 2 && s.gas_on && !s.gas.three_d; }

SettleReport settle(State& s, const Case& setup,
                    const std::function<void(const State&)>& on_progress) {
  const auto t0 = Clock::now();
  const double t_start = s.time;
  const Particles& p = s.particles;
  const std::int64_t check_every = std::max<std::int64_t>(1, std::llround(0.01 / s.dt));
  // Nothing can be at rest before the top of the poured cloud has fallen onto the bed.
  double ztop = 0;
  for (double z : p.z) ztop = std::max(ztop, z);
  const double t_min =
      std::sqrt(2.0 * std::max(0.0, ztop - setup.derived.expected_bed_height) / kGravity);
  SettleReport rep;
  // fill.friction: every contact's friction while the bed settles, the run's own again after.
  const ContactLaw run_law = s.law;
  if (setup.fill.friction >= 0) s.law.mu_pp = s.law.mu_pw = s.law.mu_fb = setup.fill.friction;
  while (s.time - t_start < setup.fill.max_time) {
    for (std::int64_t k = 0; k < check_every; ++k) step(s);
    const SpeedStats speeds = speed_stats(p);
    rep.rms_speed = std::sqrt(speeds.mean_square);
    rep.max_speed = std::sqrt(speeds.max_square);
    if (on_progress) on_progress(s);
    if (s.time - t_start >= t_min && rep.rms_speed < setup.fill.rest_velocity &&
        rep.max_speed < setup.fill.max_velocity) {
      rep.settled = true;
      break;
    }
  }
  s.law = run_law;
  rep.time = s.time - t_start;
  rep.steps = static_cast<std::int64_t>(std::llround(rep.time / s.dt));
  rep.wall_seconds = seconds_since(t0);
  return rep;
}

std::vector<std::string> tracer_group_names(const Case& setup) {
  if (!setup.particles.from.empty()) return {};
  switch (setup.particles.tracer) {
    case TracerLayout::none:
      return {"all particles"};
    case TracerLayout::left_right:
      return {"upper-wall half at start", "lower-wall half at start"};
    case TracerLayout::lower_upper:
      return {"lower half at start", "upper half at start"};
  }
  return {};
}

void assign_tracer_groups(State& s, const Case& setup) {
  Particles& p = s.particles;
  const std::size_t n = p.size();
  switch (setup.particles.tracer) {
    case TracerLayout::none:
      std::fill(p.group.begin(), p.group.end(), 0);
      break;
    case TracerLayout::left_right:
      for (std::size_t i = 0; i < n; ++i) p.group[i] = p.y[i] < 0.5 * s.box.ly ? 0 : 1;
      break;
    case TracerLayout::lower_upper: {
      // Height along gravity ("naturally vertical"), split at the median.
      const Vec3 g = gravity_vector(s.controls.angle_deg);
      std::vector<double> h(n);
      for (std::size_t i = 0; i < n; ++i) h[i] = -(g.y * p.y[i] + g.z * p.z[i]);
      std::vector<std::uint32_t> idx(n);
      std::iota(idx.begin(), idx.end(), 0u);
      std::stable_sort(idx.begin(), idx.end(), [&](std::uint32_t a, std::uint32_t b) {
        return h[a] < h[b] || (h[a] == h[b] && p.id[a] < p.id[b]);
      });
      for (std::size_t k = 0; k < n; ++k) p.group[idx[k]] = k < n / 2 ? 0 : 1;
      break;
    }
  }
}

SettleReport prepare_bed(State& s, const Case& setup,
                         const std::function<void(const State&)>& on_progress) {
  pour(s, setup);
  SettleReport rep = settle(s, setup, on_progress);
  assign_tracer_groups(s, setup);
  return rep;
}

}  // namespace sim
