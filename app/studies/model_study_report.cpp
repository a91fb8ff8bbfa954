// The model study's report (app/studies/model_study.h): results.json, report.md, the figure.
#include "sim/angles.h"

#include "render/chart.h"

#include "app/run/output_files.h"
#include "app/run/version.h"
#include "app/studies/experiments/codec.h"
#include "app/studies/experiments/report.h"
#include "app/studies/model_study.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace app {

namespace {

using detail::finite_or_null;
using detail::fixed;
using detail::plus_minus;

// One setting over its pourings.
struct Row {
  const ModelSetting* setting = nullptr;
  std::vector<const ModelUnit*> units;
  MeanSpread weight, fit, onset, eps_mf, settled, readout_spread;
  double plateau_worst = 0;
  int lid = 0, walls = 0, levels = 0, snapshots = 0, bubbles = 0, slugs = 0, plugs = 0, none = 0;
  // The quoted u_mf error (the weight read-out): the pouring spread, the read-out spread and the
  // fit's statistics in quadrature.
  double umf_error = NAN;
};

Row summarise(const ModelSetting& s, const std::vector<ModelUnit>& units) {
  Row r;
  r.setting = &s;
  std::vector<double> weight, fit, onset, eps, settled, spread, stat;
  for (const ModelUnit& u : units) {
    if (u.setting != s.name) continue;
    r.units.push_back(&u);
    weight.push_back(u.sweep.readouts.weight);
    fit.push_back(u.sweep.readouts.fit);
    onset.push_back(u.sweep.readouts.onset);
    eps.push_back(u.sweep.eps_mf);
    settled.push_back(u.sweep.settled_height);
    spread.push_back(u.sweep.readouts.spread);
    stat.push_back(u.sweep.umf_uncertainty_statistical);
    r.plateau_worst = std::max(r.plateau_worst, u.plateau_worst);
    r.lid += u.lid_levels;
    r.walls += u.wall_levels;
    r.levels += static_cast<int>(u.sweep.levels.size());
    r.snapshots += u.snapshots;
    r.bubbles += u.bubbles;
    r.slugs += u.slugs;
    r.plugs += u.plugs;
    r.none += u.none;
  }
  r.weight = spread_of(weight);
  r.fit = spread_of(fit);
  r.onset = spread_of(onset);
  r.eps_mf = spread_of(eps);
  r.settled = spread_of(settled);
  r.readout_spread = spread_of(spread);
  const MeanSpread st = spread_of(stat);
  const double pouring = std::isfinite(r.weight.sd) ? r.weight.sd : 0.0;
  r.umf_error = std::sqrt(pouring * pouring + r.readout_spread.mean * r.readout_spread.mean +
                          st.mean * st.mean);
  return r;
}

std::string percent(int part, int whole) {
  return whole > 0 ? std::to_string(static_cast<int>(std::lround(100.0 * part / whole))) : "-";
}

// dP / (W cos theta) against U, the mean over each setting's pourings (the levels are the same).
void chart(detail::Report& r, const std::vector<Row>& rows) {
  render::Chart c =
      detail::zeroed_chart("Defluidization: dP over the bed's weight (mean over the pourings)",
                           "U, m/s", "dP / (W cos theta / A)");
  int colour = 0;
  for (const Row& row : rows) {
    if (row.units.empty()) continue;
    std::map<double, std::pair<double, int>> at;
    for (const ModelUnit* u : row.units) {
      const double w = u->sweep.weight_per_area * std::cos(sim::radians(u->sweep.angle_deg));
      for (const UmfLevel& l : u->sweep.levels) {
        at[l.u].first += l.dp / w;
        ++at[l.u].second;
      }
    }
    render::Series s;
    s.label = row.setting->name;
    s.colour = detail::curve_colour(colour++);
    for (const auto& [u, sum] : at) {
      s.x.push_back(u);
      s.y.push_back(sum.first / sum.second);
    }
    c.series.push_back(s);
  }
  r.figure(c, "dp_over_weight.png");
}

nlohmann::json row_json(const Row& r) {
  return {{"setting", r.setting->name},
          {"what", r.setting->what},
          {"overrides", r.setting->overrides},
          {"pourings", r.units.size()},
          {"umf_weight", finite_or_null(r.weight.mean)},
          {"umf_weight_sd", finite_or_null(r.weight.sd)},
          {"umf_fit", finite_or_null(r.fit.mean)},
          {"umf_fit_sd", finite_or_null(r.fit.sd)},
          {"umf_onset", finite_or_null(r.onset.mean)},
          {"umf_onset_sd", finite_or_null(r.onset.sd)},
          {"umf_error", finite_or_null(r.umf_error)},
          {"eps_mf", finite_or_null(r.eps_mf.mean)},
          {"eps_mf_sd", finite_or_null(r.eps_mf.sd)},
          {"settled_height", finite_or_null(r.settled.mean)},
          {"settled_height_sd", finite_or_null(r.settled.sd)},
          {"lid_levels", r.lid},
          {"wall_levels", r.walls},
          {"levels", r.levels},
          {"plateau_worst", r.plateau_worst},
          {"snapshots", r.snapshots},
          {"bubbles", r.bubbles},
          {"slugs", r.slugs},
          {"plugs", r.plugs},
          {"none", r.none}};
}

}  // namespace

void write_model_study(const sim::Case& bed, const std::vector<ModelSetting>& settings,
                       const std::vector<ModelUnit>& units, const ModelStudyOptions& options,
                       const std::filesystem::path& out_dir, const std::string& command,
                       double wall_seconds, int jobs) {
  detail::Report r = detail::make_report(bed, out_dir);
  std::vector<Row> rows;
  for (const ModelSetting& s : settings) rows.push_back(summarise(s, units));
  chart(r, rows);
  nlohmann::json unit_json = nlohmann::json::array();
  for (const ModelUnit& u : units)
    unit_json.push_back(
        {{"setting", u.setting},
         {"seed", u.seed},
         {"sweep", u.sweep},
         {"lid_levels", u.lid_levels},
         {"wall_levels", u.wall_levels},
         {"plateau_worst", u.plateau_worst},
         {"plateau_levels", u.plateau_levels},
         {"umf_weight_over_ergun", finite_or_null(u.sweep.readouts.weight / u.sweep.ergun_g)},
         {"snapshots", u.snapshots},
         {"none", u.none},
         {"bubbles", u.bubbles},
         {"slugs", u.slugs},
         {"plugs", u.plugs},
         {"wall_seconds", u.wall_seconds}});
  nlohmann::json summary = nlohmann::json::array();
  for (const Row& row : rows) summary.push_back(row_json(row));
  nlohmann::json out = {{"command", command},
                        {"fluidbed", build_json()},
                        {"wall_seconds", wall_seconds},
                        {"jobs", jobs},
                        {"angle_deg", options.angle_deg},
                        {"pourings", options.seeds},
                        {"quick", options.quick},
                        {"summary", summary},
                        {"units", unit_json}};
  write_file_atomic(out_dir / "results.json", out.dump(1) + "\n");

  std::ostringstream& md = r.md;
  const double paper = r.reference.umf_at(options.angle_deg);
  md << "# The unstated bed: a model study at " << options.angle_deg << " degrees\n\n"
     << "Command: `" << command << "` (" << fixed(wall_seconds, 0) << " s wall, " << jobs
     << " unit(s) at a time). Each setting is the case with the `--set` overrides listed, run "
     << options.seeds << " pouring(s) (particles.seed, +1, ...): the u_mf sweep ("
     << (options.quick ? "quick" : "the case's [experiment] levels and holds")
     << "), then on the same bed the bubbling velocity " << bed.experiment.velocity
     << " m/s, whose voids are classified every " << bed.experiment.sample_every
     << " s (sim/analysis/voids.h). These are sensitivities of the model to knobs the paper "
        "does not state, not errors.\n\n"
     << "Columns: u_mf by the three read-outs (*weight*: the fixed-bed fit meets W cos theta / "
        "A; *fit*: the break point; *onset*: where dP stops changing), mean +- the pourings' "
        "standard deviation; *error* the quoted 1-sigma of the weight read-out: the pouring "
        "spread, the read-out spread and the fit's statistics in quadrature (the dt and hold "
        "biases are in docs/speed_against_error.md); *held*: levels above 1.2 W over all "
        "pourings, with the bed against the lid / carried by the walls; *worst plateau*: the "
        "largest |dP / W - 1| over the levels above 1.15 u_mf; the regime: the share of the "
        "analysed snapshots with bubbles / a slug / a plug. "
     << (std::isfinite(paper) ? "The paper: u_mf " + fixed(paper, 1) +
                                    " m/s, a flat plateau at the weight, bubbles that "
                                    "coalesce into slugs at 4 m/s."
                              : detail::no_reference_note(r.reference))
     << "\n\n![dP over the weight against U](dp_over_weight.png)\n\n"
     << "| setting | u_mf weight | fit | onset | error | eps_mf | settled bed, m | held (lid, "
        "walls) / levels | worst plateau | bubbles / slug / plug, % |\n"
     << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& row : rows)
    md << "| `" << row.setting->name << "` | " << plus_minus(row.weight, 2) << " | "
       << plus_minus(row.fit, 2) << " | " << plus_minus(row.onset, 2) << " | "
       << fixed(row.umf_error, 2) << " | " << plus_minus(row.eps_mf, 3) << " | "
       << plus_minus(row.settled, 3) << " | " << row.lid << ", " << row.walls << " / " << row.levels
       << " | " << fixed(row.plateau_worst, 2) << " | " << percent(row.bubbles, row.snapshots)
       << " / " << percent(row.slugs, row.snapshots) << " / " << percent(row.plugs, row.snapshots)
       << " |\n";
  md << "\nThe settings:\n\n";
  for (const Row& row : rows) {
    md << "- `" << row.setting->name << "`: " << row.setting->what;
    if (!row.setting->overrides.empty()) {
      md << " (";
      for (std::size_t k = 0; k < row.setting->overrides.size(); ++k)
        md << (k ? ", " : "") << "`" << row.setting->overrides[k] << "`";
      md << ")";
    }
    md << "\n";
  }
  write_file_atomic(out_dir / "report.md", md.str());
  std::fprintf(stderr, "wrote %s: results.json, report.md, dp_over_weight.png (%.0f s)\n",
               out_dir.string().c_str(), wall_seconds);
}

}  // namespace app
