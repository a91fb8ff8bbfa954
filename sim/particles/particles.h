// Particles: structure-of-arrays storage of the DEM spheres (docs/model.md section 2).
// Arrays are reordered in space by the neighbour list; `id` keeps each particle's identity.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace sim {

// Wall tangential-spring history: 3 components for each of the 6 faces, per particle.
inline constexpr std::size_t kWallHistory = 18;

struct Particles {
  std::vector<double> x, y, z;     // position in the column frame, m
  std::vector<double> vx, vy, vz;  // velocity, m/s
  std::vector<double> wx, wy, wz;  // angular velocity, rad/s
  std::vector<double> fx, fy,
      fz;  // total force at the current positions (contacts + gravity + ...), N
  std::vector<double> tx, ty, tz;              // contact torque, N m
  std::vector<double> radius;                  // m
  std::vector<double> inv_mass;                // 1/kg
  std::vector<double> inv_inertia;             // 1/(kg m^2), I = 2/5 m r^2
  std::vector<double> ext_fx, ext_fy, ext_fz;  // gas force (drag + pressure), N; empty: no gas
  std::vector<std::int32_t> group;             // tracer group, -
  std::vector<std::int64_t> id;  // stable identity 0..N-1 (index order changes on reordering)
  // Tangential spring history against the six walls (x0, x1, y0, y1, z0, z1), 3 components each,
  // and a bit per wall telling which of them hold history.
  std::vector<double> wall_history;      // kWallHistory per particle, m
  std::vector<std::uint8_t> wall_touch;  // bit w set: wall w in contact, -

  double uniform_inv_mass = 0;  // 1/kg when every particle has this mass (fast path), else 0

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n);
  std::vector<double> scratch;  // per-particle workspace (not state), e.g. the drag coefficients
  // Reordering workspace (not state), kept to avoid reallocation: one array per reordered field.
  struct PermuteScratch {
    std::array<std::vector<double>, 16> real;  // 15 fields and the wall history
    std::vector<std::int32_t> group;
    std::vector<std::int64_t> id;
    std::vector<std::uint8_t> wall_touch;
  } permute_scratch;
  // Reorder the arrays so that new index k holds old particle order[k]. Forces and torques are not
  // carried (the neighbour list reorders between drift and the force evaluation that overwrites
  // them).
  void permute(const std::vector<std::uint32_t>& order, int threads = 1);
};

// The particles' speeds: the mean and the largest of |v|^2 (0 for no particles), m^2/s^2. Summed
// in index order (the same result for any thread count).
struct SpeedStats {
  double mean_square = 0, max_square = 0;
};
SpeedStats speed_stats(const Particles& p);

}  // namespace sim
