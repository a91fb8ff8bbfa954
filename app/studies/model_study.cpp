// The model study's runs: the built-in settings, one unit per setting and pouring (the u_mf sweep,
// then the bubbling velocity on the same bed), spread over the cores. The report is in
// model_study_report.cpp.
#include "app/studies/model_study.h"

#include "sim/analysis.h"
#include "sim/angles.h"
#include "sim/diagnostics.h"
#include "sim/snapshot.h"
#include "sim/step.h"

#include "app/studies/experiments/internal.h"
#include "app/studies/experiments/jobs.h"
#include "app/studies/interrupted.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <future>
#include <stdexcept>

namespace app {

namespace {

using detail::Clock;

// A taller column keeps 10 mm gas cells (gas.cell_size) and the warm-up holds the ramp.
const std::vector<std::string> kTall = {"column.height=2.0", "gas.cell_size=0.01"};
const std::vector<std::string> kRamp = {"experiment.gas_ramp=1.0", "experiment.warmup=1.0"};

std::vector<std::string> join(std::initializer_list<std::vector<std::string>> parts) {
  std::vector<std::string> out;
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

}  // namespace

const std::vector<ModelSetting>& model_settings() {
  static const std::vector<ModelSetting> all = {
      {"reconstruction", "the case as it is (1 m column, the gas on as a step)", {}},
      {"tall", "a 2 m column (the top 1.6 m above the bed)", kTall},
      {"ramp", "the gas on as a 1 s ramp from 0", kRamp},
      {"tall+ramp", "2 m column, 1 s ramp", join({kTall, kRamp})},
      {"tall+ramp+smooth-fb", "... front and back walls frictionless",
       join({kTall, kRamp, {"contact.front_back_friction=0"}})},
      {"tall+ramp+rough-fb", "... front and back walls mu 0.6",
       join({kTall, kRamp, {"contact.front_back_friction=0.6"}})},
      {"tall+ramp+kt2/7", "... k_t = 2/7 k_n (the rotational mode stable at the paper's dt)",
       join({kTall, kRamp, {"contact.tangential_ratio=0.2857142857142857"}})},
      {"tall+ramp+rolling", "... rolling resistance mu_r 0.1",
       join({kTall, kRamp, {"contact.rolling_friction=0.1"}})},
      {"tall+ramp+10x3", "... cross-section 0.10 x 0.03 m",
       join({kTall, kRamp, {"column.width=0.10", "column.depth=0.03"}})},
      {"tall+ramp+20x1.5", "... cross-section 0.20 x 0.015 m",
       join({kTall, kRamp, {"column.width=0.20", "column.depth=0.015"}})},
      {"tall+ramp+kt2/7+rolling", "... k_t = 2/7 k_n and rolling resistance mu_r 0.05",
       join({kTall,
             kRamp,
             {"contact.tangential_ratio=0.2857142857142857", "contact.rolling_friction=0.05"}})},
      {"tall+ramp+kt2/7+smooth-fb", "... k_t = 2/7 k_n and frictionless front and back walls",
       join({kTall,
             kRamp,
             {"contact.tangential_ratio=0.2857142857142857", "contact.front_back_friction=0"}})},
  };
  return all;
}

namespace {

const ModelSetting& find_setting(const std::string& name) {
  std::string known;
  for (const ModelSetting& s : model_settings()) {
    if (s.name == name) return s;
    known += (known.empty() ? "" : ", ") + s.name;
  }
  throw std::invalid_argument("model-study: no setting '" + name + "'; the settings are: " + known);
}

// The sweep's held levels, and dP over the weight above 1.15 u_mf (the weight read-out, else the
// fit's).
void judge_sweep(ModelUnit& u) {
  const UmfAngle& a = u.sweep;
  const double w = a.weight_per_area * std::cos(sim::radians(a.angle_deg));
  const double umf = std::isfinite(a.readouts.weight) ? a.readouts.weight : a.fit.umf;
  for (const UmfLevel& l : a.levels) {
    if (l.lid_supported) ++(l.lid_contact >= 0.5 ? u.lid_levels : u.wall_levels);
    if (l.u >= 1.15 * umf) {
      u.plateau_worst = std::max(u.plateau_worst, std::abs(l.dp / w - 1.0));
      ++u.plateau_levels;
    }
  }
}

// After the sweep: the gas up to the bubbling velocity (over the case's ramp, or at once), the
// warm-up, then the kind of the voids every sample_every.
void bubbling_phase(detail::GasRun& run, bool quick, ModelUnit& u) {
  sim::State& s = run.state;
  const sim::ExperimentConfig& e = run.c.experiment;
  const double u0 = s.controls.inlet_velocity, u1 = e.velocity;
  const std::int64_t ramp = e.gas_ramp > 0 ? run.steps_for(e.gas_ramp) : 0;
  for (std::int64_t k = 1; k <= ramp; ++k) {
    s.controls.inlet_velocity = u0 + (u1 - u0) * static_cast<double>(k) / ramp;
    study_step(s);
  }
  s.controls.inlet_velocity = u1;
  const double warmup = quick ? 0.2 : 0.5, duration = quick ? 0.4 : 1.5;
  for (std::int64_t k = 0, n = run.steps_for(warmup); k < n; ++k) study_step(s);
  const std::int64_t every = run.steps_for(e.sample_every);
  for (std::int64_t k = 0, n = run.steps_for(duration); k <= n; ++k) {
    if (k > 0) study_step(s);
    if (k % every != 0) continue;
    const auto snap = sim::take_snapshot(s);
    ++u.snapshots;
    ++sim::counter_of(sim::classify_voids(snap->gas, snap->diagnostics.bed_height,
                                          run.c.column.angle_deg, run.c.column.width),
                      u.none, u.bubbles, u.slugs, u.plugs);
  }
}

ModelUnit run_unit(const sim::Case& c, const std::string& setting, double angle_deg, bool quick,
                   int threads) {
  const auto wall0 = Clock::now();
  sim::Case bed = c;
  bed.numerics.threads = threads;
  ModelUnit u;
  u.setting = setting;
  u.seed = bed.particles.seed;
  const UmfSweep sweep = quick ? UmfSweep::quick() : UmfSweep::of(bed.experiment);
  detail::GasRun run = detail::start_gas_run(bed, angle_deg, sweep.fluidize_velocity);
  u.sweep = detail::sweep_bed(run, sweep, false);
  judge_sweep(u);
  bubbling_phase(run, quick, u);
  u.wall_seconds = detail::seconds_since(wall0);
  return u;
}

}  // namespace

int model_study(const std::string& case_file, const std::vector<std::string>& overrides,
                const ModelStudyOptions& options, const std::filesystem::path& out_dir,
                const std::string& command) {
  std::vector<const ModelSetting*> settings;
  if (options.settings.empty())
    for (const ModelSetting& s : model_settings()) settings.push_back(&s);
  else
    for (const std::string& name : options.settings) settings.push_back(&find_setting(name));
  // Every unit's case first: a setting the case refuses stops the study before anything runs.
  struct Planned {
    const ModelSetting* setting;
    sim::Case bed;
  };
  std::vector<Planned> plan;
  for (const ModelSetting* s : settings)
    for (int k = 0; k < options.seeds; ++k) {
      std::vector<std::string> o = overrides;
      o.insert(o.end(), s->overrides.begin(), s->overrides.end());
      sim::Case bed = sim::load_case(case_file, o);
      bed.particles.seed += static_cast<std::uint64_t>(k);
      plan.push_back({s, bed});
    }
  std::filesystem::create_directories(out_dir);
  const sim::Case& first = plan.front().bed;
  const int cores = detail::cores();
  const int jobs = std::max(
      1, std::min<int>(options.jobs > 0 ? options.jobs : cores, static_cast<int>(plan.size())));
  const int all_threads = first.numerics.threads > 0 ? first.numerics.threads : cores;
  const int threads = std::max(1, all_threads / jobs);
  const auto wall0 = Clock::now();
  std::vector<ModelUnit> units(plan.size());
  for (std::size_t at = 0; at < plan.size(); at += static_cast<std::size_t>(jobs)) {
    std::vector<std::future<ModelUnit>> running;
    for (std::size_t k = at; k < std::min(plan.size(), at + static_cast<std::size_t>(jobs)); ++k)
      running.push_back(std::async(std::launch::async, [&, k] {
        return run_unit(plan[k].bed, plan[k].setting->name, options.angle_deg, options.quick,
                        threads);
      }));
    for (std::size_t k = 0; k < running.size(); ++k) {
      units[at + k] = running[k].get();
      const ModelUnit& u = units[at + k];
      if (options.progress)
        std::fprintf(stderr,
                     "  %s, seed %llu: u_mf %.2f (weight) %.2f (fit) %.2f (onset) m/s, eps_mf "
                     "%.3f, held %d lid + %d walls, %.0f s\n",
                     u.setting.c_str(), static_cast<unsigned long long>(u.seed),
                     u.sweep.readouts.weight, u.sweep.readouts.fit, u.sweep.readouts.onset,
                     u.sweep.eps_mf, u.lid_levels, u.wall_levels, u.wall_seconds);
    }
  }
  std::vector<ModelSetting> ran;
  for (const ModelSetting* s : settings) ran.push_back(*s);
  write_model_study(first, ran, units, options, out_dir, command, detail::seconds_since(wall0),
                    jobs);
  return 0;
}

}  // namespace app
