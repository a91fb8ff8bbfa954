// The runs at the bubbling velocity (4 m/s in the paper) that the bubbles, profiles, fraction and
// mixing experiments share: one run per pouring and angle, the time averages and mixing series
// taken from it; and the start of every experiment's run (start_gas_run).
#include "sim/analysis.h"
#include "sim/clock.h"
#include "sim/diagnostics.h"
#include "sim/run_start.h"
#include "sim/snapshot.h"
#include "sim/step.h"

#include "app/run/output_files.h"
#include "app/studies/experiments.h"
#include "app/studies/experiments/internal.h"
#include "app/studies/experiments/jobs.h"
#include "app/studies/experiments/report.h"
#include "app/studies/interrupted.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

namespace app {

using namespace detail;

namespace detail {

GasRun start_gas_run(const sim::Case& bed, double angle_deg, double velocity,
                     std::uint64_t seed_offset) {
  GasRun run{bed, {}, {}, 0, 0};
  sim::Case& c = run.c;
  c.column.angle_deg = angle_deg;
  c.particles.seed = bed.particles.seed + seed_offset;
  c.gas.model = sim::GasModel::coupled;
  c.inlet.schedule.clear();
  if (const double ramp = bed.experiment.gas_ramp; ramp > 0)
    c.inlet.schedule = {{0.0, 0.0}, {ramp, velocity}};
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

// The run of the case's [experiment] section (or the quick one), with `seeds` pourings unless the
// command line gave a number.
FluidizedRun fluidized_run(const sim::Case& bed, const ExperimentOptions& options, int seeds) {
  FluidizedRun run = options.quick ? FluidizedRun::quick(bed.experiment.velocity)
                                   : FluidizedRun::of(bed.experiment);
  run.seeds = options.seeds > 0 ? options.seeds : seeds;
  return run;
}

int mixing_seeds(const sim::Case& bed, const ExperimentOptions& options) {
  return options.quick ? 2 : bed.experiment.seeds;
}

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

std::vector<FluidizedAngle> run_all_fluidized(const sim::Case& bed,
                                              const ExperimentOptions& options,
                                              const FluidizedRun& run) {
  const std::vector<double> heights = profile_heights(bed);
  return for_each_angle<FluidizedAngle>(bed, options, "runs at the bubbling velocity",
                                        [&](const sim::Case& b, double angle, bool progress) {
                                          return run_fluidized(b, angle, run, heights, progress);
                                        });
}

}  // namespace detail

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
      if (k > 0) study_step(state);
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
        ++sim::counter_of(
            sim::classify_voids(snap->gas, snap->diagnostics.bed_height, angle_deg, c.column.width),
            out.none, out.bubbles, out.slugs, out.plugs);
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
      line.update_steps(t, state.step, state.particles.size());
    }
    line.finish();
    // Plateau: the second half of the run; its third and fourth quarters show whether it is one.
    const std::size_t n = mix.t.size();
    mix.dm_plateau = sim::finite_mean(mix.dm, n / 2, n);
    mix.lacey_plateau = sim::finite_mean(mix.lacey, n / 2, n);
    mix.dm_third_quarter = sim::finite_mean(mix.dm, n / 2, 3 * n / 4);
    mix.dm_last_quarter = sim::finite_mean(mix.dm, 3 * n / 4, n);
    mix.lacey_particles_per_cell = lacey_n / static_cast<double>(std::max<std::size_t>(1, n));
    out.mixing.push_back(std::move(mix));
  }
  out.side = side.result();
  for (const auto& p : profiles) out.profiles.push_back(p.bins());
  out.field = field.cells();
  out.gas_y = gas_profile->y();
  out.gas_u = gas_profile->mean();
  out.gas_u_se = gas_profile->standard_error();
  out.wall_seconds = sim::seconds_since(wall0);
  return out;
}

}  // namespace app
