#include "app/studies/experiments/jobs.h"

#include <cstdio>
#include <thread>

namespace app::detail {

int cores() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

std::string angle_label(double angle_deg) {
  char text[32];
  std::snprintf(text, sizeof text, "%g deg", angle_deg);
  return text;
}

int angle_jobs(const ExperimentOptions& options) {
  const int jobs = cluster::active() ? cluster::size() : options.jobs > 0 ? options.jobs : cores();
  return std::clamp(jobs, 1, static_cast<int>(std::max<std::size_t>(1, options.angles.size())));
}

int unit_jobs(const ExperimentOptions& options, std::size_t count) {
  const int jobs = options.jobs > 0 ? options.jobs : cores();
  return std::clamp(jobs, 1, static_cast<int>(std::max<std::size_t>(1, count)));
}

std::string how_run(const ExperimentOptions& options) {
  const std::string at_once = std::to_string(angle_jobs(options)) + " angle(s) at a time";
  if (cluster::active()) return at_once + " over " + cluster::describe();
  return at_once + " on " + std::to_string(cores()) + " cores";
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
