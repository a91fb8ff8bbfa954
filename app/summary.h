// JSON pieces shared by run summaries and benchmarks.
#pragma once

#include "sim/case.h"
#include "sim/diagnostics.h"
#include "sim/step.h"

#include <nlohmann/json.hpp>

namespace app {

nlohmann::json case_echo(const sim::Case& setup);  // {"case_file", "case_toml", "derived": {...}}
nlohmann::json diagnostics_json(const sim::Diagnostics& d);
nlohmann::json settle_json(const sim::SettleReport& rep, const sim::Diagnostics& settled,
                           double particles);

}  // namespace app
