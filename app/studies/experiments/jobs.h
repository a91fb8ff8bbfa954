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

// "2 angle(s) at a time on 2 cores", "3 angle(s) at a time over 3 MPI ranks (2 on this machine)".
std::string how_run(const ExperimentOptions& options);

// The case each of `jobs` angle runs gets: numerics.threads divided among them (>= 1 each).
sim::Case per_job_case(const sim::Case& bed, int jobs);

// Runs `one(bed, angle, progress)` for every angle, `jobs` angles at a time (each on the case's
// threads divided among them); results in the order of the angles. Progress lines only when the
// angles run one at a time. In an MPI world (app/cluster) the angles are its units instead, one
// per rank at a time, each rank on the case's threads divided among the ranks on its machine;
// `what` names them ("u_mf sweep": "u_mf sweep 30 deg").
template <class Result, class Fn>
std::vector<Result> for_each_angle(const sim::Case& bed, const ExperimentOptions& options,
                                   const char* what, Fn one) {
  if (cluster::active()) {  // even with no angles: the other ranks stop at its end
    const sim::Case per_rank = per_job_case(bed, cluster::ranks_here());
    cluster::UnitPlan plan;
    plan.count = options.angles.size();
    plan.label = [&](std::size_t k) {
      return std::string(what) + " " + angle_label(options.angles[k]);
    };
    plan.progress = options.progress;
    return cluster::run_units<Result>(
        plan, [&](std::size_t k) { return one(per_rank, options.angles[k], false); });
  }
  std::vector<Result> results(options.angles.size());
  if (options.angles.empty()) return results;
  const int jobs = angle_jobs(options);
  const sim::Case per_job = per_job_case(bed, jobs);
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

}  // namespace app::detail
