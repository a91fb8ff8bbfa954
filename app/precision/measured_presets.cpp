#include "app/precision/measured_presets.h"

#include "sim/fidelity.h"

#include <toml++/toml.h>

#include <cstdio>
#include <stdexcept>

namespace app {

std::string measured_preset_summary(const sim::Case& setup) {
  const std::string name(sim::fidelity_preset(setup.time.fidelity).name);
  if (setup.time.fidelity == sim::Fidelity::custom)
    return "time.fidelity = \"custom\" is not a measured preset: the dt and gas_every ladders of "
           "docs/precision/report.md give what a custom step costs and buys.";
  toml::table table;
  try {
    table = toml::parse(measured_presets_toml(), std::string_view("docs/precision/presets.toml"));
  } catch (const toml::parse_error& e) {
    throw std::runtime_error(std::string("built-in docs/precision/presets.toml: ") +
                             std::string(e.description()));
  }
  const std::string date = table["date"].value_or(std::string("?"));
  const std::string bed = table["bed"].value_or(std::string("?"));
  const std::string command = table["command"].value_or(std::string("?"));
  const toml::array* presets = table["preset"].as_array();
  if (presets) {
    for (const toml::node& node : *presets) {
      const toml::table* p = node.as_table();
      if (!p || (*p)["name"].value_or(std::string()) != name) continue;
      char cost[160];
      std::snprintf(cost, sizeof cost, "%.2f wall s per simulated s (%.2fx the speed of \"paper\")",
                    (*p)["wall_per_sim"].value_or(0.0), (*p)["speedup_over_paper"].value_or(0.0));
      std::string out = "Measured for time.fidelity = \"" + name +
                        "\" (docs/precision/presets.toml, " + date + ", " + bed + "; `" + command +
                        "`): " + cost;
      const std::string errors = (*p)["errors"].value_or(std::string());
      if (name == "resolved")
        out += "; the reference the other presets' errors are measured against.";
      else
        out += "; against \"resolved\": " + errors + ".";
      return out;
    }
  }
  return "time.fidelity = \"" + name + "\" is not in docs/precision/presets.toml (" + date +
         "); run `fluidbed precision` to measure it.";
}

}  // namespace app
