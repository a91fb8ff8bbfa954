#include "app/studies/precision/measured_presets.h"

#include "sim/fidelity.h"

#include <toml++/toml.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace app {
namespace {

// The study whose bed is nearest the case's in particle count (by ratio), null if none.
const toml::table* nearest_study(const toml::table& table, int particles) {
  const toml::array* studies = table["study"].as_array();
  if (!studies) return nullptr;
  const toml::table* best = nullptr;
  double best_distance = std::numeric_limits<double>::infinity();
  for (const toml::node& node : *studies) {
    const toml::table* s = node.as_table();
    if (!s) continue;
    const double n = (*s)["particles"].value_or(0.0);
    const double distance = n > 0 && particles > 0 ? std::fabs(std::log(n / particles))
                                                   : std::numeric_limits<double>::max();
    if (distance < best_distance) {
      best_distance = distance;
      best = s;
    }
  }
  return best;
}

toml::table built_in_table() {
  try {
    return toml::parse(measured_presets_toml(), std::string_view("docs/precision/presets.toml"));
  } catch (const toml::parse_error& e) {
    throw std::runtime_error(std::string("built-in docs/precision/presets.toml: ") +
                             std::string(e.description()));
  }
}

}  // namespace

UmfDtBias umf_bias_from_errors(const std::string& errors) {
  UmfDtBias out;
  // "u_mf X% +- H% (spread Y%)" (H: the 95% half-width), or "u_mf X% (spread Y%)" from a study
  // written before the half-widths.
  const std::size_t at = errors.find("u_mf ");
  if (at == std::string::npos) return out;
  const char* text = errors.c_str() + at;
  double relative = 0, half_width = 0, spread = 0;
  if (std::sscanf(text, "u_mf %lf%% +- %lf%% (spread %lf%%)", &relative, &half_width, &spread) !=
      3) {
    half_width = 0;
    if (std::sscanf(text, "u_mf %lf%% (spread %lf%%)", &relative, &spread) != 2) return out;
  }
  out.found = true;
  out.relative = relative / 100;
  out.half_width = half_width / 100;
  out.spread = spread / 100;
  return out;
}

UmfDtBias measured_umf_bias(const sim::Case& setup) {
  UmfDtBias out;
  if (setup.time.fidelity == sim::Fidelity::custom) return out;
  const std::string name(sim::fidelity_preset(setup.time.fidelity).name);
  const toml::table table = built_in_table();
  const toml::table* study = nearest_study(table, setup.particles.count);
  if (!study) return out;
  out.source = "docs/precision/presets.toml, " + (*study)["date"].value_or(std::string("?")) +
               ", " + (*study)["bed"].value_or(std::string("?"));
  if (name == "resolved") {
    out.found = true;
    return out;
  }
  const toml::array* presets = (*study)["preset"].as_array();
  if (!presets) return out;
  for (const toml::node& node : *presets) {
    const toml::table* p = node.as_table();
    if (!p || (*p)["name"].value_or(std::string()) != name) continue;
    UmfDtBias read = umf_bias_from_errors((*p)["errors"].value_or(std::string()));
    read.source = out.source;
    return read;
  }
  return out;
}

std::string measured_preset_summary(const sim::Case& setup) {
  const std::string name(sim::fidelity_preset(setup.time.fidelity).name);
  if (setup.time.fidelity == sim::Fidelity::custom)
    return "time.fidelity = \"custom\" is not a measured preset: the dt and gas_every ladders of "
           "docs/precision/report.md give what a custom step costs and buys.";
  const toml::table table = built_in_table();
  const toml::table* study = nearest_study(table, setup.particles.count);
  if (!study)
    return "docs/precision/presets.toml holds no study; run `fluidbed precision` to measure the "
           "presets.";
  const std::string date = (*study)["date"].value_or(std::string("?"));
  const std::string bed = (*study)["bed"].value_or(std::string("?"));
  const std::string command = (*study)["command"].value_or(std::string("?"));
  const toml::array* presets = (*study)["preset"].as_array();
  if (presets) {
    for (const toml::node& node : *presets) {
      const toml::table* p = node.as_table();
      if (!p || (*p)["name"].value_or(std::string()) != name) continue;
      char cost[160];
      std::snprintf(cost, sizeof cost, "%.2f wall s per simulated s (%.2fx the speed of \"paper\")",
                    (*p)["wall_per_sim"].value_or(0.0), (*p)["speedup_over_paper"].value_or(0.0));
      std::string out =
          "Measured for time.fidelity = \"" + name + "\" (docs/precision/presets.toml, " + date +
          ", " + bed + ", the measured bed nearest this case's " +
          std::to_string(setup.particles.count) + " particles; `" + command + "`): " + cost;
      const std::string errors = (*p)["errors"].value_or(std::string());
      if (name == "resolved")
        out += "; the reference the other presets' errors are measured against.";
      else
        out += "; against \"resolved\": " + errors + ".";
      return out;
    }
  }
  return "time.fidelity = \"" + name + "\" is not in docs/precision/presets.toml (" + date + ", " +
         bed + "); run `fluidbed precision` to measure it.";
}

}  // namespace app
