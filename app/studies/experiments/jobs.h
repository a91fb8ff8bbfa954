// The experiments' job scheduler: the angles of an experiment run `jobs` at a time, each on the
// case's threads divided among them.
#pragma once

#include "sim/case.h"

#include "app/studies/cluster/units.h"
#include "app/studies/cluster/world.h"
#include "app/studies/experiments.h"
#include "app/studies/experiments/codec.h"

#include <algorithm>
#include <cstddef>
#include <future>
#include <string>
#include <vector>

namespace app::detail {

// std::thread::hardware_concurrency(), at least 1.
int cores();

// "30 deg".
std::string angle_label(double angle_deg);

// Angles run at once: options.jobs (0: one per core; in an MPI world its ranks), at most one per
// angle.
int angle_jobs(const ExperimentOptions& options);

// Units run at once: options.jobs (0: one per core), at most `count`.
int unit_jobs(const ExperimentOptions& options, std::size_t count);

// "2 angle(s) at a time on 2 cores", "3 angle(s) at a time over 3 MPI ranks (2 on this machine)".
std::string how_run(const ExperimentOptions& options);

// The case each of `jobs` angle runs gets: numerics.threads divided among them (>= 1 each).
sim::Case per_job_case(const sim::Case& bed, int jobs);

// Runs `one(k, bed, progress)` for every unit k < count, `jobs` units at a time (each on the
// case's threads divided among them); results in the order of the units. Progress lines only
// when the units run one at a time. In an MPI world (app/cluster) the units are spread over its
// ranks instead, one per rank at a time, each rank on the case's threads divided among the ranks
// on its machine; `label(k)` names a unit there ("u_mf sweep 30 deg").
template <class Result, class Fn, class Label>
std::vector<Result> for_each_unit(const sim::Case& bed, const ExperimentOptions& options,
                                  std::size_t count, Label label, Fn one) {
  if (cluster::active()) {  // even with no units: the other ranks stop at its end
    const sim::Case per_rank = per_job_case(bed, cluster::ranks_here());
    cluster::UnitPlan plan;
    plan.count = count;
    plan.label = label;
    plan.progress = options.progress;
    return cluster::run_units<Result>(plan, [&](std::size_t k) { return one(k, per_rank, false); });
  }
  std::vector<Result> results(count);
  if (count == 0) return results;
  const int jobs = unit_jobs(options, count);
  const sim::Case per_job = per_job_case(bed, jobs);
  const bool progress = options.progress && jobs == 1;
  for (std::size_t first = 0; first < count; first += jobs) {
    std::vector<std::future<Result>> running;
    for (std::size_t k = first; k < std::min(count, first + jobs); ++k)
      running.push_back(
          std::async(std::launch::async, [&, k] { return one(k, per_job, progress); }));
    for (std::size_t k = 0; k < running.size(); ++k) results[first + k] = running[k].get();
  }
  return results;
}

// Runs `one(bed, angle, progress)` for every angle of `options` (for_each_unit, one unit an
// angle); `what` names them ("u_mf sweep": "u_mf sweep 30 deg").
template <class Result, class Fn>
std::vector<Result> for_each_angle(const sim::Case& bed, const ExperimentOptions& options,
                                   const char* what, Fn one) {
  return for_each_unit<Result>(
      bed, options, options.angles.size(),
      [&](std::size_t k) { return std::string(what) + " " + angle_label(options.angles[k]); },
      [&](std::size_t k, const sim::Case& b, bool progress) {
        return one(b, options.angles[k], progress);
      });
}

}  // namespace app::detail
