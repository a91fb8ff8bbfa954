#include "app/run/summary.h"

#include "app/run/version.h"

namespace app {

nlohmann::json case_echo(const sim::Case& setup) {
  const sim::Derived& d = setup.derived;
  nlohmann::json j;
  j["fluidbed"] = build_json();
  j["case_file"] = setup.source;
  j["case_toml"] = sim::to_toml(setup);
  j["derived"] = {{"particle_mass", d.particle_mass},
                  {"contact_time_pp", d.contact_time_pp},
                  {"contact_time_pw", d.contact_time_pw},
                  {"dt", d.dt},
                  {"steps_per_contact", d.steps_per_contact},
                  {"stability_limit", d.stability_limit},
                  {"expected_bed_height", d.expected_bed_height},
                  {"bed_weight_per_area", d.bed_weight_per_area}};
  return j;
}

nlohmann::json diagnostics_json(const sim::Diagnostics& d) {
  return {{"time", d.time},
          {"step", d.step},
          {"kinetic_energy", d.kinetic_energy},
          {"rotational_energy", d.rotational_energy},
          {"rms_speed", d.rms_speed},
          {"max_speed", d.max_speed},
          {"contacts", d.contacts},
          {"wall_contacts", d.wall_contacts},
          {"max_overlap", d.max_overlap},
          {"bottom_overlap", d.bottom_overlap},
          {"bed_height", d.bed_height},
          {"solid_fraction", d.solid_fraction},
          {"voidage", d.voidage},
          {"com", {d.com_x, d.com_y, d.com_z}},
          {"momentum", {d.momentum_x, d.momentum_y, d.momentum_z}},
          {"list_builds", d.list_builds},
          {"inlet_velocity", d.inlet_velocity},
          {"pressure_drop", d.pressure_drop},
          {"eps_mean", d.eps_mean},
          {"eps_min", d.eps_min},
          {"floor_cells", d.floor_cells},
          {"mass_residual", d.mass_residual},
          {"gas_momentum", {d.gas_momentum_y, d.gas_momentum_z}},
          {"drag", {d.drag_y, d.drag_z}}};
}

nlohmann::json settle_json(const sim::SettleReport& rep, const sim::Diagnostics& settled,
                           double particles) {
  return {
      {"settled", rep.settled},
      {"simulated_seconds", rep.time},
      {"steps", rep.steps},
      {"wall_seconds", rep.wall_seconds},
      {"particle_steps_per_second",
       rep.wall_seconds > 0 ? particles * static_cast<double>(rep.steps) / rep.wall_seconds : 0},
      {"rms_speed", rep.rms_speed},
      {"max_speed", rep.max_speed},
      {"bed_height", settled.bed_height},
      {"solid_fraction", settled.solid_fraction},
      {"voidage", settled.voidage},
      {"max_overlap", settled.max_overlap},
      {"bottom_overlap", settled.bottom_overlap}};
}

nlohmann::json bubbles_json(const sim::BubbleSummary& s) {
  return {{"snapshots", s.snapshots},
          {"what",
           "bubbles: voids narrower than the column, in snapshots without a slug or a plug; the "
           "bubbles of slugging snapshots are counted in slug_observations and slug_tracks and "
           "left out of the diameters and rise statistics"},
          {"bubbles", s.bubbles},
          {"slug_observations", s.slug_observations},
          {"slug_tracks", s.slug_tracks},
          {"bubbles_per_snapshot", s.bubbles_per_snapshot},
          {"mean_diameter", s.mean_diameter},
          {"tracks", s.tracks},
          {"births", s.births},
          {"merges", s.merges},
          {"splits", s.splits},
          {"eruptions", s.eruptions},
          {"disappearances", s.disappearances},
          {"pockets", s.pockets},
          {"rise_tracks", s.rise_tracks},
          {"rise_velocity_mean", s.rise_velocity_mean},
          {"rise_coefficient_mean", s.rise_coefficient_mean},
          {"rise_coefficient_sd", s.rise_coefficient_sd},
          {"rise_velocity_sd", s.rise_velocity_sd},
          {"bubbling_fraction", s.bubbling_fraction},
          {"slug_fraction", s.slug_fraction}};
}

}  // namespace app
