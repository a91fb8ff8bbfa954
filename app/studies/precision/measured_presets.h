// What the speed-against-error study measured for each fidelity preset, as committed in
// docs/precision/presets.toml (built into the program; one [[study]] per bed measured):
// `fluidbed check` prints the line of the case's preset from the bed nearest the case's.
#pragma once

#include "sim/case.h"

#include "app/studies/experiments.h"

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

// u_mf's bias at the case's preset against "resolved" as the nearest study measured it (the
// "u_mf X% +- H% (spread Y%)" of its errors): found = false where the table holds no such figure (a
// custom dt, a preset not measured). "resolved" is the reference: found, bias 0.
UmfDtBias measured_umf_bias(const sim::Case& setup);

// The u_mf figure of one preset's errors text: "u_mf X% +- H% (spread Y%)", or the form without
// the half-width (half_width 0) that studies wrote before it; found = false if neither is there.
UmfDtBias umf_bias_from_errors(const std::string& errors);

}  // namespace app
