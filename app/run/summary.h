// JSON pieces shared by run summaries and benchmarks.
#pragma once

#include "sim/analysis/bubbles.h"
#include "sim/case.h"
#include "sim/diagnostics.h"
#include "sim/step.h"

#include <nlohmann/json.hpp>

namespace app {

nlohmann::json case_echo(const sim::Case& setup);  // {"case_file", "case_toml", "derived": {...}}
nlohmann::json diagnostics_json(const sim::Diagnostics& d);
nlohmann::json settle_json(const sim::SettleReport& rep, const sim::Diagnostics& settled,
                           double particles);
nlohmann::json bubbles_json(const sim::BubbleSummary& s);  // NaN (nothing to average) as null

}  // namespace app
