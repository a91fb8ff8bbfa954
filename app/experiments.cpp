#include "app/experiments.h"

#include "sim/diagnostics.h"
#include "sim/run_start.h"
#include "sim/snapshot.h"
#include "sim/step.h"

#include "render/chart.h"
#include "render/scene.h"

#include "app/output_files.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <future>
#include <numeric>
#include <optional>
#include <sstream>
#include <thread>
#include <tuple>

namespace app {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kPi = 3.14159265358979323846;
constexpr double kLidSupported = 1.2;  // dP / (weight per area x cos theta) above: lid-supported

using sim::batch_se;  // the batch-mean statistics: sim/analysis/statistics.h
using sim::finite_mean;
using sim::mean_of;
using sim::mean_sd;

// The paper's u_mf (model.md section 5): 2.1 m/s at 0 deg falling to 1.5 m/s at 30 deg; NaN at
// the angles it does not give.
double paper_umf_value(double angle) {
  if (std::abs(angle) < 1e-9) return 2.1;
  if (std::abs(angle - 30) < 1e-9) return 1.5;
  return std::nan("");
}

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

std::string paper_umf(double angle) { return fixed(paper_umf_value(angle), 1); }

int cores() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

// Angles run at once: options.jobs (0: one per core), at most one per angle.
int angle_jobs(const ExperimentOptions& options) {
  const int jobs = options.jobs > 0 ? options.jobs : cores();
  return std::clamp(jobs, 1, static_cast<int>(std::max<std::size_t>(1, options.angles.size())));
}

// The keys every experiment's results.json starts with.
nlohmann::json results_envelope(const sim::Case& bed, const ExperimentOptions& options,
                                double wall) {
  return {{"wall_seconds", wall},
          {"jobs", angle_jobs(options)},
          {"quick", options.quick},
          {"case", bed.source},
          {"particles", bed.particles.count}};
}

// Palette index of the k-th curve of a chart: the group colours without the yellow (index 3),
// which is hard to read on white.
int curve_colour(int k) { return k < 3 ? k : k + 1; }

// Runs `one(bed, angle, progress)` for every angle, `jobs` angles at a time (each on the case's
// threads divided among them); results in the order of the angles.
template <class Result, class Fn>
std::vector<Result> for_each_angle(const sim::Case& bed, const ExperimentOptions& options, Fn one) {
  std::vector<Result> results(options.angles.size());
  if (options.angles.empty()) return results;
  const int jobs = angle_jobs(options);
  sim::Case per_job = bed;
  if (jobs > 1) {
    const int threads = bed.numerics.threads > 0 ? bed.numerics.threads : cores();
    per_job.numerics.threads = std::max(1, threads / jobs);
  }
  const bool progress = options.progress && jobs == 1;
  for (std::size_t first = 0; first < options.angles.size(); first += jobs) {
    std::vector<std::future<Result>> running;
    for (std::size_t k = first; k < std::min(options.angles.size(), first + jobs); ++k)
      running.push_back(std::async(std::launch::async,
                                   [&, k] { return one(per_job, options.angles[k], progress); }));
    for (std::size_t k = 0; k < running.size(); ++k) results[first + k] = running[k].get();
  }
  return results;
}

// A bed poured and settled in the column tilted to angle_deg, with the coupled gas switched on at
// `velocity`: where every experiment's run starts. particles.seed is the case's plus seed_offset.
struct GasRun {
  sim::Case c;
  sim::State state;
  sim::SettleReport settle;
  double settled_height = 0;  // m, before the gas went on
  double t0 = 0;              // s, simulated time when the gas went on
  std::int64_t steps_for(double seconds) const {
    return std::max<std::int64_t>(1, std::llround(seconds / state.dt));
  }
};

GasRun start_gas_run(const sim::Case& bed, double angle_deg, double velocity,
                     std::uint64_t seed_offset = 0) {
  GasRun run{bed, {}, {}, 0, 0};
  sim::Case& c = run.c;
  c.column.angle_deg = angle_deg;
  c.particles.seed = bed.particles.seed + seed_offset;
  c.gas.model = sim::GasModel::coupled;
  c.inlet.schedule.clear();
  c.inlet.velocity = velocity;
  sim::derive(c);
  sim::RunStartOptions start;
  start.gas = sim::GasStart::always;
  start.on_settled = [&run](const sim::State& s) {
    run.settled_height = sim::compute_diagnostics(s).bed_height;
  };
  run.settle = sim::start_run(run.state, c, start);
  run.t0 = run.state.time;
  return run;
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

UmfAngle run_umf_sweep(const sim::Case& bed, double angle_deg, const UmfSweep& sweep,
                       bool progress) {
  const auto wall0 = Clock::now();
  GasRun run = start_gas_run(bed, angle_deg, sweep.fluidize_velocity);
  const sim::Case& c = run.c;
  sim::State& state = run.state;
  const auto steps_for = [&](double seconds) { return run.steps_for(seconds); };
  UmfAngle out;
  out.angle_deg = angle_deg;
  out.weight_per_area = c.derived.bed_weight_per_area / std::cos(angle_deg * kPi / 180.0);
  out.settled = run.settle.settled;
  char label[48];
  std::snprintf(label, sizeof label, "u_mf sweep %g deg", angle_deg);
  const double total_time =
      sweep.fluidize_time + sweep.hold * static_cast<double>(sweep.levels.size());
  ProgressLine line(label, total_time, progress);
  for (std::int64_t k = 0, n = steps_for(sweep.fluidize_time); k < n; ++k) sim::step(state);

  for (double u : sweep.levels) {
    state.controls.inlet_velocity = u;
    for (std::int64_t k = 0, n = steps_for(sweep.skip); k < n; ++k) sim::step(state);
    std::vector<double> dp;
    for (std::int64_t k = 0, n = steps_for(sweep.hold - sweep.skip); k < n; ++k) {
      sim::step(state);
      dp.push_back(state.gas.stats.pressure_drop);
    }
    UmfLevel level;
    level.u = u;
    level.dp = mean_of(dp, 0, dp.size());
    level.dp_se = batch_se(dp, sweep.batches);
    level.dp_first_half = mean_of(dp, 0, dp.size() / 2);
    level.dp_second_half = mean_of(dp, dp.size() / 2, dp.size());
    const sim::Diagnostics d = sim::compute_diagnostics(state);
    level.voidage = 1.0 - d.solid_fraction;
    level.bed_height = d.bed_height;
    out.levels.push_back(level);
    line.update(state.time - run.t0, 0);
  }
  line.finish();

  // The curve with U = 0 (no gas, no drop) and every held level that the bed itself carried;
  // detect_umf sorts by U.
  const double weight_cos = out.weight_per_area * std::cos(angle_deg * kPi / 180.0);
  for (auto& l : out.levels) l.lid_supported = l.dp > kLidSupported * weight_cos;
  std::vector<sim::PressureLevel> curve = {{0.0, 0.0, 0.0}};
  bool have_se = true;
  for (const auto& l : out.levels)
    if (!l.lid_supported) have_se = have_se && std::isfinite(l.dp_se) && l.dp_se > 0;
  double smallest = 1e300;
  for (const auto& l : out.levels) {
    if (l.lid_supported) continue;
    curve.push_back({l.u, l.dp, have_se ? l.dp_se : 0.0});
    smallest = std::min(smallest, l.dp_se);
  }
  if (have_se) curve[0].dp_se = smallest;  // U = 0 is exact; the smallest error keeps it finite
  out.fit = sim::detect_umf(curve);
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
      sim::ergun_umf(material, out.eps_mf, sim::kGravity * std::cos(angle_deg * kPi / 180.0));
  out.wen_yu = sim::wen_yu_umf(material, sim::kGravity);
  out.wall_seconds = std::chrono::duration<double>(Clock::now() - wall0).count();
  return out;
}

// --- Reports: each experiment writes its section of results.json and report.md ---

namespace {

// One results.json and one report.md under construction, and the folder their figures go to.
struct Report {
  std::filesystem::path dir;
  nlohmann::json json;
  std::ostringstream md;
  std::vector<std::string> figures;
  void figure(const render::Chart& chart, const std::string& name) {
    write_chart(chart, dir / name);
    figures.push_back(name);
  }
};

nlohmann::json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

std::string angle_name(double angle) {
  char name[32];
  std::snprintf(name, sizeof name, "%g deg", angle);
  return name;
}

void umf_section(Report& r, const sim::Case& bed, const ExperimentOptions& options,
                 const UmfSweep& sweep, const std::vector<UmfAngle>& results) {
  nlohmann::json umf = nlohmann::json::array();
  for (const UmfAngle& a : results) {
    nlohmann::json levels = nlohmann::json::array();
    for (const auto& l : a.levels)
      levels.push_back({{"u", l.u},
                        {"dp", l.dp},
                        {"dp_se", finite_or_null(l.dp_se)},
                        {"dp_first_half", l.dp_first_half},
                        {"dp_second_half", l.dp_second_half},
                        {"voidage", l.voidage},
                        {"bed_height", l.bed_height},
                        {"lid_supported", l.lid_supported}});
    const double cos_t = std::cos(a.angle_deg * kPi / 180.0);
    umf.push_back({{"angle_deg", a.angle_deg},
                   {"umf", a.fit.umf},
                   {"umf_uncertainty", a.fit.umf_uncertainty},
                   {"eps_mf", a.eps_mf},
                   {"plateau_dp", a.fit.plateau_dp},
                   {"plateau_dp_uncertainty", a.fit.plateau_dp_uncertainty},
                   {"plateau_over_weight", a.fit.plateau_dp / a.weight_per_area},
                   {"plateau_over_weight_cos", a.fit.plateau_dp / (a.weight_per_area * cos_t)},
                   {"weight_per_area", a.weight_per_area},
                   {"ergun_umf_g", a.ergun_g},
                   {"umf_over_ergun", a.fit.umf / a.ergun_g},
                   {"ergun_umf_g_cos", a.ergun_g_cos},
                   {"wen_yu_umf", a.wen_yu},
                   {"paper_umf", finite_or_null(paper_umf_value(a.angle_deg))},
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

  // Figure: dP against U, one curve per angle (paper Fig. 2).
  render::Chart chart;
  chart.title = "Bed pressure drop during defluidization";
  chart.x_label = "U, m/s";
  chart.y_label = "pressure drop, Pa";
  chart.x_from_zero = chart.y_from_zero = true;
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
  r.figure(chart, "dp_vs_u.png");

  std::ostringstream& md = r.md;
  md << "## Minimum fluidization against inclination (paper Fig. 2)\n\n"
     << "Procedure (model.md section 5): pour and settle in the tilted column, fluidize at "
     << sweep.fluidize_velocity << " m/s for " << sweep.fluidize_time
     << " s, then hold each of U = ";
  for (std::size_t i = 0; i < sweep.levels.size(); ++i) md << (i ? ", " : "") << sweep.levels[i];
  md << " m/s for " << sweep.hold << " s, discard the first " << sweep.skip
     << " s and average the bed pressure drop over the rest (standard error from " << sweep.batches
     << " batch means)" << (options.quick ? "; **quick sweep** (CI)" : "")
     << ". u_mf: the Ergun-form fixed-bed fit (a U + b U^2 through the origin) meets "
        "the plateau (least-squares break point; 1-sigma from the fits).\n\n"
     << "![dP against U](dp_vs_u.png)\n\n"
     << "| angle | u_mf FluidBed | paper | Ergun (eps_mf, g) | Ergun (eps_mf, g cos) | Wen-Yu | "
        "eps_mf | plateau dP | plateau / weight | plateau / (weight cos) |\n"
     << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const UmfAngle& a : results) {
    const double cos_t = std::cos(a.angle_deg * kPi / 180.0);
    md << "| " << a.angle_deg << " | " << fixed(a.fit.umf, 2) << " +- "
       << fixed(a.fit.umf_uncertainty, 2) << " | " << paper_umf(a.angle_deg) << " | "
       << fixed(a.ergun_g, 2) << " | " << fixed(a.ergun_g_cos, 2) << " | " << fixed(a.wen_yu, 2)
       << " | " << fixed(a.eps_mf, 3) << " | " << fixed(a.fit.plateau_dp, 0) << " +- "
       << fixed(a.fit.plateau_dp_uncertainty, 0) << " Pa | "
       << fixed(a.fit.plateau_dp / a.weight_per_area, 3) << " | "
       << fixed(a.fit.plateau_dp / (a.weight_per_area * cos_t), 3) << " |\n";
  }
  bool any_lid = false;
  for (const UmfAngle& a : results)
    for (const auto& l : a.levels) any_lid = any_lid || l.lid_supported;
  if (any_lid)
    md << "\n**Lid-supported levels.** Where the mean pressure drop exceeds 1.2x the bed weight "
          "per area (times cos theta) the gas has pushed the bed up against the lid as a plug, "
          "which the lid then holds: the pressure drop is that of a packed bed, not of a fluidized "
          "one. Those levels (marked `lid` below) are left out of the u_mf fit and of the "
          "figure.\n";
  md << "\nConvergence of the held levels (mean of the first half of the averaged window against "
        "the second; a level that was still drifting shows a difference well above its "
        "standard error):\n\n| angle | U | dP | +- | first half | second half | voidage |\n"
        "|---|---|---|---|---|---|---|\n";
  for (const UmfAngle& a : results)
    for (const auto& l : a.levels)
      md << "| " << a.angle_deg << " | " << l.u << " | " << fixed(l.dp, 0) << " | "
         << fixed(l.dp_se, 0) << " | " << fixed(l.dp_first_half, 0) << " | "
         << fixed(l.dp_second_half, 0) << " | " << fixed(l.voidage, 3)
         << (l.lid_supported ? " (lid)" : "") << " |\n";
  md << "\n";
  (void)bed;
}

void print_umf(const std::vector<UmfAngle>& results) {
  for (const UmfAngle& a : results)
    std::fprintf(stderr,
                 "  %4.0f deg: u_mf %.2f +- %.2f m/s (Ergun %.2f with eps_mf %.3f), plateau "
                 "%.0f Pa = %.3f of the weight\n",
                 a.angle_deg, a.fit.umf, a.fit.umf_uncertainty, a.ergun_g, a.eps_mf,
                 a.fit.plateau_dp, a.fit.plateau_dp / a.weight_per_area);
}

// The report's opening lines: the bed and the fidelity.
void describe_bed(std::ostringstream& md, const sim::Case& bed, bool quick) {
  md << "Case `" << bed.source << "`: " << bed.particles.count << " particles of "
     << bed.particles.diameter * 1e3 << " mm, " << bed.particles.density << " kg/m^3, column "
     << bed.column.width << " x " << bed.column.depth << " x " << bed.column.height << " m, gas "
     << bed.gas.cells_y << " x " << bed.gas.cells_z << " cells; DEM dt " << bed.derived.dt
     << " s (t_c/" << fixed(bed.derived.steps_per_contact, 1) << "), k_n " << bed.contact.stiffness
     << " N/m, e " << bed.contact.restitution << ", mu " << bed.contact.friction
     << (quick ? "; **quick** variant (CI)" : "") << ".\n\n";
}

void finish_report(Report& r, const sim::Case& bed, const ExperimentOptions& options, double wall,
                   const char* what) {
  nlohmann::json j = results_envelope(bed, options, wall);
  j.update(r.json);
  write_file_atomic(r.dir / "results.json", j.dump(2) + "\n");
  r.md << "Wall time: " << fixed(wall, 1) << " s (" << angle_jobs(options)
       << " angle run(s) at a time, " << cores() << " cores).\n";
  write_file_atomic(r.dir / "report.md", r.md.str());
  std::fprintf(stderr, "wrote %s: results.json, report.md", r.dir.c_str());
  for (const auto& f : r.figures) std::fprintf(stderr, ", %s", f.c_str());
  std::fprintf(stderr, " (%s, %.1f s)\n", what, wall);
}

}  // namespace

namespace {

// The run of the case's [experiment] section (or the quick one), with `seeds` pourings unless the
// command line gave a number.
FluidizedRun fluidized_run(const sim::Case& bed, const ExperimentOptions& options, int seeds) {
  FluidizedRun run = options.quick ? FluidizedRun::quick(bed.experiment.velocity)
                                   : FluidizedRun::of(bed.experiment);
  run.seeds = options.seeds > 0 ? options.seeds : seeds;
  return run;
}

UmfSweep umf_sweep(const sim::Case& bed, const ExperimentOptions& options) {
  return options.quick ? UmfSweep::quick() : UmfSweep::of(bed.experiment);
}

int mixing_seeds(const sim::Case& bed, const ExperimentOptions& options) {
  return options.quick ? 2 : bed.experiment.seeds;
}

}  // namespace

int experiment_umf(const sim::Case& bed, const ExperimentOptions& options,
                   const std::filesystem::path& out_dir) {
  std::filesystem::create_directories(out_dir);
  const UmfSweep sweep = umf_sweep(bed, options);
  const auto wall0 = Clock::now();
  const std::vector<UmfAngle> results =
      for_each_angle<UmfAngle>(bed, options, [&](const sim::Case& b, double angle, bool progress) {
        return run_umf_sweep(b, angle, sweep, progress);
      });
  Report r;
  r.dir = out_dir;
  r.md << "# Minimum fluidization against inclination\n\n";
  describe_bed(r.md, bed, options.quick);
  umf_section(r, bed, options, sweep, results);
  finish_report(r, bed, options, std::chrono::duration<double>(Clock::now() - wall0).count(),
                "u_mf");
  print_umf(results);
  return 0;
}

// --- Runs at the bubbling velocity ---

FluidizedRun FluidizedRun::of(const sim::ExperimentConfig& e) {
  FluidizedRun r;
  r.velocity = e.velocity;
  r.warmup = e.warmup;
  r.duration = e.duration;
  r.sample_every = e.sample_every;
  return r;
}

FluidizedRun FluidizedRun::quick(double velocity) {
  FluidizedRun r;
  r.velocity = velocity;
  r.warmup = 0.2;
  r.duration = 1.3;
  r.pictures = 2;
  return r;
}

std::vector<double> profile_heights(const sim::Case& bed) {
  std::vector<double> heights;
  for (double h : {0.09, 0.49, 0.69})
    if (h < bed.column.height) heights.push_back(h);
  if (heights.size() < 3) {
    heights.clear();
    for (double f : {0.25, 0.5, 0.75}) heights.push_back(f * bed.column.height);
  }
  return heights;
}

FluidizedAngle run_fluidized(const sim::Case& bed, double angle_deg, const FluidizedRun& run,
                             const std::vector<double>& heights, bool progress) {
  const auto wall0 = Clock::now();
  FluidizedAngle out;
  out.angle_deg = angle_deg;
  out.seeds = std::max(1, run.seeds);
  out.heights = heights;
  out.width = bed.column.width;
  const double half = 1.5 * bed.particles.diameter;
  std::vector<sim::VelocityProfile> profiles;
  for (double h : heights) profiles.emplace_back(h, half, 15);
  out.field_ny = std::max(1, static_cast<int>(std::lround(bed.column.width / 0.01)));
  out.field_nz = std::max(1, static_cast<int>(std::lround(bed.column.height / 0.02)));
  sim::VelocityField field(out.field_ny, out.field_nz);
  sim::WallSideVoidageAccumulator side;
  std::optional<sim::VerticalGasProfile> gas_profile;
  const std::vector<sim::SamplingBox> boxes = sim::default_sampling_boxes();

  for (int s = 0; s < out.seeds; ++s) {
    GasRun gas_run = start_gas_run(bed, angle_deg, run.velocity, static_cast<std::uint64_t>(s));
    const sim::Case& c = gas_run.c;
    sim::State& state = gas_run.state;
    MixingSeries mix;
    mix.seed = c.particles.seed;
    mix.settled_height = gas_run.settled_height;
    if (!gas_profile) {  // the band of the first pouring (the grid is the same for all)
      out.gas_z_lo = 0.25 * mix.settled_height;
      out.gas_z_hi = 0.75 * mix.settled_height;
      gas_profile.emplace(out.gas_z_lo, out.gas_z_hi);
    }
    char label[64];
    std::snprintf(label, sizeof label, "at %g m/s, %g deg, seed %llu", run.velocity, angle_deg,
                  static_cast<unsigned long long>(c.particles.seed));
    ProgressLine line(label, run.total(), progress);
    const std::int64_t every = gas_run.steps_for(run.sample_every);
    const std::int64_t total = gas_run.steps_for(run.total());
    const std::int64_t averaged_from = gas_run.steps_for(run.warmup);
    int next_picture = 0;
    double lacey_n = 0;
    for (std::int64_t k = 0; k <= total; ++k) {
      if (k > 0) sim::step(state);
      if (k % every != 0) continue;
      const auto snap = sim::take_snapshot(state);
      const double t = state.time - gas_run.t0;
      const sim::MixingResult m = sim::degree_of_mixing(*snap, boxes, mix.settled_height);
      const sim::LaceyResult l = sim::lacey_mixing(*snap, kLaceyCellsY, kLaceyCellsZ);
      mix.t.push_back(t);
      mix.dm.push_back(m.dm);
      mix.dm_random.push_back(m.dm_random);
      mix.lacey.push_back(l.index);
      lacey_n += l.particles_per_cell;
      if (k >= averaged_from) {
        side.add(*snap);
        ++out.snapshots;
        switch (sim::classify_voids(snap->gas, snap->diagnostics.bed_height, angle_deg,
                                    c.column.width)) {
          case sim::VoidKind::none:
            ++out.none;
            break;
          case sim::VoidKind::bubbles:
            ++out.bubbles;
            break;
          case sim::VoidKind::slug:
            ++out.slugs;
            break;
          case sim::VoidKind::plug:
            ++out.plugs;
            break;
        }
        for (auto& p : profiles) p.add(*snap);
        field.add(*snap);
        gas_profile->add(*snap);
        const double picture_t =
            run.warmup + run.duration * next_picture / std::max(1, run.pictures);
        if (s == 0 && next_picture < run.pictures && t >= picture_t - 0.5 * run.sample_every) {
          out.pictures.push_back(snap);
          ++next_picture;
        }
      }
      line.update(t, 0);
    }
    line.finish();
    // Plateau: the second half of the run; its third and fourth quarters show whether it is one.
    const std::size_t n = mix.t.size();
    mix.dm_plateau = finite_mean(mix.dm, n / 2, n);
    mix.lacey_plateau = finite_mean(mix.lacey, n / 2, n);
    mix.dm_third_quarter = finite_mean(mix.dm, n / 2, 3 * n / 4);
    mix.dm_last_quarter = finite_mean(mix.dm, 3 * n / 4, n);
    mix.lacey_particles_per_cell = lacey_n / static_cast<double>(std::max<std::size_t>(1, n));
    out.mixing.push_back(std::move(mix));
  }
  out.side = side.result();
  for (const auto& p : profiles) out.profiles.push_back(p.bins());
  out.field = field.cells();
  out.gas_y = gas_profile->y();
  out.gas_u = gas_profile->mean();
  out.gas_u_se = gas_profile->standard_error();
  out.wall_seconds = std::chrono::duration<double>(Clock::now() - wall0).count();
  return out;
}

namespace {

nlohmann::json run_json(const FluidizedRun& run) {
  return {{"velocity", run.velocity},
          {"warmup", run.warmup},
          {"duration", run.duration},
          {"sample_every", run.sample_every},
          {"seeds", std::max(1, run.seeds)}};
}

void describe_run(std::ostringstream& md, const FluidizedRun& run) {
  md << "Each angle: pour and settle in the tilted column, gas on at U = " << run.velocity
     << " m/s, snapshots every " << run.sample_every << " s; the first " << run.warmup
     << " s are left out of the time averages, the next " << run.duration << " s are averaged"
     << (run.seeds > 1 ? " (" + std::to_string(run.seeds) + " pourings per angle, pooled)" : "")
     << ".\n\n";
}

void bubbles_section(Report& r, const std::vector<FluidizedAngle>& results) {
  // Pictures, on this thread (one GL context).
  render::ViewOptions view;
  view.width = 960;
  view.height = 540;
  render::Scene scene(view);
  std::vector<std::vector<std::string>> names(results.size());
  for (std::size_t a = 0; a < results.size(); ++a)
    for (std::size_t k = 0; k < results[a].pictures.size(); ++k) {
      char name[64];
      std::snprintf(name, sizeof name, "bubbles_%gdeg_%zu.png", results[a].angle_deg, k);
      render::write_png(scene.render(*results[a].pictures[k]), r.dir / name);
      names[a].push_back(name);
      r.figures.push_back(name);
    }
  nlohmann::json bubbles = nlohmann::json::array();
  for (const FluidizedAngle& a : results)
    bubbles.push_back({{"angle_deg", a.angle_deg},
                       {"upper_to_lower_voidage_ratio", finite_or_null(a.side.ratio)},
                       {"ratio_uncertainty", finite_or_null(a.side.ratio_se)},
                       {"upper_voidage", a.side.upper_voidage},
                       {"lower_voidage", a.side.lower_voidage},
                       {"bubble_area_upper_share", finite_or_null(a.side.bubble_upper_share)},
                       {"snapshots", a.snapshots},
                       {"snapshots_with_bubbles", a.bubbles},
                       {"snapshots_with_slugs", a.slugs},
                       {"snapshots_with_plugs", a.plugs},
                       {"snapshots_without_voids", a.none},
                       {"wall_seconds", a.wall_seconds}});
  r.json["bubbles"] = bubbles;

  std::ostringstream& md = r.md;
  md << "## Where the voids rise (paper Fig. 3)\n\n"
     << "The upper-to-lower ratio is the time-averaged void fraction of the bed in the "
        "upper-wall half (Y < W/2) over that of the lower-wall half, cells below the naturally "
        "level bed surface only: > 1 puts the voids on the upper-wall side (the paper at 30 deg), "
        "~1 central (the paper at 0 deg). A snapshot's voids (connected cells with eps >= 0.8 in "
        "the bed) are a plug when one spans >= 0.9 W and touches the distributor, a slug when one "
        "spans >= 0.6 W, else bubbles.\n\n"
     << "| angle | upper / lower voidage | upper half | lower half | bubble area on the upper "
        "side | snapshots: bubbles / slugs / plugs / none |\n|---|---|---|---|---|---|\n";
  for (const FluidizedAngle& a : results)
    md << "| " << a.angle_deg << " | " << fixed(a.side.ratio, 3) << " +- "
       << fixed(a.side.ratio_se, 3) << " | " << fixed(a.side.upper_voidage, 3) << " | "
       << fixed(a.side.lower_voidage, 3) << " | " << fixed(a.side.bubble_upper_share, 2) << " | "
       << a.bubbles << " / " << a.slugs << " / " << a.plugs << " / " << a.none << " |\n";
  md << "\n";
  for (std::size_t a = 0; a < results.size(); ++a) {
    md << "**" << results[a].angle_deg << " deg:**";
    for (const auto& n : names[a]) md << " ![" << n << "](" << n << ")";
    md << "\n\n";
  }
}

// The time-averaged particle velocity field as arrows over the column (paper Fig. 5).
render::Chart velocity_field_chart(const FluidizedAngle& a) {
  render::Chart chart;
  chart.title = "Time-averaged particle velocity, " + angle_name(a.angle_deg);
  chart.x_label = "Y, m (0: upper wall)";
  chart.y_label = "Z, m";
  chart.width = 560;
  chart.height = 1000;
  chart.x_from_zero = chart.y_from_zero = true;
  double z_top = 0, v_max = 0;
  for (const auto& c : a.field)
    if (c.stats.count > 0 && std::isfinite(c.stats.mean_vy) && std::isfinite(c.stats.mean_vz)) {
      z_top = std::max(z_top, c.z);
      v_max = std::max(v_max, std::hypot(c.stats.mean_vy, c.stats.mean_vz));
    }
  const double cell_y = a.width / std::max(1, a.field_ny);
  const double cell_z = z_top > 0 ? 2 * cell_y : 0.02;
  // Arrow length: the fastest cell gets 1.8 cells; heads drawn in screen-like units (the plot's
  // Y and Z scales differ, so the head is built in pixels of the chart's size and mapped back).
  const double scale = v_max > 0 ? 1.8 * cell_y / v_max : 0;
  const double px_y = (chart.width - 140) / std::max(a.width, 1e-9);
  const double px_z = (chart.height - 140) / std::max(z_top + cell_z, 1e-9);
  render::Series arrows;
  arrows.segments = true;
  arrows.colour = 4;
  char label[64];
  std::snprintf(label, sizeof label, "longest arrow %.2f m/s", v_max);
  arrows.label = label;
  for (const auto& c : a.field) {
    if (c.stats.count < 10 || !std::isfinite(c.stats.mean_vy)) continue;
    const double ty = c.y + scale * c.stats.mean_vy, tz = c.z + scale * c.stats.mean_vz;
    arrows.x.insert(arrows.x.end(), {c.y, ty});
    arrows.y.insert(arrows.y.end(), {c.z, tz});
    // Head: two strokes of 30% of the arrow's pixel length (at most 8 px), +-25 degrees.
    const double dy = (ty - c.y) * px_y, dz = (tz - c.z) * px_z;
    const double len = std::hypot(dy, dz);
    if (len < 1.5) continue;
    const double head = std::min(8.0, 0.3 * len);
    for (double turn : {0.436, -0.436}) {
      const double ux = -dy / len, uz = -dz / len;
      const double hx = std::cos(turn) * ux - std::sin(turn) * uz;
      const double hz = std::sin(turn) * ux + std::cos(turn) * uz;
      arrows.x.insert(arrows.x.end(), {ty, ty + head * hx / px_y});
      arrows.y.insert(arrows.y.end(), {tz, tz + head * hz / px_z});
    }
  }
  // The column walls as the frame of the field.
  render::Series walls;
  walls.segments = true;
  walls.colour = 7;
  walls.x = {0, 0, a.width, a.width};
  walls.y = {0, z_top + cell_z, 0, z_top + cell_z};
  chart.series = {walls, arrows};
  return chart;
}

void profiles_section(Report& r, const FluidizedAngle& a) {
  nlohmann::json per_height = nlohmann::json::array();
  for (std::size_t h = 0; h < a.heights.size(); ++h) {
    nlohmann::json y, vy, vy_se, vz, vz_se, count;
    for (const auto& b : a.profiles[h]) {
      y.push_back(b.y);
      vy.push_back(finite_or_null(b.stats.mean_vy));
      vy_se.push_back(finite_or_null(b.stats.se_vy));
      vz.push_back(finite_or_null(b.stats.mean_vz));
      vz_se.push_back(finite_or_null(b.stats.se_vz));
      count.push_back(b.stats.count);
    }
    per_height.push_back({{"height", a.heights[h]},
                          {"y", y},
                          {"vy", vy},
                          {"vy_se", vy_se},
                          {"vz", vz},
                          {"vz_se", vz_se},
                          {"count", count}});
  }
  nlohmann::json field = nlohmann::json::array();
  for (const auto& c : a.field)
    if (c.stats.count > 0)
      field.push_back({{"y", c.y},
                       {"z", c.z},
                       {"vy", finite_or_null(c.stats.mean_vy)},
                       {"vz", finite_or_null(c.stats.mean_vz)},
                       {"count", c.stats.count}});
  if (!r.json.contains("profiles")) r.json["profiles"] = nlohmann::json::array();
  r.json["profiles"].push_back({{"angle_deg", a.angle_deg},
                                {"snapshots", a.snapshots},
                                {"heights", per_height},
                                {"field_cells", {a.field_ny, a.field_nz}},
                                {"field", field},
                                {"wall_seconds", a.wall_seconds}});
}

void profiles_report(Report& r, const std::vector<const FluidizedAngle*>& results,
                     double diameter) {
  for (const FluidizedAngle* a : results) profiles_section(r, *a);
  // Figures: v_z and v_y against Y, one curve per height and angle (paper Fig. 4).
  for (const bool vertical : {true, false}) {
    render::Chart chart;
    chart.title = vertical ? "Particle v_z against Y (time-averaged)"
                           : "Particle v_y against Y (time-averaged)";
    chart.x_label = "Y, m (0: upper wall)";
    chart.y_label = vertical ? "v_z, m/s" : "v_y, m/s";
    int colour = 0;
    for (const FluidizedAngle* a : results)
      for (std::size_t h = 0; h < a->heights.size(); ++h) {
        render::Series s;
        char name[48];
        std::snprintf(name, sizeof name, "%g deg, H = %.2f m", a->angle_deg, a->heights[h]);
        s.label = name;
        s.colour = curve_colour(colour++);
        for (const auto& b : a->profiles[h]) {
          const double v = vertical ? b.stats.mean_vz : b.stats.mean_vy;
          const double e = vertical ? b.stats.se_vz : b.stats.se_vy;
          if (!std::isfinite(v)) continue;
          s.x.push_back(b.y);
          s.y.push_back(v);
          s.y_error.push_back(std::isfinite(e) ? e : 0.0);
        }
        chart.series.push_back(s);
      }
    r.figure(chart, vertical ? "profile_vz.png" : "profile_vy.png");
  }
  std::vector<std::string> fields;
  for (const FluidizedAngle* a : results) {
    char name[64];
    std::snprintf(name, sizeof name, "velocity_field_%gdeg.png", a->angle_deg);
    r.figure(velocity_field_chart(*a), name);
    fields.push_back(name);
  }

  std::ostringstream& md = r.md;
  md << "## Particle velocity profiles and circulation (paper Figs. 4, 5)\n\n"
     << "Time-averaged particle velocities in slabs of +-" << 1.5 * diameter
     << " m around each height (column Z), 15 bins across W; standard errors treat each "
        "snapshot as one sample (snapshots 0.02 s apart are correlated: read them as lower "
        "bounds). The field (10 x 20 mm cells, arrows where a cell held >= 10 particle samples) "
        "is in results.json.\n\n"
     << "![v_z against Y](profile_vz.png)\n![v_y against Y](profile_vy.png)\n";
  for (const auto& f : fields) md << "![velocity field](" << f << ")";
  md << "\n\n| angle | H | mean v_z, upper-wall third | middle third | lower-wall third | "
        "particles "
        "sampled |\n|---|---|---|---|---|---|\n";
  for (const FluidizedAngle* a : results)
    for (std::size_t h = 0; h < a->heights.size(); ++h) {
      double sum[3] = {0, 0, 0};
      std::int64_t n[3] = {0, 0, 0}, total = 0;
      const auto& bins = a->profiles[h];
      for (std::size_t b = 0; b < bins.size(); ++b) {
        const std::size_t third = std::min<std::size_t>(2, 3 * b / bins.size());
        if (bins[b].stats.count > 0 && std::isfinite(bins[b].stats.mean_vz)) {
          sum[third] += bins[b].stats.mean_vz * static_cast<double>(bins[b].stats.count);
          n[third] += bins[b].stats.count;
        }
        total += bins[b].stats.count;
      }
      md << "| " << a->angle_deg << " | " << a->heights[h];
      for (int t = 0; t < 3; ++t)
        md << " | " << (n[t] > 0 ? fixed(sum[t] / static_cast<double>(n[t]), 3) : "-");
      md << " | " << total << " |\n";
    }
  md << "\n";
}

struct FractionResult {
  double angle_deg = 0, fraction = 0, mean_vertical = 0;
};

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
    f.mean_vertical = mean_of(a.gas_u, 0, a.gas_u.size());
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

struct MixingSummary {
  double angle_deg = 0;
  double dm_plateau = 0, dm_spread = 0, dm_random = 0, lacey_plateau = 0, lacey_spread = 0;
  double particles_per_box = 0, lacey_particles_per_cell = 0;
  double dm_rise = 0;   // mean over the pourings of DM(fourth quarter) - DM(third quarter)
  bool rising = false;  // that rise exceeds the spread (or 0.05 with one pouring): no plateau yet
  int seeds = 0;
};

// The best-mixed angle by one index, and its lead over the next against their combined spread.
struct MixingRanking {
  double angle_deg = 0, next_angle_deg = 0;
  double best = 0, next = 0;  // the index at the two angles
  double margin = 0;          // best - next
  double spread = 0;          // hypot of their seed-to-seed sd; NaN with one pouring
};

struct MixingReport {
  std::vector<MixingSummary> angles;
  std::optional<MixingRanking> by_dm, by_lacey;  // with two angles or more
};

MixingRanking rank_mixing(const std::vector<MixingSummary>& out, double MixingSummary::*value,
                          double MixingSummary::*sd, int seeds) {
  std::vector<std::size_t> order(out.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return out[a].*value > out[b].*value; });
  const MixingSummary &best = out[order[0]], &next = out[order[1]];
  MixingRanking k;
  k.angle_deg = best.angle_deg;
  k.next_angle_deg = next.angle_deg;
  k.best = best.*value;
  k.next = next.*value;
  k.margin = k.best - k.next;
  k.spread = seeds < 2 ? std::nan("")
                       : std::hypot(std::isfinite(best.*sd) ? best.*sd : 0.0,
                                    std::isfinite(next.*sd) ? next.*sd : 0.0);
  return k;
}

MixingReport mixing_section(Report& r, const std::vector<FluidizedAngle>& results,
                            const FluidizedRun& run) {
  MixingReport report;
  std::vector<MixingSummary>& out = report.angles;
  nlohmann::json mixing = nlohmann::json::array(), series = nlohmann::json::array();
  render::Chart dm_chart, lacey_chart;
  dm_chart.title = "Degree of mixedness (seed Eq. 15), boxes A-D";
  lacey_chart.title = "Lacey index over the column";
  dm_chart.x_label = lacey_chart.x_label = "time since the gas went on, s";
  dm_chart.y_label = "DM";
  lacey_chart.y_label = "Lacey index";
  dm_chart.x_from_zero = dm_chart.y_from_zero = true;
  lacey_chart.x_from_zero = lacey_chart.y_from_zero = true;
  int colour = 0;
  for (const FluidizedAngle& a : results) {
    MixingSummary m;
    m.angle_deg = a.angle_deg;
    m.seeds = static_cast<int>(a.mixing.size());
    std::vector<double> dm_p, lacey_p, random, per_cell;
    for (const auto& s : a.mixing) {
      dm_p.push_back(s.dm_plateau);
      lacey_p.push_back(s.lacey_plateau);
      random.push_back(mean_of(s.dm_random, s.dm_random.size() / 2, s.dm_random.size()));
      per_cell.push_back(s.lacey_particles_per_cell);
    }
    std::vector<double> rise;
    for (const auto& s : a.mixing) rise.push_back(s.dm_last_quarter - s.dm_third_quarter);
    m.dm_rise = mean_sd(rise, nullptr);
    m.dm_plateau = mean_sd(dm_p, &m.dm_spread);
    m.rising = m.dm_rise > (std::isfinite(m.dm_spread) ? std::max(m.dm_spread, 0.02) : 0.05);
    m.lacey_plateau = mean_sd(lacey_p, &m.lacey_spread);
    m.dm_random = mean_sd(random, nullptr);
    m.lacey_particles_per_cell = mean_sd(per_cell, nullptr);
    // n of a random mixture's 1 - DM ~ 1/sqrt(n): the particles per box.
    m.particles_per_box = std::isfinite(m.dm_random) && m.dm_random < 1
                              ? 1.0 / ((1 - m.dm_random) * (1 - m.dm_random))
                              : std::nan("");
    out.push_back(m);
    nlohmann::json per_seed = nlohmann::json::array();
    for (const auto& s : a.mixing)
      per_seed.push_back({{"seed", s.seed},
                          {"settled_height", s.settled_height},
                          {"dm_plateau", finite_or_null(s.dm_plateau)},
                          {"lacey_plateau", finite_or_null(s.lacey_plateau)},
                          {"dm_third_quarter", finite_or_null(s.dm_third_quarter)},
                          {"dm_last_quarter", finite_or_null(s.dm_last_quarter)}});
    mixing.push_back({{"angle_deg", a.angle_deg},
                      {"dm_plateau", finite_or_null(m.dm_plateau)},
                      {"dm_spread", finite_or_null(m.dm_spread)},
                      {"dm_random_mixture", finite_or_null(m.dm_random)},
                      {"lacey_plateau", finite_or_null(m.lacey_plateau)},
                      {"lacey_spread", finite_or_null(m.lacey_spread)},
                      {"lacey_particles_per_cell", finite_or_null(m.lacey_particles_per_cell)},
                      {"dm_rise_last_quarter", finite_or_null(m.dm_rise)},
                      {"still_rising", m.rising},
                      {"seeds", m.seeds},
                      {"per_seed", per_seed}});
    // Mean and spread over the seeds at each sample time (the runs share their sample times).
    std::size_t n = a.mixing.front().t.size();
    for (const auto& s : a.mixing) n = std::min(n, s.t.size());
    render::Series dm_s, lacey_s;
    dm_s.label = lacey_s.label = angle_name(a.angle_deg);
    dm_s.colour = lacey_s.colour = curve_colour(colour++);
    dm_s.points = lacey_s.points = false;
    nlohmann::json t_j, dm_j, dm_sd_j, lacey_j, lacey_sd_j;
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<double> d, l;
      for (const auto& s : a.mixing) {
        if (std::isfinite(s.dm[i])) d.push_back(s.dm[i]);
        if (std::isfinite(s.lacey[i])) l.push_back(s.lacey[i]);
      }
      double d_sd = 0, l_sd = 0;
      const double d_m = mean_sd(d, &d_sd), l_m = mean_sd(l, &l_sd);
      const double t = a.mixing.front().t[i];
      t_j.push_back(t);
      dm_j.push_back(finite_or_null(d_m));
      dm_sd_j.push_back(finite_or_null(d_sd));
      lacey_j.push_back(finite_or_null(l_m));
      lacey_sd_j.push_back(finite_or_null(l_sd));
      if (std::isfinite(d_m)) {
        dm_s.x.push_back(t);
        dm_s.y.push_back(d_m);
        dm_s.y_error.push_back(std::isfinite(d_sd) ? d_sd : 0.0);
      }
      if (std::isfinite(l_m)) {
        lacey_s.x.push_back(t);
        lacey_s.y.push_back(l_m);
        lacey_s.y_error.push_back(std::isfinite(l_sd) ? l_sd : 0.0);
      }
    }
    series.push_back({{"angle_deg", a.angle_deg},
                      {"t", t_j},
                      {"dm", dm_j},
                      {"dm_sd", dm_sd_j},
                      {"lacey", lacey_j},
                      {"lacey_sd", lacey_sd_j}});
    dm_chart.series.push_back(dm_s);
    lacey_chart.series.push_back(lacey_s);
  }
  r.json["mixing"] = mixing;
  r.json["mixing_series"] = series;
  r.figure(dm_chart, "dm_vs_t.png");
  r.figure(lacey_chart, "lacey_vs_t.png");

  std::ostringstream& md = r.md;
  const int seeds = std::max(1, run.seeds);
  md << "## Mixing (paper Fig. 9)\n\n"
     << "Two tracer groups (the lower and upper halves of the settled bed along gravity, "
        "`particles.tracer = \"lower_upper\"`; the paper's Fig. 8 is missing from our copy). "
        "Sampling boxes A-D, one in each quadrant of the settled bed: Y 0.1-0.4 and 0.6-0.9 of "
        "W, Z 0.1-0.4 and 0.6-0.9 of the settled height (so DM = 0 when the gas goes on). DM is "
        "seed Eq. 15 over the four boxes; a random mixture scores 1 - 1/sqrt(n), not 1 (model.md), "
        "so the table gives that level too. The Lacey index is taken over "
     << kLaceyCellsY << " x " << kLaceyCellsZ
     << " cells of the column (n per occupied cell in the table). Curves: the mean over " << seeds
     << " pouring" << (seeds > 1 ? "s" : "")
     << ", bars +-1 standard deviation between them. Plateau: the mean over the second half of "
        "the run ("
     << fixed(0.5 * run.total(), 2) << "-" << fixed(run.total(), 2)
     << " s), spread: its standard deviation between the pourings.\n\n"
     << "![DM against time](dm_vs_t.png)\n![Lacey against time](lacey_vs_t.png)\n\n"
     << "| angle | DM plateau | spread (sd, " << seeds
     << " seeds) | rise, 3rd to 4th quarter | random-mixture DM | Lacey plateau | spread | "
        "particles per Lacey cell |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& m : out)
    md << "| " << m.angle_deg << " | " << fixed(m.dm_plateau, 3) << " | " << fixed(m.dm_spread, 3)
       << " | " << fixed(m.dm_rise, 3) << (m.rising ? " (still rising)" : "") << " | "
       << fixed(m.dm_random, 3) << " | " << fixed(m.lacey_plateau, 3) << " | "
       << fixed(m.lacey_spread, 3) << " | " << fixed(m.lacey_particles_per_cell, 0) << " |\n";
  if (std::any_of(out.begin(), out.end(), [](const MixingSummary& m) { return m.rising; }))
    md << "\n**Not a plateau everywhere.** Where DM still rises from the third to the fourth "
          "quarter of the run by more than the spread, the \"plateau\" is the mean of a rising "
          "curve: the run was shorter than the mixing time there (`experiment.duration` sets "
          "it).\n";
  md << "\nConvergence (DM, third against fourth quarter of each run):\n\n"
        "| angle | seed | third quarter | fourth quarter |\n|---|---|---|---|\n";
  for (const FluidizedAngle& a : results)
    for (const auto& s : a.mixing)
      md << "| " << a.angle_deg << " | " << s.seed << " | " << fixed(s.dm_third_quarter, 3) << " | "
         << fixed(s.dm_last_quarter, 3) << " |\n";
  // Which angle mixes best, and is it more than the seed-to-seed spread? By DM, then by Lacey.
  if (out.size() > 1) {
    report.by_dm = rank_mixing(out, &MixingSummary::dm_plateau, &MixingSummary::dm_spread, seeds);
    report.by_lacey =
        rank_mixing(out, &MixingSummary::lacey_plateau, &MixingSummary::lacey_spread, seeds);
    for (const auto& [index, key, k] :
         {std::tuple{"DM", "mixing_best_dm", *report.by_dm},
          std::tuple{"Lacey", "mixing_best_lacey", *report.by_lacey}}) {
      md << "\nBest mixed by " << index << ": " << k.angle_deg << " deg (" << fixed(k.best, 3)
         << "), then " << k.next_angle_deg << " deg (" << fixed(k.next, 3) << "): a difference of "
         << fixed(k.margin, 3) << " against a combined seed-to-seed spread of "
         << fixed(k.spread, 3) << " ("
         << (!std::isfinite(k.spread)  ? "one pouring per angle: no spread to compare with"
             : k.margin > 2 * k.spread ? "larger than twice the spread"
             : k.margin > k.spread     ? "larger than the spread, less than twice it"
                                       : "within the spread: not resolved")
         << "). The paper: highest at 10 deg.\n";
      r.json[key] = {{"angle_deg", k.angle_deg},
                     {"margin", k.margin},
                     {"margin_spread", finite_or_null(k.spread)}};
    }
  }
  md << "\n";
  return report;
}

std::vector<FluidizedAngle> run_all_fluidized(const sim::Case& bed,
                                              const ExperimentOptions& options,
                                              const FluidizedRun& run) {
  const std::vector<double> heights = profile_heights(bed);
  return for_each_angle<FluidizedAngle>(bed, options,
                                        [&](const sim::Case& b, double angle, bool progress) {
                                          return run_fluidized(b, angle, run, heights, progress);
                                        });
}

// u_mf of the vertical bed for the fluidized fraction: given, else Ergun with eps_mf = 0.45.
std::pair<double, std::string> fraction_threshold(const sim::Case& bed,
                                                  const ExperimentOptions& options) {
  if (options.umf > 0) return {options.umf, "given with --umf"};
  sim::Case vertical = bed;
  vertical.column.angle_deg = 0;
  sim::derive(vertical);
  return {vertical.derived.umf_ergun, "Ergun with eps_mf = 0.45, model.md section 6"};
}

}  // namespace

namespace {

// An experiment on the runs at the bubbling velocity: every angle with `seeds` pourings, then
// `section(report, results, run)` writes its part of results.json and report.md.
template <class Section>
int fluidized_experiment(const sim::Case& bed, const ExperimentOptions& options,
                         const std::filesystem::path& out_dir, int seeds, const char* title,
                         const char* what, Section section) {
  std::filesystem::create_directories(out_dir);
  const FluidizedRun run = fluidized_run(bed, options, seeds);
  const auto wall0 = Clock::now();
  const auto results = run_all_fluidized(bed, options, run);
  Report r;
  r.dir = out_dir;
  r.md << "# " << title << "\n\n";
  describe_bed(r.md, bed, options.quick);
  describe_run(r.md, run);
  section(r, results, run);
  r.json["run"] = run_json(run);
  finish_report(r, bed, options, std::chrono::duration<double>(Clock::now() - wall0).count(), what);
  return 0;
}

}  // namespace

int experiment_bubbles(const sim::Case& bed, const ExperimentOptions& options,
                       const std::filesystem::path& out_dir) {
  return fluidized_experiment(
      bed, options, out_dir, 1, "Where the voids rise", "bubbles",
      [](Report& r, const std::vector<FluidizedAngle>& results, const FluidizedRun&) {
        bubbles_section(r, results);
        for (const FluidizedAngle& a : results)
          std::fprintf(stderr,
                       "  %4.0f deg: upper/lower voidage %.3f +- %.3f; snapshots bubbles %d, "
                       "slugs %d, plugs %d, none %d\n",
                       a.angle_deg, a.side.ratio, a.side.ratio_se, a.bubbles, a.slugs, a.plugs,
                       a.none);
      });
}

int experiment_profiles(const sim::Case& bed, const ExperimentOptions& options,
                        const std::filesystem::path& out_dir) {
  return fluidized_experiment(
      bed, options, out_dir, 1, "Particle velocity profiles", "profiles",
      [&](Report& r, const std::vector<FluidizedAngle>& results, const FluidizedRun&) {
        std::vector<const FluidizedAngle*> all;
        for (const auto& a : results) all.push_back(&a);
        profiles_report(r, all, bed.particles.diameter);
      });
}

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

int experiment_mixing(const sim::Case& bed, const ExperimentOptions& options,
                      const std::filesystem::path& out_dir) {
  return fluidized_experiment(
      bed, options, out_dir, mixing_seeds(bed, options), "Mixing against inclination", "mixing",
      [](Report& r, const std::vector<FluidizedAngle>& results, const FluidizedRun& run) {
        for (const auto& m : mixing_section(r, results, run).angles)
          std::fprintf(stderr, "  %4.0f deg: DM plateau %.3f +- %.3f (random %.3f), Lacey %.3f\n",
                       m.angle_deg, m.dm_plateau, m.dm_spread, m.dm_random, m.lacey_plateau);
      });
}

// --- fluidbed reproduce ---

int reproduce(const sim::Case& bed, const ExperimentOptions& options,
              const std::filesystem::path& out_dir) {
  std::filesystem::create_directories(out_dir);
  const auto wall0 = Clock::now();
  const UmfSweep sweep = umf_sweep(bed, options);
  const FluidizedRun run = fluidized_run(bed, options, mixing_seeds(bed, options));
  std::fprintf(stderr, "reproduce: u_mf sweeps at %zu angle(s)\n", options.angles.size());
  const std::vector<UmfAngle> umf =
      for_each_angle<UmfAngle>(bed, options, [&](const sim::Case& b, double angle, bool progress) {
        return run_umf_sweep(b, angle, sweep, progress);
      });
  const double umf_wall = std::chrono::duration<double>(Clock::now() - wall0).count();
  std::fprintf(stderr, "reproduce: runs at %g m/s, %d pouring(s) per angle\n", run.velocity,
               run.seeds);
  const auto fluid0 = Clock::now();
  const std::vector<FluidizedAngle> fluid = run_all_fluidized(bed, options, run);
  const double fluid_wall = std::chrono::duration<double>(Clock::now() - fluid0).count();

  // The fraction's threshold: the measured u_mf of the vertical bed when swept, else as given.
  auto [umf0, source] = fraction_threshold(bed, options);
  for (const UmfAngle& a : umf)
    if (std::abs(a.angle_deg) < 1e-9 && options.umf <= 0) {
      umf0 = a.fit.umf;
      source = "measured here at 0 deg";
    }

  Report r;
  r.dir = out_dir;
  umf_section(r, bed, options, sweep, umf);
  describe_run(r.md, run);
  bubbles_section(r, fluid);
  std::vector<const FluidizedAngle*> profiled;
  for (const auto& a : fluid)
    if (std::abs(a.angle_deg - 30) < 1e-9) profiled.push_back(&a);
  if (profiled.empty())
    for (const auto& a : fluid) profiled.push_back(&a);
  profiles_report(r, profiled, bed.particles.diameter);
  const auto fractions = fraction_section(r, fluid, umf0, source);
  const MixingReport mixing_report = mixing_section(r, fluid, run);
  const std::vector<MixingSummary>& mixing = mixing_report.angles;
  r.json["run"] = run_json(run);
  const double wall = std::chrono::duration<double>(Clock::now() - wall0).count();
  r.json["wall_seconds_umf"] = umf_wall;
  r.json["wall_seconds_fluidized"] = fluid_wall;

  // --- The summary at the top: FluidBed against the paper, angle by angle ---
  std::ostringstream top;
  top << "# FluidBed against Chaikittisilp et al. (2006)\n\n";
  describe_bed(top, bed, options.quick);
  top << "Made by `fluidbed reproduce`" << (options.quick ? " --quick" : "") << " in "
      << fixed(wall, 0) << " s of wall time (u_mf sweeps " << fixed(umf_wall, 0) << " s, runs at "
      << run.velocity << " m/s " << fixed(fluid_wall, 0) << " s; " << angle_jobs(options)
      << " angle(s) at a time on " << cores() << " cores).\n\n"
      << "| angle | u_mf FluidBed, m/s | paper | Ergun (eps_mf) | DM plateau +- spread | Lacey | "
         "fluidized fraction | upper / lower voidage |\n|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < options.angles.size(); ++i)
    top << "| " << options.angles[i] << " | " << fixed(umf[i].fit.umf, 2) << " +- "
        << fixed(umf[i].fit.umf_uncertainty, 2) << " | " << paper_umf(options.angles[i]) << " | "
        << fixed(umf[i].ergun_g, 2) << " | " << fixed(mixing[i].dm_plateau, 3) << " +- "
        << fixed(mixing[i].dm_spread, 3) << " | " << fixed(mixing[i].lacey_plateau, 3) << " | "
        << fixed(fractions[i].fraction, 3) << " | " << fixed(fluid[i].side.ratio, 3) << " |\n";

  // Agreement, claim by claim (model.md section 5 lists what the paper reports).
  top << "\n## Where FluidBed agrees with the paper, and where not\n\n";
  const auto at = [&](double angle) -> int {
    for (std::size_t i = 0; i < options.angles.size(); ++i)
      if (std::abs(options.angles[i] - angle) < 1e-9) return static_cast<int>(i);
    return -1;
  };
  const int i0 = at(0), i10 = at(10), i30 = at(30);
  if (i0 >= 0 && i30 >= 0) {
    const double ours = umf[i30].fit.umf / umf[i0].fit.umf;
    top << "- **u_mf falls with the angle.** FluidBed " << fixed(umf[i0].fit.umf, 2) << " -> "
        << fixed(umf[i30].fit.umf, 2) << " m/s from 0 to 30 deg (x" << fixed(ours, 2)
        << "), the paper 2.1 -> 1.5 m/s (x0.71): "
        << (ours < 1 ? "the trend agrees" : "the trend does NOT agree") << "; "
        << (std::abs(ours - 0.714) < 0.1 ? "the ratio agrees within 0.1"
                                         : "the ratio differs by more than 0.1")
        << ". At 0 deg FluidBed's u_mf is " << fixed(100 * std::abs(umf[i0].fit.umf / 2.1 - 1), 0)
        << "% " << (umf[i0].fit.umf < 2.1 ? "below" : "above") << " the paper's and within "
        << fixed(100 * std::abs(umf[i0].fit.umf / umf[i0].ergun_g - 1), 0)
        << "% of Ergun with its own eps_mf (" << fixed(umf[i0].eps_mf, 3)
        << "), so the paper's higher value points to a looser bed or other constants (its "
           "Table 1 is missing from our copy).\n";
  }
  if (i0 >= 0 && i30 >= 0) {
    const double r30 = fluid[i30].side.ratio, r0 = fluid[i0].side.ratio;
    top << "- **Bubbles hug the upper wall at 30 deg, central at 0 deg.** Upper/lower voidage "
        << fixed(r0, 3) << " at 0 deg, " << fixed(r30, 3)
        << " at 30 deg: " << (r30 > 1.05 && std::abs(r0 - 1) < 0.1 ? "agrees" : "does not agree")
        << ". Snapshots "
        << "at 30 deg: " << fluid[i30].bubbles << " bubbles / " << fluid[i30].slugs << " slugs / "
        << fluid[i30].plugs << " plugs; at 0 deg " << fluid[i0].bubbles << " / " << fluid[i0].slugs
        << " / " << fluid[i0].plugs << ". "
        << (fluid[i0].slugs + fluid[i0].plugs > fluid[i0].bubbles &&
                    fluid[i30].slugs + fluid[i30].plugs > fluid[i30].bubbles
                ? "Most snapshots hold slugs or plugs spanning the column, not the paper's "
                  "bubbles: in a bed " +
                      fixed(bed.column.depth / bed.particles.diameter, 1) +
                      " diameters deep with one gas cell through the depth a void fills the "
                      "depth and grows across the width (see the pictures)."
                : "Most snapshots hold bubbles narrower than the column, as in the paper.")
        << "\n";
  }
  if (fractions.size() > 1) {
    const double first = fractions.front().fraction, last = fractions.back().fraction;
    top << "- **The fluidized fraction falls slightly with the angle.** " << fixed(first, 3)
        << " at " << fractions.front().angle_deg << " deg, " << fixed(last, 3) << " at "
        << fractions.back().angle_deg << " deg: "
        << (last >= first ? "does not fall: does not agree"
            : first - last <= 0.15
                ? "falls slightly, agrees"
                : "falls by " + fixed(first - last, 2) +
                      ": the trend agrees, the size does not (the paper: slightly)")
        << " (threshold u_mf " << fixed(umf0, 2) << " m/s, " << source << ").\n";
  }
  if (mixing_report.by_dm && mixing_report.by_lacey) {
    // How close the plateaus come to a random mixture's DM (1 - 1/sqrt(n) for n per box).
    double lowest = 1e300;
    int rising = 0;
    for (const auto& m : mixing) {
      lowest = std::min(lowest, m.dm_plateau / m.dm_random);
      rising += m.rising ? 1 : 0;
    }
    const auto claim = [&](const char* index, const MixingRanking& k) {
      std::ostringstream text;
      text << "by " << index << " at " << k.angle_deg << " deg, ahead by " << fixed(k.margin, 3)
           << (std::isfinite(k.spread) ? " against a seed-to-seed spread of " + fixed(k.spread, 3)
                                       : std::string(" (no seed spread: one pouring)"))
           << " (" << (std::abs(k.angle_deg - 10) < 1e-9 ? "agrees" : "does not agree")
           << (!std::isfinite(k.spread) || k.margin > k.spread ? "" : "; the order is not resolved")
           << ")";
      return text.str();
    };
    top << "- **Mixing is best at 10 deg.** FluidBed mixes best "
        << claim("DM", *mixing_report.by_dm) << ", and "
        << claim("the Lacey index", *mixing_report.by_lacey) << ". "
        << (rising > 0 ? "DM still rises at the end of the run at " + std::to_string(rising) +
                             " of " + std::to_string(mixing.size()) +
                             " angles: the order is that of the mixing over " +
                             fixed(run.total(), 1) + " s, not of final states. "
                       : std::string())
        << (lowest > 0.9 ? "Every plateau is within 10% of the random-mixture level 1 - "
                           "1/sqrt(n) of its boxes: DM saturates there."
                         : "The lowest plateau is " + fixed(100 * lowest, 0) +
                               "% of the random-mixture level 1 - 1/sqrt(n): not every angle "
                               "mixed fully in " +
                               fixed(run.total(), 1) + " s.")
        << "\n";
  }
  if (i10 < 0 && i0 < 0)
    top << "- (Angles 0 and 10 deg were not run: the comparison needs them.)\n";
  top << "\n**Why they differ.** The DEM dt (" << bed.derived.dt
      << " s) resolves a contact with only " << fixed(bed.derived.steps_per_contact, 1)
      << " steps (the realised restitution differs from the set 0.9); the bed is only "
      << fixed(bed.column.depth / bed.particles.diameter, 1)
      << " diameters deep with one gas cell through it, so the walls carry part of the bed and "
         "voids fill the depth; the paper's Table 1 (its exact parameters) and Fig. 8 (its box "
         "layout) are missing from our copy, so the stiffness, friction, wall treatment and box "
         "positions here are model.md's defaults.\n\n";
  std::ostringstream whole;
  whole << top.str() << r.md.str();
  std::swap(r.md, whole);
  finish_report(r, bed, options, wall, "reproduce");
  print_umf(umf);
  return 0;
}

}  // namespace app
