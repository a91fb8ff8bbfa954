// What the speed-against-error study measured for each fidelity preset, as committed in
// docs/precision/presets.toml (built into the program; one [[study]] per bed measured):
// `fluidbed check` prints the line of the case's preset from the bed nearest the case's.
#pragma once

#include "sim/case.h"

#include <string>
#include <string_view>

namespace app {

// The text of docs/precision/presets.toml as built in.
std::string_view measured_presets_toml();

// "Measured ... : W wall s per simulated s (S x the speed of "paper"); against "resolved": ..." for
// the case's preset, or a line saying that custom settings were not measured as a preset (the dt
// ladder of the report gives their cost). Throws std::runtime_error if the built-in table does not
// parse (a build from a broken docs/precision/presets.toml).
std::string measured_preset_summary(const sim::Case& setup);

}  // namespace app
