#include "app/studies/precision/measure.h"

#include "sim/analysis.h"
#include "sim/diagnostics.h"
#include "sim/run_start.h"
#include "sim/snapshot.h"
#include "sim/step.h"

#include "app/studies/experiments/internal.h"
#include "app/studies/experiments/report.h"
#include "app/studies/interrupted.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace app::precision {
namespace {

using detail::Clock;
using detail::seconds_since;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kRestitutionPhases = 16;
constexpr double kPressureSampleDt = 1e-3;  // s: dP sampled at 1 kHz for its spectrum
constexpr int kMixingSnapshots = 5;         // the mixing indices: mean of the last 5 snapshots

// Steps for `seconds` (at least one), pushing every step's state through `each`.
template <class Each>
void run_for(detail::GasRun& run, double seconds, Each each) {
  for (std::int64_t k = 0, n = run.steps_for(seconds); k < n; ++k) {
    study_step(run.state);
    each(k);
  }
}

void fixed_bed(detail::GasRun& run, const PhasePlan& plan, Quantities& q) {
  run.state.controls.inlet_velocity = plan.fixed_velocity;
  const std::int64_t n = run.steps_for(plan.fixed_time);
  std::vector<double> dp;
  run_for(run, plan.fixed_time, [&](std::int64_t k) {
    if (k >= n / 2) dp.push_back(run.state.gas.stats.pressure_drop);
  });
  q.fixed_dp = sim::mean_of(dp, 0, dp.size());
}

void bubbling_bed(detail::GasRun& run, const PhasePlan& plan, Quantities& q) {
  sim::State& state = run.state;
  state.controls.inlet_velocity = plan.bubbling_velocity;
  const std::int64_t warm = run.steps_for(plan.warmup);
  const std::int64_t every = run.steps_for(plan.sample_every);
  const std::int64_t sample = run.steps_for(kPressureSampleDt);
  const std::int64_t total = run.steps_for(plan.warmup + plan.duration);
  std::vector<double> dp, heights, dm, lacey;
  sim::WallSideVoidageAccumulator side;
  const std::vector<sim::SamplingBox> boxes = sim::default_sampling_boxes();
  for (std::int64_t k = 1; k <= total; ++k) {
    study_step(state);
    if (k < warm) continue;
    if (k % sample == 0) dp.push_back(state.gas.stats.pressure_drop);
    if (k % every != 0) continue;
    const auto snap = sim::take_snapshot(state);
    side.add(*snap);
    heights.push_back(snap->diagnostics.bed_height);
    dm.push_back(sim::degree_of_mixing(*snap, boxes, run.settled_height).dm);
    lacey.push_back(sim::lacey_mixing(*snap, kLaceyCellsY, kLaceyCellsZ).index);
  }
  double sd = kNaN;
  q.dp_mean = sim::mean_sd(dp, &sd);
  q.dp_std = sd;
  q.expansion = sim::mean_of(heights, 0, heights.size()) / run.settled_height;
  q.frequency =
      sim::dominant_frequency(dp, static_cast<double>(sample) * state.dt, 1.0, 20.0, 191).frequency;
  q.voidage_ratio = side.result().ratio;
  const std::size_t from = dm.size() > kMixingSnapshots ? dm.size() - kMixingSnapshots : 0;
  q.dm = sim::finite_mean(dm, from, dm.size());
  q.lacey = sim::finite_mean(lacey, from, lacey.size());
}

}  // namespace

PhasePlan PhasePlan::of(const sim::Case& bed, bool quick) {
  PhasePlan p;
  const FluidizedRun run =
      quick ? FluidizedRun::quick(bed.experiment.velocity) : FluidizedRun::of(bed.experiment);
  p.bubbling_velocity = run.velocity;
  p.warmup = quick ? 0.15 : run.warmup;
  p.duration = quick ? 0.45 : run.duration;
  p.sample_every = run.sample_every;
  p.fixed_time = quick ? 0.1 : 0.3;
  return p;
}

Quantities::Quantities()
    : restitution_mean(kNaN),
      restitution_sd(kNaN),
      settled_height(kNaN),
      solid_fraction(kNaN),
      rotational_ratio(kNaN),
      fixed_dp(kNaN),
      dp_mean(kNaN),
      dp_std(kNaN),
      expansion(kNaN),
      frequency(kNaN),
      voidage_ratio(kNaN),
      dm(kNaN),
      lacey(kNaN),
      umf(kNaN),
      umf_se(kNaN),
      plateau(kNaN),
      plateau_se(kNaN) {}

void measure_settled(const sim::Case& c, UnitResult& out,
                     std::shared_ptr<sim::ParticleTable>* bed) {
  const auto wall0 = Clock::now();
  sim::RunStartOptions start;
  start.gas = sim::GasStart::off;
  sim::State state;
  const sim::SettleReport report = sim::start_run(state, c, start);
  out.cost.settle_wall = seconds_since(wall0);
  out.cost.settle_sim = report.time;
  out.settled = report.settled;
  const sim::Diagnostics d = sim::compute_diagnostics(state);
  out.q.settled_height = d.bed_height;
  out.q.solid_fraction = d.solid_fraction;
  out.q.rotational_ratio = d.kinetic_energy > 0 ? d.rotational_energy / d.kinetic_energy : kNaN;
  const sim::RestitutionStats e = sim::realised_restitution(c, kRestitutionPhases);
  out.q.restitution_mean = e.mean;
  out.q.restitution_sd = e.sd;
  if (bed)
    *bed = std::make_shared<sim::ParticleTable>(
        sim::particle_table(state, "the pouring's reference bed"));
}

void measure_gas(const sim::Case& c, const Rung& rung, const PhasePlan& plan,
                 const std::shared_ptr<const sim::ParticleTable>& bed, UnitResult& out) {
  detail::GasRun run{c, {}, {}, 0, 0};
  run.c.inlet.velocity = rung.sweep_only ? rung.sweep.fluidize_velocity : plan.fixed_velocity;
  sim::derive(run.c);
  sim::RunStartOptions start;
  start.initial = bed;
  start.settle = false;
  start.gas = sim::GasStart::always;
  sim::start_run(run.state, run.c, start);
  run.settled_height = sim::compute_diagnostics(run.state).bed_height;
  run.t0 = run.state.time;
  const auto wall0 = Clock::now();
  const std::int64_t step0 = run.state.step;
  if (!rung.sweep_only) {
    fixed_bed(run, plan, out.q);
    bubbling_bed(run, plan, out.q);
  }
  try {
    const UmfAngle sweep = detail::sweep_bed(run, rung.sweep, false);
    out.q.umf = sweep.fit.umf;
    out.q.umf_se = sweep.umf_uncertainty;  // statistical and protocol terms
    out.q.plateau = sweep.fit.plateau_dp;
    out.q.plateau_se = sweep.plateau_dp_uncertainty;
    for (const UmfLevel& l : sweep.levels) out.sweep.push_back({l.u, l.dp, l.dp_se});
  } catch (const std::invalid_argument& e) {  // no u_mf in this sweep; the rest stands
    out.error = std::string("u_mf: ") + e.what();
  }
  out.cost.gas_wall = seconds_since(wall0);
  out.cost.gas_sim = run.state.time - run.t0;
  out.cost.particle_steps =
      static_cast<double>(run.state.step - step0) * static_cast<double>(run.state.particles.size());
}

}  // namespace app::precision

namespace app::precision {

const std::vector<QuantityDef>& quantities() {
  static const std::vector<QuantityDef> all = {
      {"restitution_mean", "realised restitution (mean)", "-", &Quantities::restitution_mean, true},
      {"restitution_sd", "realised restitution (spread)", "-", &Quantities::restitution_sd, true},
      {"settled_height", "settled height", "m", &Quantities::settled_height, false},
      {"solid_fraction", "settled solid fraction", "-", &Quantities::solid_fraction, false},
      {"rotational_ratio", "rotational / translational energy at rest", "-",
       &Quantities::rotational_ratio, false},
      {"fixed_dp", "fixed-bed dP", "Pa", &Quantities::fixed_dp, false},
      {"umf", "u_mf", "m/s", &Quantities::umf, false},
      {"plateau", "plateau dP", "Pa", &Quantities::plateau, false},
      {"dp_mean", "bubbling dP mean", "Pa", &Quantities::dp_mean, false},
      {"dp_std", "bubbling dP std", "Pa", &Quantities::dp_std, false},
      {"expansion", "bed expansion", "-", &Quantities::expansion, false},
      {"frequency", "dominant dP frequency", "Hz", &Quantities::frequency, false},
      {"voidage_ratio", "upper / lower voidage", "-", &Quantities::voidage_ratio, false},
      {"dm", "DM", "-", &Quantities::dm, false},
      {"lacey", "Lacey index", "-", &Quantities::lacey, false},
  };
  return all;
}

}  // namespace app::precision
