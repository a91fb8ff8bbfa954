// The case keys as data: one declaration per key (sim/case/parameters.cpp) drives reading,
// validation, the resolved TOML, `fluidbed check --keys` and the README's case-file table. The
// ranges shared with other code (the UI's sliders, the analysis) are declared here, once.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace sim {

// An interval of allowed values; either end open or closed, either end may be infinite.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  constexpr bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  // Clamped into the interval (a closed end; an open end clamps onto it too).
  constexpr double clamp(double v) const { return v < lo ? lo : (v > hi ? hi : v); }
  // For messages and docs: "> 0", ">= 0", "<= 1", "in [0, 90]", "in (0, 1]".
  std::string text() const;
};

inline constexpr double kUnbounded = std::numeric_limits<double>::infinity();

// column.angle_deg and experiment.angles; the UI's tilt slider and the analysis use the same.
inline constexpr Range kAngleRange{0, 90};
// inlet.velocity, inlet.schedule, the experiments' velocities; the UI's gas slider.
inline constexpr Range kInletVelocityRange{0, 100};
// particles.count's upper end; a checkpoint holds no more.
inline constexpr std::int64_t kMaxParticles = 5'000'000;

// One case key as documented: `fluidbed check --keys`, the README's case-file table.
struct ParameterInfo {
  std::string key;            // section.key
  std::string type;           // number, integer, boolean, string, or the array's shape
  std::string default_value;  // as TOML
  std::string unit;           // SI unit, "-" for none
  std::string allowed;        // range or choices
  std::string doc;            // one line
};

// Every key, in case-file order.
std::vector<ParameterInfo> parameter_list();

// The Markdown table of every key (| key | default | unit | allowed | meaning |).
std::string parameter_table_markdown();

}  // namespace sim
