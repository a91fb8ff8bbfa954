#include "app/experiments/jobs.h"

#include <thread>

namespace app::detail {

int cores() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

int angle_jobs(const ExperimentOptions& options) {
  const int jobs = options.jobs > 0 ? options.jobs : cores();
  return std::clamp(jobs, 1, static_cast<int>(std::max<std::size_t>(1, options.angles.size())));
}

sim::Case per_job_case(const sim::Case& bed, int jobs) {
  sim::Case per_job = bed;
  if (jobs > 1) {
    const int threads = bed.numerics.threads > 0 ? bed.numerics.threads : cores();
    per_job.numerics.threads = std::max(1, threads / jobs);
  }
  return per_job;
}

}  // namespace app::detail
