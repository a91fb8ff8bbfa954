// What built this executable: FluidBed's version, the git commit of the source tree (with
// "-dirty" when it had uncommitted changes; "unknown" outside a git checkout) and the CMake build
// type. Printed by `fluidbed --version` and written into summary.json and every results.json.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>

namespace app {

std::string_view version();     // e.g. "0.1.0" (project() in CMakeLists.txt)
std::string_view git_commit();  // e.g. "88b9439a1c2d" or "88b9439a1c2d-dirty"
std::string_view build_type();  // e.g. "Release"

// "fluidbed 0.1.0 (git 88b9439a1c2d, Release)"
std::string version_line();
// {"version": ..., "git_commit": ..., "build_type": ...}
nlohmann::json build_json();

// Today's date in UTC, "2026-12-22": the day a study or report was made.
std::string today_utc();

}  // namespace app
