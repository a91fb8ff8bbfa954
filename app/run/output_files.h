// Small helpers for files a run writes: atomic replace and the progress line.
#pragma once

#include "sim/analysis/bubbles.h"

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace sim {
struct Snapshot;
struct GasState;
}  // namespace sim

namespace app {

// The particles of a snapshot as CSV (id order): id,group,x,y,z,vx,vy,vz,wx,wy,wz,radius. Atomic.
void write_particles_csv(const std::filesystem::path& path, const sim::Snapshot& snap);

// The gas cells as CSV: j,k,y,z,eps,p,vy,vz (cell centres; velocities averaged from the faces).
void write_gas_csv(const std::filesystem::path& path, const sim::GasState& gas);

// The tracked bubbles of a run as CSV, one row per bubble per snapshot (time order): time,track,
// area,diameter,y,z,aspect,cells,wall,distributor (SI units, see sim::Bubble; wall and distributor
// 0 or 1). Atomic.
void write_bubbles_csv(const std::filesystem::path& path,
                       const std::vector<sim::BubbleRecord>& records);

// Why a write failed, from errno: "the disk is full (No space left on device)", ...
std::string write_error_cause(int error);

// Space kept for the last word of a run: DIR/.fluidbed.reserve (kReserveBytes) written at the
// start, removed before the final summary.json, so that a full disk still gets its status.
inline constexpr const char* kReserveFile = ".fluidbed.reserve";
inline constexpr std::size_t kReserveBytes = 256 * 1024;
void reserve_space(const std::filesystem::path& dir);
void release_space(const std::filesystem::path& dir);

// Write text to path via a temporary file and rename, so a killed run never leaves half a file;
// a failed write removes the temporary file and names the path and write_error_cause.
void write_file_atomic(const std::filesystem::path& path, const std::string& text);

// "t = 0.120/0.500 s | 2.1e7 particle-steps/s | ETA 12 s". On a terminal: one line, redrawn at
// most twice a second. Into a file or pipe (a log): a line per tenth of the way, no carriage
// returns. An open-ended phase (settling: it ends when the bed is at rest, t_end only bounds it)
// shows its time and "at most t_end", with no ETA.
class ProgressLine {
 public:
  ProgressLine(std::string label, double t_end, bool enabled, bool open_ended = false);
  void update(double t, double particle_steps_per_second);
  // The same, the rate from the DEM steps done since the first call (particles x steps / wall s).
  void update_steps(double t, std::int64_t step, std::size_t particles);
  void finish();

 private:
  std::string label_;
  double t_end_;
  bool enabled_, open_ended_, tty_;
  int tenths_shown_ = -1;  // not a terminal: the tenths of the way already logged
  std::chrono::steady_clock::time_point start_, last_;
  double t_start_ = -1;
  std::int64_t step_start_ = -1;
};

}  // namespace app
