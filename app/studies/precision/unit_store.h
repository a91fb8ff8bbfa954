// The study's finished units on disk: DIR/units/u<unit>_p<pouring>.json, one per unit x pouring,
// written whole as each finishes, so that a study stopped (Ctrl-C, a lost machine, a full disk)
// resumes with `--resume` from what it had measured. Each file carries a hash of the unit's
// settings and pouring: a file left by other settings is not reused.
#pragma once

#include "sim/initial_state.h"

#include "app/studies/precision/measure.h"

#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace sim {
// A settled bed, every column, as it travels between MPI ranks (app/cluster/units.h).
void to_json(nlohmann::json& j, const ParticleTable& t);
void from_json(const nlohmann::json& j, ParticleTable& t);
}  // namespace sim

namespace app::precision {

// A unit's result as results.json holds each pouring, and back.
nlohmann::json unit_json(const UnitResult& u);
UnitResult unit_from_json(const nlohmann::json& j);
// The same for nlohmann::json's conversions (a unit run on another MPI rank).
void to_json(nlohmann::json& j, const UnitResult& u);
void from_json(const nlohmann::json& j, UnitResult& u);

// 64-bit FNV-1a of the text (the unit's settings and pouring), as 16 hex digits.
std::string settings_hash(const std::string& text);

std::filesystem::path unit_file(const std::filesystem::path& dir, int unit, int pouring);

// Writes the unit's file (atomic); throws std::runtime_error naming the file and the fix.
void save_unit(const std::filesystem::path& dir, int unit, int pouring, const std::string& hash,
               const UnitResult& u);

// The unit's result when its file exists, parses, and carries `hash`; nothing otherwise (a
// missing, foreign or damaged file is run again; a damaged one is reported on stderr).
std::optional<UnitResult> load_unit(const std::filesystem::path& dir, int unit, int pouring,
                                    const std::string& hash);

}  // namespace app::precision
