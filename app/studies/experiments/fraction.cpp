// The fraction experiment (paper Figs. 6, 7): the naturally vertical gas velocity across the bed
// and the fluidized fraction of the cross-section against the angle.
#include "sim/analysis.h"

#include "render/chart.h"

#include "app/studies/experiments.h"
#include "app/studies/experiments/internal.h"
#include "app/studies/experiments/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace app {

using namespace detail;

namespace detail {

// u_mf of the vertical bed for the fluidized fraction: given, else Ergun with eps_mf = 0.45.
std::pair<double, std::string> fraction_threshold(const sim::Case& bed,
                                                  const ExperimentOptions& options) {
  if (options.umf > 0) return {options.umf, "given with --umf"};
  sim::Case vertical = bed;
  vertical.column.angle_deg = 0;
  sim::derive(vertical);
  return {vertical.derived.umf_ergun, "Ergun with eps_mf = 0.45, docs/model.md section 6"};
}

std::vector<FractionResult> fraction_section(Report& r, const std::vector<FluidizedAngle>& results,
                                             double umf0, const std::string& umf_source) {
  std::vector<FractionResult> out;
  nlohmann::json fractions = nlohmann::json::array(), gas = nlohmann::json::array();
  render::Chart profile;
  profile.title = "Naturally vertical superficial gas velocity across the bed";
  profile.x_label = "Y, m (0: upper wall)";
  profile.y_label = "gas velocity (vertical, superficial), m/s";
  profile.y_from_zero = true;
  int colour = 0;
  for (const FluidizedAngle& a : results) {
    FractionResult f;
    f.angle_deg = a.angle_deg;
    f.fraction = sim::fluidized_fraction(a.gas_y, a.gas_u, a.width, umf0);
    f.mean_vertical = sim::mean_of(a.gas_u, 0, a.gas_u.size());
    out.push_back(f);
    fractions.push_back({{"angle_deg", a.angle_deg},
                         {"fraction", f.fraction},
                         {"umf_threshold", umf0},
                         {"mean_vertical_velocity", f.mean_vertical}});
    nlohmann::json se = nlohmann::json::array();
    for (double e : a.gas_u_se) se.push_back(finite_or_null(e));
    gas.push_back({{"angle_deg", a.angle_deg},
                   {"z_lo", a.gas_z_lo},
                   {"z_hi", a.gas_z_hi},
                   {"y", a.gas_y},
                   {"vertical_superficial_velocity", a.gas_u},
                   {"standard_error", se}});
    render::Series s;
    s.label = angle_name(a.angle_deg);
    s.colour = curve_colour(colour++);
    s.x = a.gas_y;
    s.y = a.gas_u;
    for (double e : a.gas_u_se) s.y_error.push_back(std::isfinite(e) ? e : 0.0);
    profile.series.push_back(s);
  }
  if (!results.empty()) {
    render::Series threshold;
    threshold.label = "u_mf (vertical bed)";
    threshold.colour = 7;
    threshold.points = false;
    threshold.x = {0, results.front().width};
    threshold.y = {umf0, umf0};
    profile.series.push_back(threshold);
  }
  r.json["fluidized_fraction"] = fractions;
  r.json["gas_profiles"] = gas;
  r.json["fraction_threshold"] = {{"umf", umf0}, {"source", umf_source}};
  r.figure(profile, "gas_vz_vs_y.png");
  render::Chart versus;
  versus.title = "Fluidized fraction of the cross-section";
  versus.x_label = "angle of inclination, degrees";
  versus.y_label = "fluidized fraction";
  versus.x_from_zero = versus.y_from_zero = true;
  render::Series s;
  s.label = "FluidBed";
  for (const auto& f : out) {
    s.x.push_back(f.angle_deg);
    s.y.push_back(f.fraction);
  }
  versus.series.push_back(s);
  r.figure(versus, "fraction_vs_angle.png");

  std::ostringstream& md = r.md;
  md << "## Fractional fluidization (paper Figs. 6, 7)\n\n"
     << "The naturally vertical superficial gas velocity eps (u_z cos theta - u_y sin theta), "
        "time-averaged and averaged over the gas cells between 0.25 and 0.75 of the settled bed "
        "height (the paper: it hardly changes with height), against Y. The fluidized fraction is "
        "the share of the width where it reaches u_mf of the vertical bed, "
     << fixed(umf0, 2) << " m/s (" << umf_source
     << "; linear between cell centres). The paper finds the fraction falls slightly with the "
        "angle (its Fig. 7).\n\n"
     << "![gas velocity against Y](gas_vz_vs_y.png)\n![fraction against angle]"
        "(fraction_vs_angle.png)\n\n"
     << "| angle | fluidized fraction | mean vertical gas velocity | upper-wall cell | lower-wall "
        "cell |\n|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < out.size(); ++i)
    md << "| " << out[i].angle_deg << " | " << fixed(out[i].fraction, 3) << " | "
       << fixed(out[i].mean_vertical, 2) << " m/s | "
       << fixed(results[i].gas_u.empty() ? std::nan("") : results[i].gas_u.front(), 2) << " | "
       << fixed(results[i].gas_u.empty() ? std::nan("") : results[i].gas_u.back(), 2) << " |\n";
  md << "\n";
  return out;
}

}  // namespace detail

int experiment_fraction(const sim::Case& bed, const ExperimentOptions& options,
                        const std::filesystem::path& out_dir) {
  const auto [umf0, source] = fraction_threshold(bed, options);
  return fluidized_experiment(
      bed, options, out_dir, 1, "Fractional fluidization", "fraction",
      [&, umf0 = umf0, source = source](Report& r, const std::vector<FluidizedAngle>& results,
                                        const FluidizedRun&) {
        for (const auto& f : fraction_section(r, results, umf0, source))
          std::fprintf(stderr, "  %4.0f deg: fluidized fraction %.3f (u_mf %.2f m/s)\n",
                       f.angle_deg, f.fraction, umf0);
      });
}

}  // namespace app
