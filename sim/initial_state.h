// A bed given particle by particle instead of poured: from a CSV file (the columns FluidBed writes
// in particles_*.csv), from a checkpoint (the particles with their tangential springs), or from a
// table that render/ reads out of a FluidBed ParaView file. Every problem is reported with its row
// and the fix: non-finite values, particles outside the column, radii that are not the case's,
// overlaps beyond kMostInitialOverlap, duplicate ids, a count other than particles.count.
#pragma once

#include "sim/case.h"
#include "sim/state.h"

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace sim {

// The largest overlap of two particles (or a particle and a wall) a given bed may hold, as a
// fraction of the diameter. A bed settled at the paper's dt overlaps by up to ~9% at the bottom;
// beyond 20% the first step would fling the pair apart.
inline constexpr double kMostInitialOverlap = 0.2;

// Every problem found, one per line as "FILE: row N: message".
class InitialStateError : public std::runtime_error {
 public:
  explicit InitialStateError(std::vector<std::string> problems);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

struct ParticleTable {
  std::vector<std::int64_t> id;
  std::vector<std::int32_t> group;
  std::vector<double> x, y, z, vx, vy, vz, wx, wy, wz, radius;
  std::vector<std::size_t> row;  // the file's line (CSV) or point index of each particle
  std::string source;            // the file, for messages
  std::size_t size() const { return x.size(); }
};

// Columns id, group, x, y, z, vx, vy, vz, wx, wy, wz, radius in any order (a header row names
// them; others are ignored), SI units, column frame.
ParticleTable read_particles_csv(const std::filesystem::path& file);

// The particles of a state as a table (rows numbered from 1, `source` naming it): a bed to start
// other runs from (RunStartOptions::initial).
ParticleTable particle_table(const State& state, const std::string& source);

// Puts the table's particles into `state` (made by make_state for `setup`) and evaluates the
// forces, so that step() can start. Throws InitialStateError with every problem.
void place_particles(State& state, const Case& setup, const ParticleTable& table);

// A bed from a file: a checkpoint (.fbck: the particles, their springs and wall histories; the
// gas, time and controls start afresh from the case) or a CSV file. Other formats (.vtu, .vtp)
// are read into a ParticleTable by the caller.
void place_from_file(State& state, const Case& setup, const std::filesystem::path& file);

}  // namespace sim
