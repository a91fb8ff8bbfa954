// `fluidbed precision CASE --out DIR`: the speed-against-error study. Every knob's ladder run from
// one settled bed per pouring, each quantity of interest compared with the ladder's most resolved
// rung over the pourings, the cost of each rung measured in the same run. Writes DIR/results.json,
// DIR/report.md with one work-precision figure per quantity, and DIR/presets.toml (the measured
// cost and error of each fidelity preset, which `fluidbed check` prints from its committed copy,
// docs/precision/presets.toml).
#pragma once

#include "sim/case.h"

#include "app/studies/precision/options.h"

#include <filesystem>
#include <string>
#include <vector>

namespace app {

// The speed of one unit when `jobs` units share the machine, for the plan's estimate: the median
// over the 90 unit x pourings of the committed studies (docs/precision, 2 units on 2 cores of the
// 2-vCPU machine that ran them; its speed drifts by +-30%).
inline constexpr double kPlanRate = 3.9e6;  // particle steps / s

// Runs the study and writes its files; returns 0. Where the case names an experiment.ladder_bed
// (app/precision/tiers.cpp), the presets run on this bed (out_dir) and every other knob's ladder on
// that bed tilted to this angle (out_dir/ladders), and out_dir/report.md reports both. The study's
// own check (the neighbour skin must change nothing beyond the pouring spread) is reported in
// report.md and results.json
// ("self_check"), and on stderr when it fails.
int precision_study(const sim::Case& bed, const PrecisionOptions& options,
                    const std::filesystem::path& out_dir);

}  // namespace app
