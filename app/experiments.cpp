#include "app/experiments.h"

#include "sim/diagnostics.h"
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
#include <sstream>
#include <thread>

namespace app {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kPi = 3.14159265358979323846;
constexpr double kLidSupported = 1.2;  // dP / (weight per area x cos theta) above: lid-supported

// The paper's u_mf (model.md section 5): 2.1 m/s at 0 deg falling to 1.5 m/s at 30 deg.
std::string paper_umf(double angle) {
  if (std::abs(angle) < 1e-9) return "2.1";
  if (std::abs(angle - 30) < 1e-9) return "1.5";
  return "-";
}

double mean_of(const std::vector<double>& v, std::size_t a, std::size_t b) {
  if (b <= a) return std::nan("");
  return std::accumulate(v.begin() + static_cast<std::ptrdiff_t>(a),
                         v.begin() + static_cast<std::ptrdiff_t>(b), 0.0) /
         static_cast<double>(b - a);
}

// Standard error of the mean of a correlated series by batch means.
double batch_se(const std::vector<double>& v, int batches) {
  const std::size_t n = v.size();
  const auto b = static_cast<std::size_t>(std::max(2, batches));
  if (n < 2 * b) return std::nan("");
  std::vector<double> means;
  for (std::size_t k = 0; k < b; ++k) means.push_back(mean_of(v, k * n / b, (k + 1) * n / b));
  const double m = mean_of(means, 0, means.size());
  double s2 = 0;
  for (double x : means) s2 += (x - m) * (x - m);
  return std::sqrt(s2 / static_cast<double>(b - 1) / static_cast<double>(b));
}

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

// Angles run at once: options.jobs, at most one per angle.
int angle_jobs(const ExperimentOptions& options) {
  return std::clamp(options.jobs, 1,
                    static_cast<int>(std::max<std::size_t>(1, options.angles.size())));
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
    const int threads = bed.numerics.threads > 0
                            ? bed.numerics.threads
                            : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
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

}  // namespace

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
  sim::Case c = bed;
  c.column.angle_deg = angle_deg;
  c.gas.model = sim::GasModel::coupled;
  c.inlet.schedule.clear();
  c.inlet.velocity = sweep.fluidize_velocity;
  sim::derive(c);
  UmfAngle out;
  out.angle_deg = angle_deg;
  out.weight_per_area = c.derived.bed_weight_per_area / std::cos(angle_deg * kPi / 180.0);

  sim::State state = sim::make_state(c);
  const sim::SettleReport settle = sim::prepare_bed(state, c);
  out.settled = settle.settled;
  sim::enable_gas(state, c);
  const auto steps_for = [&](double seconds) {
    return std::max<std::int64_t>(1, std::llround(seconds / state.dt));
  };
  char label[48];
  std::snprintf(label, sizeof label, "u_mf sweep %g deg", angle_deg);
  const double total_time =
      sweep.fluidize_time + sweep.hold * static_cast<double>(sweep.levels.size());
  ProgressLine line(label, total_time, progress);
  const double t0 = state.time;
  state.controls.inlet_velocity = sweep.fluidize_velocity;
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
    line.update(state.time - t0, 0);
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

int experiment_umf(const sim::Case& bed, const ExperimentOptions& options,
                   const std::filesystem::path& out_dir) {
  namespace fs = std::filesystem;
  fs::create_directories(out_dir);
  const UmfSweep sweep = options.quick ? UmfSweep::quick() : UmfSweep{};
  const auto wall0 = Clock::now();
  const std::vector<UmfAngle> results =
      for_each_angle<UmfAngle>(bed, options, [&](const sim::Case& b, double angle, bool progress) {
        return run_umf_sweep(b, angle, sweep, progress);
      });
  const int jobs = angle_jobs(options);
  const double wall = std::chrono::duration<double>(Clock::now() - wall0).count();

  // --- results.json ---
  nlohmann::json umf = nlohmann::json::array();
  for (const UmfAngle& r : results) {
    nlohmann::json levels = nlohmann::json::array();
    for (const auto& l : r.levels)
      levels.push_back({{"u", l.u},
                        {"dp", l.dp},
                        {"dp_se", l.dp_se},
                        {"dp_first_half", l.dp_first_half},
                        {"dp_second_half", l.dp_second_half},
                        {"voidage", l.voidage},
                        {"bed_height", l.bed_height},
                        {"lid_supported", l.lid_supported}});
    const double cos_t = std::cos(r.angle_deg * kPi / 180.0);
    umf.push_back({{"angle_deg", r.angle_deg},
                   {"umf", r.fit.umf},
                   {"umf_uncertainty", r.fit.umf_uncertainty},
                   {"eps_mf", r.eps_mf},
                   {"plateau_dp", r.fit.plateau_dp},
                   {"plateau_dp_uncertainty", r.fit.plateau_dp_uncertainty},
                   {"plateau_over_weight", r.fit.plateau_dp / r.weight_per_area},
                   {"plateau_over_weight_cos", r.fit.plateau_dp / (r.weight_per_area * cos_t)},
                   {"weight_per_area", r.weight_per_area},
                   {"ergun_umf_g", r.ergun_g},
                   {"umf_over_ergun", r.fit.umf / r.ergun_g},
                   {"ergun_umf_g_cos", r.ergun_g_cos},
                   {"wen_yu_umf", r.wen_yu},
                   {"break_in_gap", r.fit.break_in_gap},
                   {"settled", r.settled},
                   {"wall_seconds", r.wall_seconds},
                   {"levels", levels}});
  }
  nlohmann::json j = results_envelope(bed, options, wall);
  j["umf"] = umf;
  j["sweep"] = nlohmann::json({{"fluidize_velocity", sweep.fluidize_velocity},
                               {"fluidize_time", sweep.fluidize_time},
                               {"levels", sweep.levels},
                               {"hold", sweep.hold},
                               {"skip", sweep.skip},
                               {"batches", sweep.batches}});
  write_file_atomic(out_dir / "results.json", j.dump(2) + "\n");

  // --- Figure: dP against U, one curve per angle (paper Fig. 2) ---
  render::Chart chart;
  chart.title = "Bed pressure drop during defluidization";
  chart.x_label = "U, m/s";
  chart.y_label = "pressure drop, Pa";
  chart.x_from_zero = chart.y_from_zero = true;
  int colour = 0;
  for (const UmfAngle& r : results) {
    render::Series s;
    char name[32];
    std::snprintf(name, sizeof name, "%g deg", r.angle_deg);
    s.label = name;
    s.colour = curve_colour(colour++);
    for (const auto& l : r.fit.levels) {
      s.x.push_back(l.u);
      s.y.push_back(l.dp);
      s.y_error.push_back(l.dp_se);
    }
    chart.series.push_back(s);
  }
  write_chart(chart, out_dir / "dp_vs_u.png");

  // --- report.md ---
  std::ostringstream md;
  md << "# Minimum fluidization against inclination\n\n"
     << "Case `" << bed.source << "`: " << bed.particles.count << " particles of "
     << bed.particles.diameter * 1e3 << " mm, column " << bed.column.width << " x "
     << bed.column.depth << " x " << bed.column.height << " m, dt " << bed.derived.dt << " s (t_c/"
     << fixed(bed.derived.steps_per_contact, 1) << ")"
     << (options.quick ? ", **quick sweep** (CI)" : "") << ".\n\n"
     << "Procedure (model.md section 5): pour and settle in the tilted column, fluidize at "
     << sweep.fluidize_velocity << " m/s for " << sweep.fluidize_time
     << " s, then hold each of U = ";
  for (std::size_t i = 0; i < sweep.levels.size(); ++i) md << (i ? ", " : "") << sweep.levels[i];
  md << " m/s for " << sweep.hold << " s, discard the first " << sweep.skip
     << " s and average the bed pressure drop over the rest (standard error from " << sweep.batches
     << " batch means). u_mf: the Ergun-form fixed-bed fit (a U + b U^2 through the origin) meets "
        "the plateau (least-squares break point; 1-sigma from the fits).\n\n"
     << "![dP against U](dp_vs_u.png)\n\n"
     << "| angle | u_mf FluidBed | paper | Ergun (eps_mf, g) | Ergun (eps_mf, g cos) | Wen-Yu | "
        "eps_mf | plateau dP | plateau / weight | plateau / (weight cos) |\n"
     << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const UmfAngle& r : results) {
    const double cos_t = std::cos(r.angle_deg * kPi / 180.0);
    md << "| " << r.angle_deg << " | " << fixed(r.fit.umf, 2) << " +- "
       << fixed(r.fit.umf_uncertainty, 2) << " | " << paper_umf(r.angle_deg) << " | "
       << fixed(r.ergun_g, 2) << " | " << fixed(r.ergun_g_cos, 2) << " | " << fixed(r.wen_yu, 2)
       << " | " << fixed(r.eps_mf, 3) << " | " << fixed(r.fit.plateau_dp, 0) << " +- "
       << fixed(r.fit.plateau_dp_uncertainty, 0) << " Pa | "
       << fixed(r.fit.plateau_dp / r.weight_per_area, 3) << " | "
       << fixed(r.fit.plateau_dp / (r.weight_per_area * cos_t), 3) << " |\n";
  }
  bool any_lid = false;
  for (const UmfAngle& r : results)
    for (const auto& l : r.levels) any_lid = any_lid || l.lid_supported;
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
  for (const UmfAngle& r : results)
    for (const auto& l : r.levels)
      md << "| " << r.angle_deg << " | " << l.u << " | " << fixed(l.dp, 0) << " | "
         << fixed(l.dp_se, 0) << " | " << fixed(l.dp_first_half, 0) << " | "
         << fixed(l.dp_second_half, 0) << " | " << fixed(l.voidage, 3)
         << (l.lid_supported ? " (lid)" : "") << " |\n";
  md << "\nWall time: " << fixed(wall, 1) << " s (" << jobs << " angle" << (jobs > 1 ? "s" : "")
     << " at a time).\n";
  write_file_atomic(out_dir / "report.md", md.str());
  std::fprintf(stderr, "wrote %s: results.json, report.md, dp_vs_u.png (%.1f s)\n", out_dir.c_str(),
               wall);
  for (const UmfAngle& r : results)
    std::fprintf(stderr,
                 "  %4.0f deg: u_mf %.2f +- %.2f m/s (Ergun %.2f with eps_mf %.3f), plateau "
                 "%.0f Pa = %.3f of the weight\n",
                 r.angle_deg, r.fit.umf, r.fit.umf_uncertainty, r.ergun_g, r.eps_mf,
                 r.fit.plateau_dp, r.fit.plateau_dp / r.weight_per_area);
  return 0;
}

// --- Bubbles ---

namespace {

nlohmann::json run_json(const BubbleRun& run) {
  return {{"velocity", run.velocity},
          {"warmup", run.warmup},
          {"duration", run.duration},
          {"sample_every", run.sample_every}};
}

}  // namespace

BubbleRun BubbleRun::quick() {
  BubbleRun r;
  r.warmup = 0.2;
  r.duration = 0.4;
  r.pictures = 2;
  return r;
}

VoidKind classify_voids(const sim::GasField& g, double bed_height, double angle_deg, double width,
                        double bubble_eps) {
  if (g.empty()) return VoidKind::none;
  const double tan_t = std::tan(angle_deg * kPi / 180.0);
  // In the bed: below the naturally level surface z = h + (y - W/2) tan(theta).
  const auto in_bed = [&](int j, int k) {
    const double y = (j + 0.5) * g.dy, z = (k + 0.5) * g.dz;
    return z < bed_height + (y - 0.5 * width) * tan_t;
  };
  const auto idx = [&](int j, int k) { return static_cast<std::size_t>(k) * g.ny + j; };
  std::vector<int> label(g.cells(), -1);
  VoidKind worst = VoidKind::none;
  int regions = 0;
  std::vector<std::pair<int, int>> stack;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j) {
      if (label[idx(j, k)] >= 0 || g.eps[idx(j, k)] < bubble_eps || !in_bed(j, k)) continue;
      // Flood fill one region (4-neighbours).
      std::vector<bool> columns(static_cast<std::size_t>(g.ny), false);
      bool touches_bottom = false;
      stack.assign(1, {j, k});
      label[idx(j, k)] = regions;
      while (!stack.empty()) {
        const auto [a, b] = stack.back();
        stack.pop_back();
        columns[static_cast<std::size_t>(a)] = true;
        touches_bottom = touches_bottom || b == 0;
        const std::pair<int, int> next[4] = {{a + 1, b}, {a - 1, b}, {a, b + 1}, {a, b - 1}};
        for (const auto& [c, d] : next) {
          if (c < 0 || d < 0 || c >= g.ny || d >= g.nz) continue;
          if (label[idx(c, d)] >= 0 || g.eps[idx(c, d)] < bubble_eps || !in_bed(c, d)) continue;
          label[idx(c, d)] = regions;
          stack.push_back({c, d});
        }
      }
      ++regions;
      const double span = static_cast<double>(std::count(columns.begin(), columns.end(), true)) /
                          static_cast<double>(g.ny);
      const VoidKind kind = span >= 0.9 && touches_bottom ? VoidKind::plug
                            : span >= 0.6                 ? VoidKind::slug
                                                          : VoidKind::bubbles;
      worst = std::max(worst, kind);
    }
  return worst;
}

namespace {

// Pour, settle and run a bed at `angle_deg` with the gas at run.velocity: run.warmup s discarded,
// then run.duration s with `sample` called every run.sample_every s on a snapshot.
void sampled_run(const sim::Case& bed, double angle_deg, const BubbleRun& run, bool progress,
                 const char* what,
                 const std::function<void(const std::shared_ptr<const sim::Snapshot>&,
                                          const sim::Case&, std::int64_t, std::int64_t)>& sample) {
  sim::Case c = bed;
  c.column.angle_deg = angle_deg;
  c.gas.model = sim::GasModel::coupled;
  c.inlet.schedule.clear();
  c.inlet.velocity = run.velocity;
  sim::derive(c);
  sim::State state = sim::make_state(c);
  sim::prepare_bed(state, c);
  sim::enable_gas(state, c);
  char label[48];
  std::snprintf(label, sizeof label, "%s %g deg", what, angle_deg);
  ProgressLine line(label, run.warmup + run.duration, progress);
  const double t0 = state.time;
  const auto steps_for = [&](double seconds) {
    return std::max<std::int64_t>(1, std::llround(seconds / state.dt));
  };
  for (std::int64_t k = 0, n = steps_for(run.warmup); k < n; ++k) sim::step(state);
  const std::int64_t every = steps_for(run.sample_every);
  const std::int64_t total = steps_for(run.duration);
  for (std::int64_t k = 1; k <= total; ++k) {
    sim::step(state);
    if (k % every == 0) {
      sample(sim::take_snapshot(state), c, k, total);
      line.update(state.time - t0, 0);
    }
  }
  line.finish();
}

}  // namespace

BubbleAngle run_bubbles(const sim::Case& bed, double angle_deg, const BubbleRun& run,
                        bool progress) {
  const auto wall0 = Clock::now();
  BubbleAngle out;
  out.angle_deg = angle_deg;
  sim::WallSideVoidageAccumulator side;
  const std::int64_t every =
      std::max<std::int64_t>(1, std::llround(run.sample_every / bed.derived.dt));
  sampled_run(
      bed, angle_deg, run, progress, "bubbles",
      [&](const std::shared_ptr<const sim::Snapshot>& snap, const sim::Case& c, std::int64_t k,
          std::int64_t total) {
        side.add(*snap);
        ++out.snapshots;
        switch (
            classify_voids(snap->gas, snap->diagnostics.bed_height, angle_deg, c.column.width)) {
          case VoidKind::none:
            ++out.none;
            break;
          case VoidKind::bubbles:
            ++out.bubbles;
            break;
          case VoidKind::slug:
            ++out.slugs;
            break;
          case VoidKind::plug:
            ++out.plugs;
            break;
        }
        const std::int64_t picture_every =
            std::max<std::int64_t>(1, total / std::max(1, run.pictures));
        if (k % picture_every < every && static_cast<int>(out.pictures.size()) < run.pictures)
          out.pictures.push_back(snap);
      });
  out.side = side.result();
  out.wall_seconds = std::chrono::duration<double>(Clock::now() - wall0).count();
  return out;
}

int experiment_bubbles(const sim::Case& bed, const ExperimentOptions& options,
                       const std::filesystem::path& out_dir) {
  namespace fs = std::filesystem;
  fs::create_directories(out_dir);
  const BubbleRun run = options.quick ? BubbleRun::quick() : BubbleRun{};
  const auto wall0 = Clock::now();
  const std::vector<BubbleAngle> results = for_each_angle<BubbleAngle>(
      bed, options, [&](const sim::Case& b, double angle, bool progress) {
        return run_bubbles(b, angle, run, progress);
      });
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
      render::write_png(scene.render(*results[a].pictures[k]), out_dir / name);
      names[a].push_back(name);
    }
  const double wall = std::chrono::duration<double>(Clock::now() - wall0).count();

  nlohmann::json bubbles = nlohmann::json::array();
  for (const BubbleAngle& r : results)
    bubbles.push_back({{"angle_deg", r.angle_deg},
                       {"upper_to_lower_voidage_ratio", r.side.ratio},
                       {"ratio_uncertainty", r.side.ratio_se},
                       {"upper_voidage", r.side.upper_voidage},
                       {"lower_voidage", r.side.lower_voidage},
                       {"bubble_area_upper_share", r.side.bubble_upper_share},
                       {"snapshots", r.snapshots},
                       {"snapshots_with_bubbles", r.bubbles},
                       {"snapshots_with_slugs", r.slugs},
                       {"snapshots_with_plugs", r.plugs},
                       {"snapshots_without_voids", r.none},
                       {"wall_seconds", r.wall_seconds}});
  nlohmann::json j = results_envelope(bed, options, wall);
  j["bubbles"] = bubbles;
  j["run"] = run_json(run);
  write_file_atomic(out_dir / "results.json", j.dump(2) + "\n");

  std::ostringstream md;
  md << "# Where the voids rise\n\nCase `" << bed.source << "`: " << bed.particles.count
     << " particles, U = " << run.velocity << " m/s" << (options.quick ? ", **quick** (CI)" : "")
     << ". After settling, the gas runs " << run.warmup << " s, then " << run.duration
     << " s are sampled every " << run.sample_every
     << " s. The upper-to-lower ratio is the time-averaged void fraction of the bed in the "
        "upper-wall half (Y < W/2) over that of the lower-wall half, cells below the naturally "
        "level bed surface only: > 1 puts the voids on the upper-wall side (the paper at 30 deg), "
        "~1 central (the paper at 0 deg). A snapshot's voids (connected cells with eps >= 0.8 in "
        "the bed) are a plug when one spans >= 0.9 W and touches the distributor, a slug when one "
        "spans >= 0.6 W, else bubbles.\n\n"
     << "| angle | upper / lower voidage | upper half | lower half | bubble area on the upper "
        "side | snapshots: bubbles / slugs / plugs / none |\n|---|---|---|---|---|---|\n";
  for (const BubbleAngle& r : results)
    md << "| " << r.angle_deg << " | " << fixed(r.side.ratio, 3) << " +- "
       << fixed(r.side.ratio_se, 3) << " | " << fixed(r.side.upper_voidage, 3) << " | "
       << fixed(r.side.lower_voidage, 3) << " | " << fixed(r.side.bubble_upper_share, 2) << " | "
       << r.bubbles << " / " << r.slugs << " / " << r.plugs << " / " << r.none << " |\n";
  md << "\n";
  for (std::size_t a = 0; a < results.size(); ++a) {
    md << "**" << results[a].angle_deg << " deg:**";
    for (const auto& n : names[a]) md << " ![" << n << "](" << n << ")";
    md << "\n\n";
  }
  md << "Wall time: " << fixed(wall, 1) << " s.\n";
  write_file_atomic(out_dir / "report.md", md.str());
  std::fprintf(stderr, "wrote %s: results.json, report.md, %zu pictures (%.1f s)\n",
               out_dir.c_str(), names.empty() ? 0 : names.size() * names[0].size(), wall);
  for (const BubbleAngle& r : results)
    std::fprintf(stderr,
                 "  %4.0f deg: upper/lower voidage %.3f +- %.3f; snapshots bubbles %d, slugs %d, "
                 "plugs %d, none %d\n",
                 r.angle_deg, r.side.ratio, r.side.ratio_se, r.bubbles, r.slugs, r.plugs, r.none);
  return 0;
}

// --- Profiles ---

ProfilesAngle run_profiles(const sim::Case& bed, double angle_deg, const BubbleRun& run,
                           const std::vector<double>& heights, bool progress) {
  const auto wall0 = Clock::now();
  ProfilesAngle out;
  out.angle_deg = angle_deg;
  out.heights = heights;
  const double half = 1.5 * bed.particles.diameter;
  std::vector<sim::VelocityProfile> profiles;
  for (double h : heights) profiles.emplace_back(h, half, 15);
  out.field_ny = std::max(1, static_cast<int>(std::lround(bed.column.width / 0.01)));
  out.field_nz = std::max(1, static_cast<int>(std::lround(bed.column.height / 0.02)));
  sim::VelocityField field(out.field_ny, out.field_nz);
  sampled_run(bed, angle_deg, run, progress, "profiles",
              [&](const std::shared_ptr<const sim::Snapshot>& snap, const sim::Case&, std::int64_t,
                  std::int64_t) {
                for (auto& p : profiles) p.add(*snap);
                field.add(*snap);
                ++out.snapshots;
              });
  for (const auto& p : profiles) out.profiles.push_back(p.bins());
  out.field = field.cells();
  out.wall_seconds = std::chrono::duration<double>(Clock::now() - wall0).count();
  return out;
}

int experiment_profiles(const sim::Case& bed, const ExperimentOptions& options,
                        const std::filesystem::path& out_dir) {
  namespace fs = std::filesystem;
  fs::create_directories(out_dir);
  const BubbleRun run = options.quick ? BubbleRun::quick() : BubbleRun{};
  // The paper's heights where the column reaches them; a short column gets thirds of its bed.
  std::vector<double> heights;
  for (double h : {0.09, 0.49, 0.69})
    if (h < bed.column.height) heights.push_back(h);
  if (heights.empty())
    for (double f : {0.25, 0.5, 0.75}) heights.push_back(f * bed.column.height);
  const auto wall0 = Clock::now();
  const std::vector<ProfilesAngle> results = for_each_angle<ProfilesAngle>(
      bed, options, [&](const sim::Case& b, double angle, bool progress) {
        return run_profiles(b, angle, run, heights, progress);
      });
  const double wall = std::chrono::duration<double>(Clock::now() - wall0).count();

  const auto finite_or_null = [](double v) -> nlohmann::json {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
  };
  nlohmann::json profiles = nlohmann::json::array();
  for (const ProfilesAngle& r : results) {
    nlohmann::json per_height = nlohmann::json::array();
    for (std::size_t h = 0; h < r.heights.size(); ++h) {
      nlohmann::json y, vy, vy_se, vz, vz_se, count;
      for (const auto& b : r.profiles[h]) {
        y.push_back(b.y);
        vy.push_back(finite_or_null(b.stats.mean_vy));
        vy_se.push_back(finite_or_null(b.stats.se_vy));
        vz.push_back(finite_or_null(b.stats.mean_vz));
        vz_se.push_back(finite_or_null(b.stats.se_vz));
        count.push_back(b.stats.count);
      }
      per_height.push_back({{"height", r.heights[h]},
                            {"y", y},
                            {"vy", vy},
                            {"vy_se", vy_se},
                            {"vz", vz},
                            {"vz_se", vz_se},
                            {"count", count}});
    }
    nlohmann::json field = nlohmann::json::array();
    for (const auto& c : r.field)
      if (c.stats.count > 0)
        field.push_back({{"y", c.y},
                         {"z", c.z},
                         {"vy", finite_or_null(c.stats.mean_vy)},
                         {"vz", finite_or_null(c.stats.mean_vz)},
                         {"count", c.stats.count}});
    profiles.push_back({{"angle_deg", r.angle_deg},
                        {"snapshots", r.snapshots},
                        {"heights", per_height},
                        {"field_cells", {r.field_ny, r.field_nz}},
                        {"field", field},
                        {"wall_seconds", r.wall_seconds}});
  }
  nlohmann::json j = results_envelope(bed, options, wall);
  j["profiles"] = profiles;
  j["run"] = run_json(run);
  write_file_atomic(out_dir / "results.json", j.dump(2) + "\n");

  // Figures: v_z and v_y against Y, one curve per height and angle (paper Fig. 4).
  for (const bool vertical : {true, false}) {
    render::Chart chart;
    chart.title = vertical ? "Particle v_z against Y (time-averaged)"
                           : "Particle v_y against Y (time-averaged)";
    chart.x_label = "Y, m (0: upper wall)";
    chart.y_label = vertical ? "v_z, m/s" : "v_y, m/s";
    int colour = 0;
    for (const ProfilesAngle& r : results)
      for (std::size_t h = 0; h < r.heights.size(); ++h) {
        render::Series s;
        char name[48];
        std::snprintf(name, sizeof name, "%g deg, H = %.2f m", r.angle_deg, r.heights[h]);
        s.label = name;
        s.colour = curve_colour(colour++);
        for (const auto& b : r.profiles[h]) {
          const double v = vertical ? b.stats.mean_vz : b.stats.mean_vy;
          const double e = vertical ? b.stats.se_vz : b.stats.se_vy;
          if (!std::isfinite(v)) continue;
          s.x.push_back(b.y);
          s.y.push_back(v);
          s.y_error.push_back(std::isfinite(e) ? e : 0.0);
        }
        chart.series.push_back(s);
      }
    write_chart(chart, out_dir / (vertical ? "profile_vz.png" : "profile_vy.png"));
  }

  std::ostringstream md;
  md << "# Particle velocity profiles\n\nCase `" << bed.source << "`: " << bed.particles.count
     << " particles, U = " << run.velocity << " m/s" << (options.quick ? ", **quick** (CI)" : "")
     << ". After settling, the gas runs " << run.warmup << " s, then " << run.duration
     << " s are sampled every " << run.sample_every
     << " s. Time-averaged particle velocities in slabs of +-" << 1.5 * bed.particles.diameter
     << " m around each height (column Z), 15 bins across W; standard errors treat each "
        "snapshot as one sample (snapshots 0.02 s apart are correlated: read them as lower "
        "bounds). The whole field (10 x 20 mm cells) is in results.json.\n\n"
     << "![v_z against Y](profile_vz.png)\n![v_y against Y](profile_vy.png)\n\n"
     << "| angle | H | mean v_z, upper-wall third | middle third | lower-wall third | particles "
        "sampled |\n|---|---|---|---|---|---|\n";
  for (const ProfilesAngle& r : results)
    for (std::size_t h = 0; h < r.heights.size(); ++h) {
      double sum[3] = {0, 0, 0};
      std::int64_t n[3] = {0, 0, 0}, total = 0;
      const auto& bins = r.profiles[h];
      for (std::size_t b = 0; b < bins.size(); ++b) {
        const std::size_t third = std::min<std::size_t>(2, 3 * b / bins.size());
        if (bins[b].stats.count > 0 && std::isfinite(bins[b].stats.mean_vz)) {
          sum[third] += bins[b].stats.mean_vz * static_cast<double>(bins[b].stats.count);
          n[third] += bins[b].stats.count;
        }
        total += bins[b].stats.count;
      }
      md << "| " << r.angle_deg << " | " << r.heights[h];
      for (int t = 0; t < 3; ++t)
        md << " | " << (n[t] > 0 ? fixed(sum[t] / static_cast<double>(n[t]), 3) : "-");
      md << " | " << total << " |\n";
    }
  md << "\nWall time: " << fixed(wall, 1) << " s.\n";
  write_file_atomic(out_dir / "report.md", md.str());
  std::fprintf(stderr,
               "wrote %s: results.json, report.md, profile_vz.png, profile_vy.png (%.1f s)\n",
               out_dir.c_str(), wall);
  return 0;
}

}  // namespace app
