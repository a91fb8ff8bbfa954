// Checkpoints: every bit of a State needed to continue a run exactly as if it had never stopped
// (positions, velocities, spins, forces, tangential springs and contact flags, wall histories, the
// neighbour list and its reference positions, the gas fields, time, step, live controls, tracer
// groups), with the resolved case and the caller's own counters (the output cadence, the settling
// phase) beside it.
//
// File format (.fbck): the 8 bytes "FBCKPT\r\n", a u32 format version, a u64 payload length and the
// payload's FNV-1a 64-bit checksum, then the payload: named records, each a name, a type tag, an
// element count and the raw little-endian elements. A file that is cut short, altered, of another
// version or missing a record is refused with a message naming the file and what is wrong.
// Written under a temporary name, flushed, then renamed: a checkpoint is complete or absent.
#pragma once

#include "sim/state.h"

#include <cstdint>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>

namespace sim {

inline constexpr std::uint32_t kCheckpointVersion = 3;

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What a run keeps beside the state: the resolved case (sim::to_toml) and named numbers and texts
// of the caller (its phase, output counters).
struct CheckpointExtras {
  std::string case_toml;
  std::map<std::string, double> numbers;
  std::map<std::string, std::string> texts;
};

// The checksum of a payload (FNV-1a, 64 bits), as the header holds it; `h` continues the sum of
// the bytes before (the offset basis for the first).
inline constexpr std::uint64_t kChecksumBasis = 1469598103934665603ull;
std::uint64_t checkpoint_checksum(std::string_view bytes, std::uint64_t h = kChecksumBasis);

// Writes `state` and `extras` to `file` atomically (FILE.tmp, flushed, renamed). Throws
// CheckpointError naming the path and the cause (disk full, not writable).
void write_checkpoint(const std::filesystem::path& file, const State& state,
                      const CheckpointExtras& extras);

// Reads a checkpoint into `state` (made by make_state for its case, or empty: every field the file
// holds is replaced) and `extras`. Throws CheckpointError on a missing, short, corrupted or
// version-mismatched file.
void read_checkpoint(const std::filesystem::path& file, State& state, CheckpointExtras& extras);

// The resolved case of a checkpoint, without reading the state (to set the state up first).
CheckpointExtras read_checkpoint_extras(const std::filesystem::path& file);

}  // namespace sim
