// The u_mf experiment (paper Fig. 2): the defluidization sweep at each angle, u_mf detected from
// it next to Ergun and Wen-Yu; its section of the report.
#include "sim/analysis.h"
#include "sim/angles.h"
#include "sim/clock.h"
#include "sim/diagnostics.h"
#include "sim/step.h"

#include "render/chart.h"

#include "app/run/output_files.h"
#include "app/studies/experiments.h"
#include "app/studies/experiments/internal.h"
#include "app/studies/experiments/jobs.h"
#include "app/studies/experiments/report.h"
#include "app/studies/interrupted.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace app {

using namespace detail;

namespace {

constexpr double kLidSupported = 1.2;  // dP / (weight per area x cos theta) above: lid-supported

// Whether a particle touches the column's top (the lid) now.
bool touches_lid(const sim::State& s) {
  const sim::Particles& p = s.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.z[i] + p.radius[i] >= s.box.lz) return true;
  return false;
}

}  // namespace

UmfSweep UmfSweep::of(const sim::ExperimentConfig& e) {
  UmfSweep s;
  s.fluidize_velocity = e.fluidize_velocity;
  s.fluidize_time = e.fluidize_time;
  s.levels = e.umf_levels;
  s.hold = e.umf_hold;
  s.skip = e.umf_skip;
  return s;
}

UmfSweep UmfSweep::quick() {
  UmfSweep s;
  s.fluidize_time = 0.4;
  s.levels = {4.5, 3.5, 3.0, 2.5, 2.0, 1.5, 1.0, 0.5};
  s.hold = 0.3;
  s.skip = 0.1;
  s.batches = 6;
  return s;
}

sim::UmfFit fit_umf_levels(const std::vector<UmfLevel>& levels, double UmfLevel::*dp,
                           double UmfLevel::*dp_se) {
  std::vector<sim::PressureLevel> curve = {{0.0, 0.0, 0.0}};
  bool have_se = true;
  for (const auto& l : levels)
    if (!l.lid_supported) have_se = have_se && std::isfinite(l.*dp_se) && l.*dp_se > 0;
  double smallest = 1e300;
  for (const auto& l : levels) {
    if (l.lid_supported) continue;
    curve.push_back({l.u, l.*dp, have_se ? l.*dp_se : 0.0});
    smallest = std::min(smallest, l.*dp_se);
  }
  if (have_se) curve[0].dp_se = smallest;  // U = 0 is exact; the smallest error keeps it finite
  return sim::detect_umf(curve);           // sorts by U
}

UmfAngle run_umf_sweep(const sim::Case& bed, double angle_deg, const UmfSweep& sweep,
                       bool progress) {
  const auto wall0 = Clock::now();
  GasRun run = start_gas_run(bed, angle_deg, sweep.fluidize_velocity);
  UmfAngle out = detail::sweep_bed(run, sweep, progress);
  out.wall_seconds = seconds_since(wall0);
  return out;
}

namespace detail {

UmfAngle sweep_bed(GasRun& run, const UmfSweep& sweep, bool progress) {
  const auto wall0 = Clock::now();
  const sim::Case& c = run.c;
  const double angle_deg = c.column.angle_deg;
  sim::State& state = run.state;
  state.controls.inlet_velocity = sweep.fluidize_velocity;
  const auto steps_for = [&](double seconds) { return run.steps_for(seconds); };
  UmfAngle out;
  out.angle_deg = angle_deg;
  out.weight_per_area = c.derived.bed_weight_per_area / std::cos(sim::radians(angle_deg));
  out.settled = run.settle.settled;
  char label[48];
  std::snprintf(label, sizeof label, "u_mf sweep %g deg", angle_deg);
  const double total_time = c.experiment.gas_ramp + sweep.fluidize_time +
                            sweep.hold * static_cast<double>(sweep.levels.size());
  ProgressLine line(label, total_time, progress);
  const double t_start = state.time;
  line.update_steps(0, state.step, state.particles.size());  // the rate counts from here
  // The gas ramp (experiment.gas_ramp, the run's inlet schedule), then the fluidizing hold; the
  // levels after it are set one by one.
  if (c.experiment.gas_ramp > 0 && !state.inlet_schedule.empty())
    for (std::int64_t k = 0, n = steps_for(c.experiment.gas_ramp); k < n; ++k) study_step(state);
  state.inlet_schedule.clear();
  state.controls.inlet_velocity = sweep.fluidize_velocity;
  for (std::int64_t k = 0, n = steps_for(sweep.fluidize_time); k < n; ++k) study_step(state);

  for (double u : sweep.levels) {
    state.controls.inlet_velocity = u;
    for (std::int64_t k = 0, n = steps_for(sweep.skip); k < n; ++k) study_step(state);
    std::vector<double> dp;
    double speed2 = 0;
    std::int64_t speed_samples = 0, lid_samples = 0;
    for (std::int64_t k = 0, n = steps_for(sweep.hold - sweep.skip); k < n; ++k) {
      study_step(state);
      dp.push_back(state.gas.stats.pressure_drop);
      if (k % 10 == 0) {
        speed2 += sim::speed_stats(state.particles).mean_square;
        ++speed_samples;
        if (touches_lid(state)) ++lid_samples;
      }
    }
    UmfLevel level;
    level.u = u;
    const sim::CorrelatedMean m = sim::correlated_mean(dp);
    level.dp = m.mean;
    level.dp_se = m.se;
    level.dp_tau_int = m.tau_int * state.dt;
    level.dp_se_reliable = m.reliable;
    level.dp_se_batch = sim::batch_se(dp, sweep.batches);
    level.dp_first_half = sim::mean_of(dp, 0, dp.size() / 2);
    level.dp_second_half = sim::mean_of(dp, dp.size() / 2, dp.size());
    const sim::Diagnostics d = sim::compute_diagnostics(state);
    level.voidage = 1.0 - d.solid_fraction;
    level.bed_height = d.bed_height;
    level.particle_speed =
        speed_samples > 0 ? std::sqrt(speed2 / static_cast<double>(speed_samples)) : 0.0;
    level.lid_contact = speed_samples > 0
                            ? static_cast<double>(lid_samples) / static_cast<double>(speed_samples)
                            : 0.0;
    out.levels.push_back(level);
    line.update_steps(state.time - t_start, state.step, state.particles.size());
  }
  line.finish();

  const double weight_cos = out.weight_per_area * std::cos(sim::radians(angle_deg));
  for (auto& l : out.levels) l.lid_supported = l.dp > kLidSupported * weight_cos;
  out.fit = fit_umf_levels(out.levels);
  out.readouts = sim::umf_readouts(out.fit, weight_cos);
  out.settled_height = run.settled_height;
  out.umf_uncertainty_statistical =
      std::hypot(out.fit.umf_uncertainty, out.fit.umf_break_uncertainty);
  out.plateau_dp_uncertainty_statistical =
      std::hypot(out.fit.plateau_dp_uncertainty, out.fit.plateau_dp_break_uncertainty);
  // The protocol term (experiments.h): the same fit on each half of the held windows, the same
  // levels and weights. A half that no break fits leaves the term (and the total) NaN.
  double umf_protocol = std::nan(""), plateau_protocol = std::nan("");
  try {
    out.fit_first_half = fit_umf_levels(out.levels, &UmfLevel::dp_first_half);
    out.fit_second_half = fit_umf_levels(out.levels, &UmfLevel::dp_second_half);
    umf_protocol = std::abs(out.fit_second_half.umf - out.fit_first_half.umf) / 2;
    plateau_protocol = std::abs(out.fit_second_half.plateau_dp - out.fit_first_half.plateau_dp) / 2;
  } catch (const std::invalid_argument&) {
    out.fit_first_half.umf = out.fit_second_half.umf = std::nan("");
    out.fit_first_half.plateau_dp = out.fit_second_half.plateau_dp = std::nan("");
  }
  out.umf_uncertainty_protocol = umf_protocol;
  out.plateau_dp_uncertainty_protocol = plateau_protocol;
  out.umf_uncertainty = std::hypot(out.umf_uncertainty_statistical, umf_protocol);
  out.plateau_dp_uncertainty = std::hypot(out.plateau_dp_uncertainty_statistical, plateau_protocol);
  // eps_mf: the voidage interpolated at u_mf between the levels around it.
  std::vector<UmfLevel> by_u;
  for (const auto& l : out.levels)
    if (!l.lid_supported) by_u.push_back(l);
  std::sort(by_u.begin(), by_u.end(), [](const auto& a, const auto& b) { return a.u < b.u; });
  out.eps_mf = by_u.front().voidage;
  for (std::size_t i = 1; i < by_u.size(); ++i) {
    if (by_u[i].u >= out.fit.umf) {
      const double w = (out.fit.umf - by_u[i - 1].u) / (by_u[i].u - by_u[i - 1].u);
      out.eps_mf =
          by_u[i - 1].voidage + std::clamp(w, 0.0, 1.0) * (by_u[i].voidage - by_u[i - 1].voidage);
      break;
    }
    out.eps_mf = by_u[i].voidage;
  }
  const sim::BedMaterial material{c.particles.diameter, c.particles.density, c.gas.density,
                                  c.gas.viscosity};
  out.ergun_g = sim::ergun_umf(material, out.eps_mf, sim::kGravity);
  out.ergun_g_cos =
      sim::ergun_umf(material, out.eps_mf, sim::kGravity * std::cos(sim::radians(angle_deg)));
  out.wen_yu = sim::wen_yu_umf(material, sim::kGravity);
  out.wall_seconds = sim::seconds_since(wall0);
  return out;
}

namespace {

// results.json: "umf" (per angle, with its levels) and "sweep".
void umf_json(Report& r, const UmfSweep& sweep, const std::vector<UmfAngle>& results) {
  nlohmann::json umf = nlohmann::json::array();
  for (const UmfAngle& a : results) {
    nlohmann::json levels = nlohmann::json::array();
    for (const auto& l : a.levels)
      levels.push_back({{"u", l.u},
                        {"dp", l.dp},
                        {"dp_se", finite_or_null(l.dp_se)},
                        {"dp_tau_int", finite_or_null(l.dp_tau_int)},
                        {"dp_se_reliable", l.dp_se_reliable},
                        {"dp_se_batch", finite_or_null(l.dp_se_batch)},
                        {"dp_first_half", l.dp_first_half},
                        {"dp_second_half", l.dp_second_half},
                        {"voidage", l.voidage},
                        {"bed_height", l.bed_height},
                        {"particle_speed", l.particle_speed},
                        {"lid_supported", l.lid_supported},
                        {"lid_contact", l.lid_contact}});
    const double cos_t = std::cos(sim::radians(a.angle_deg));
    umf.push_back(
        {{"angle_deg", a.angle_deg},
         {"umf", a.fit.umf},
         {"umf_uncertainty", finite_or_null(a.umf_uncertainty)},
         {"umf_uncertainty_statistical", a.umf_uncertainty_statistical},
         {"umf_uncertainty_protocol", finite_or_null(a.umf_uncertainty_protocol)},
         {"umf_uncertainty_fit", a.fit.umf_uncertainty},
         {"umf_uncertainty_break", a.fit.umf_break_uncertainty},
         {"umf_first_half", finite_or_null(a.fit_first_half.umf)},
         {"umf_second_half", finite_or_null(a.fit_second_half.umf)},
         {"umf_weight", finite_or_null(a.readouts.weight)},
         {"umf_onset", finite_or_null(a.readouts.onset)},
         {"umf_readout_spread", finite_or_null(a.readouts.spread)},
         {"onset_plateau_dp", finite_or_null(a.readouts.onset_plateau_dp)},
         {"onset_levels", a.readouts.onset_levels},
         {"settled_height", a.settled_height},
         {"eps_mf", a.eps_mf},
         {"plateau_dp", a.fit.plateau_dp},
         {"plateau_dp_uncertainty", finite_or_null(a.plateau_dp_uncertainty)},
         {"plateau_dp_uncertainty_statistical", a.plateau_dp_uncertainty_statistical},
         {"plateau_dp_uncertainty_protocol", finite_or_null(a.plateau_dp_uncertainty_protocol)},
         {"plateau_dp_uncertainty_fit", a.fit.plateau_dp_uncertainty},
         {"plateau_dp_uncertainty_break", a.fit.plateau_dp_break_uncertainty},
         {"plateau_over_weight", a.fit.plateau_dp / a.weight_per_area},
         {"plateau_over_weight_cos", a.fit.plateau_dp / (a.weight_per_area * cos_t)},
         {"weight_per_area", a.weight_per_area},
         {"ergun_umf_g", a.ergun_g},
         {"umf_over_ergun", a.fit.umf / a.ergun_g},
         {"ergun_umf_g_cos", a.ergun_g_cos},
         {"wen_yu_umf", a.wen_yu},
         {"paper_umf", finite_or_null(r.reference.umf_at(a.angle_deg))},
         {"break_in_gap", a.fit.break_in_gap},
         {"settled", a.settled},
         {"wall_seconds", a.wall_seconds},
         {"levels", levels}});
  }
  r.json["umf"] = umf;
  r.json["sweep"] = nlohmann::json({{"fluidize_velocity", sweep.fluidize_velocity},
                                    {"fluidize_time", sweep.fluidize_time},
                                    {"levels", sweep.levels},
                                    {"hold", sweep.hold},
                                    {"skip", sweep.skip},
                                    {"batches", sweep.batches}});
}

// Figure: dP against U, one curve per angle (paper Fig. 2).
void umf_chart(Report& r, const std::vector<UmfAngle>& results) {
  render::Chart chart =
      zeroed_chart("Bed pressure drop during defluidization (vertical lines: u_mf)", "U, m/s",
                   "pressure drop, Pa");
  int colour = 0;
  for (const UmfAngle& a : results) {
    render::Series s;
    s.label = angle_name(a.angle_deg);
    s.colour = curve_colour(colour++);
    for (const auto& l : a.fit.levels) {
      s.x.push_back(l.u);
      s.y.push_back(l.dp);
      s.y_error.push_back(l.dp_se);
    }
    chart.series.push_back(s);
  }
  // u_mf: FluidBed's as a line in its angle's colour up to its plateau; the paper's (0 and 30
  // degrees) as black points at FluidBed's plateau of that angle.
  render::Series paper;
  paper.label = "paper's u_mf";
  paper.line = false;
  paper.colour = 7;  // black
  colour = 0;
  for (const UmfAngle& a : results) {
    const int c = curve_colour(colour++);
    if (!(a.fit.umf > 0) || !std::isfinite(a.fit.plateau_dp)) continue;
    render::Series mark;
    mark.segments = true;
    mark.width = 4;  // wider than the error bars
    mark.colour = c;
    mark.x = {a.fit.umf, a.fit.umf};
    mark.y = {0, a.fit.plateau_dp};
    chart.series.push_back(mark);
    if (const double u = r.reference.umf_at(a.angle_deg); std::isfinite(u) && u > 0) {
      paper.x.push_back(u);
      paper.y.push_back(a.fit.plateau_dp);
    }
  }
  if (!paper.x.empty()) chart.series.push_back(paper);
  r.figure(chart, "dp_vs_u.png");
}

// A held level's mark in the tables: "(lid)" where the bed touched the lid for most of the window,
// "(walls)" where it did not (a plug carried by the walls' friction).
const char* held_mark(const UmfLevel& l) {
  if (!l.lid_supported) return "";
  return l.lid_contact >= 0.5 ? " (lid)" : " (walls)";
}

// The convergence table: each held level's first against second half.
void umf_levels_table(std::ostringstream& md, const std::vector<UmfAngle>& results) {
  md << "\nConvergence of the held levels (mean of the first half of the averaged window against "
        "the second; a level that was still drifting shows a difference well above its "
        "standard error; tau_int the integrated autocorrelation time of the recorded drop, "
        "`*` where the window was too short to resolve it and the error is the conservative "
        "one; rms speed: of the particles over the window, near 0 in a fixed bed):\n\n"
        "| angle | U | dP | +- | tau_int, s | first half | second half | voidage | rms speed, "
        "m/s |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const UmfAngle& a : results)
    for (const auto& l : a.levels)
      md << "| " << a.angle_deg << " | " << l.u << " | " << fixed(l.dp, 0) << " | "
         << fixed(l.dp_se, 0) << " | " << fixed(l.dp_tau_int, 3) << (l.dp_se_reliable ? "" : "*")
         << " | " << fixed(l.dp_first_half, 0) << " | " << fixed(l.dp_second_half, 0) << " | "
         << fixed(l.voidage, 3) << held_mark(l) << " | " << fixed(l.particle_speed, 3) << " |\n";
  md << "\n";
}

}  // namespace

void umf_section(Report& r, const ExperimentOptions& options, const UmfSweep& sweep,
                 const std::vector<UmfAngle>& results) {
  umf_json(r, sweep, results);
  umf_chart(r, results);
  std::ostringstream& md = r.md;
  md << "## Minimum fluidization against inclination (paper Fig. 2)\n\n"
     << "Procedure (docs/model.md section 5): pour and settle in the tilted column, fluidize at "
     << sweep.fluidize_velocity << " m/s for " << sweep.fluidize_time
     << " s, then hold each of U = ";
  for (std::size_t i = 0; i < sweep.levels.size(); ++i) md << (i ? ", " : "") << sweep.levels[i];
  md << " m/s for " << sweep.hold << " s, discard the first " << sweep.skip
     << " s and average the bed pressure drop over the rest (standard error corrected for its "
        "autocorrelation)"
     << (options.quick ? "; **quick sweep** (CI)" : "")
     << ". u_mf: the Ergun-form fixed-bed fit (a U + b U^2 through the origin) meets "
        "the plateau (least-squares break point). Errors are 1-sigma, total (statistical, "
        "protocol): statistical from the fits (with the ambiguity of the break point), protocol "
        "half the difference between the fits to "
        "the first and to the second halves of the held windows (levels not yet steady), added in "
        "quadrature.\n\n"
     << "![dP against U](dp_vs_u.png)\n\n"
     << "u_mf by the three read-outs (sim/analysis/umf.h): *fit* the break point above; "
        "*weight* where the fixed-bed fit meets the weight per area times cos theta; *onset* "
        "where dP stops changing (the levels from the top within 5% of their mean, or 2 standard "
        "errors; a plateau "
        "that rises with U puts it high). *spread* is half their range.\n\n"
     << "| angle | u_mf fit (stat, protocol) | weight | onset | spread | paper | Ergun (eps_mf, "
        "g) | Ergun (eps_mf, g cos) | Wen-Yu | eps_mf | plateau dP | plateau / weight | plateau / "
        "(weight cos) |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const UmfAngle& a : results) {
    const double cos_t = std::cos(sim::radians(a.angle_deg));
    md << "| " << a.angle_deg << " | " << fixed(a.fit.umf, 2) << " +- "
       << fixed(a.umf_uncertainty, 2) << " (" << fixed(a.umf_uncertainty_statistical, 2) << ", "
       << fixed(a.umf_uncertainty_protocol, 2) << ") | " << fixed(a.readouts.weight, 2) << " | "
       << fixed(a.readouts.onset, 2) << " | " << fixed(a.readouts.spread, 2) << " | "
       << fixed(r.reference.umf_at(a.angle_deg), 1) << " | " << fixed(a.ergun_g, 2) << " | "
       << fixed(a.ergun_g_cos, 2) << " | " << fixed(a.wen_yu, 2) << " | " << fixed(a.eps_mf, 3)
       << " | " << fixed(a.fit.plateau_dp, 0) << " +- " << fixed(a.plateau_dp_uncertainty, 0)
       << " (" << fixed(a.plateau_dp_uncertainty_statistical, 0) << ", "
       << fixed(a.plateau_dp_uncertainty_protocol, 0) << ") Pa | "
       << fixed(a.fit.plateau_dp / a.weight_per_area, 3) << " | "
       << fixed(a.fit.plateau_dp / (a.weight_per_area * cos_t), 3) << " |\n";
  }
  if (!r.reference.found) md << "\n" << no_reference_note(r.reference) << "\n";
  bool any_lid = false;
  for (const UmfAngle& a : results)
    for (const auto& l : a.levels) any_lid = any_lid || l.lid_supported;
  if (any_lid)
    md << "\n**Held levels.** Where the mean pressure drop exceeds 1.2x the bed weight per area "
          "(times cos theta) something other than the gas carries the excess: the lid, where the "
          "gas has pushed the bed up against it as a plug (marked `lid` below: a particle touched "
          "the lid in at least half the window), or the walls' friction on a plug that does not "
          "reach the lid (marked `walls`). The pressure drop is then that of a packed plug, not of "
          "a fluidized bed; those levels are left out of the u_mf fit and of the figure.\n";
  umf_levels_table(md, results);
}

void print_umf(const std::vector<UmfAngle>& results) {
  for (const UmfAngle& a : results)
    std::fprintf(stderr,
                 "  %4.0f deg: u_mf %.2f +- %.2f (stat %.2f, protocol %.2f) m/s (Ergun %.2f with "
                 "eps_mf %.3f), plateau %.0f Pa = %.3f of the weight; read-outs: weight %.2f, "
                 "onset %.2f m/s\n",
                 a.angle_deg, a.fit.umf, a.umf_uncertainty, a.umf_uncertainty_statistical,
                 a.umf_uncertainty_protocol, a.ergun_g, a.eps_mf, a.fit.plateau_dp,
                 a.fit.plateau_dp / a.weight_per_area, a.readouts.weight, a.readouts.onset);
}

UmfSweep umf_sweep(const sim::Case& bed, const ExperimentOptions& options) {
  return options.quick ? UmfSweep::quick() : UmfSweep::of(bed.experiment);
}

}  // namespace detail

int experiment_umf(const sim::Case& bed, const ExperimentOptions& options,
                   const std::filesystem::path& out_dir) {
  std::filesystem::create_directories(out_dir);
  const UmfSweep sweep = umf_sweep(bed, options);
  Report r = make_report(bed, out_dir);  // before the runs: a bad reference.toml fails at once
  const auto wall0 = Clock::now();
  const std::vector<UmfAngle> results = for_each_angle<UmfAngle>(
      bed, options, "u_mf sweep", [&](const sim::Case& b, double angle, bool progress) {
        return run_umf_sweep(b, angle, sweep, progress);
      });
  r.md << "# Minimum fluidization against inclination\n\n";
  describe_bed(r.md, bed, options.quick);
  umf_section(r, options, sweep, results);
  finish_report(r, bed, options, seconds_since(wall0), "u_mf");
  print_umf(results);
  return 0;
}

}  // namespace app
