// The study's plan and run: the rungs of the chosen knobs, the distinct settings among them (one
// unit per setting and pouring), the pourings' reference beds settled once, the units run `jobs`
// at a time, longest first and otherwise interleaved (the machine's speed drifts: the rungs of
// one cost see the same drift), then each rung's errors against its ladder's most resolved rung.
#include "app/studies/precision/study.h"

#include "sim/analysis/statistics.h"
#include "sim/analysis/umf.h"
#include "sim/clock.h"
#include "sim/fidelity.h"

#include "app/run/version.h"
#include "app/studies/cluster/units.h"
#include "app/studies/cluster/world.h"
#include "app/studies/experiments/jobs.h"
#include "app/studies/interrupted.h"
#include "app/studies/precision/results.h"
#include "app/studies/precision/unit_store.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <future>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace app {
namespace precision {

std::string duration_text(double seconds) {
  char text[32];
  if (seconds < 120)
    std::snprintf(text, sizeof text, "%.0f s", seconds);
  else if (seconds < 7200)
    std::snprintf(text, sizeof text, "%.0f min", seconds / 60);
  else
    std::snprintf(text, sizeof text, "%.1f h", seconds / 3600);
  return text;
}

namespace {

using sim::Clock;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The case as to_toml writes it, without its comments (a key's documentation may change between
// builds; the settings are what a unit's file must match): each line up to its "  # ".
std::string settings_text(const sim::Case& s) {
  std::istringstream in(sim::to_toml(s));
  std::string text, line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const std::size_t comment = line.find("  # ");
    line = line.substr(0, comment);
    while (!line.empty() && line.back() == ' ') line.pop_back();
    text += line + "\n";
  }
  return text;
}

// The settings a rung runs, as text: the resolved case with dt and gas_every spelled out (two
// rungs that step alike are one unit however they were asked for), and what the gas phases do.
std::string signature(const sim::Case& c, const Rung& r) {
  sim::Case s = c;
  s.time.fidelity = sim::Fidelity::custom;
  s.time.dt = c.derived.dt;
  s.time.gas_every = c.derived.gas_every;
  std::ostringstream out;
  out << settings_text(s) << "\nsweep_only " << r.sweep_only << " fluidize "
      << r.sweep.fluidize_velocity << " " << r.sweep.fluidize_time << " hold " << r.sweep.hold
      << " skip " << r.sweep.skip << " levels";
  for (double u : r.sweep.levels) out << " " << u;
  return out.str();
}

struct Unit {
  sim::Case c;           // the rung's case (seed of pouring 0)
  Rung rung;             // the first rung with these settings
  bool own_bed = false;  // settles its own pour (a DEM rung unlike the reference)
  std::string signature;
};

double median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Runs fn(i) for i in [0, n), `jobs` at a time, in order of i.
template <class Fn>
void parallel_for(int n, int jobs, Fn fn) {
  std::atomic<int> next{0};
  std::vector<std::future<void>> workers;
  for (int w = 0; w < std::max(1, jobs); ++w)
    workers.push_back(std::async(std::launch::async, [&] {
      for (int i = next++; i < n; i = next++) fn(i);
    }));
  for (auto& w : workers) w.get();
}

sim::Case with_seed(const sim::Case& c, int pouring, const sim::Case& bed) {
  sim::Case out = c;
  out.particles.seed = bed.particles.seed + static_cast<std::uint64_t>(pouring);
  sim::derive(out);
  return out;
}

// The rungs of the knobs into study.rungs, and the distinct settings among them.
std::vector<Unit> plan_units(Study& study, const std::vector<std::string>& knobs) {
  const sim::Case& bed = study.bed;
  const PrecisionOptions& options = study.options;
  std::vector<Unit> units;
  std::map<std::string, int> unit_of;
  const sim::Case reference = reference_case(bed);
  for (const std::string& knob : knobs) {
    for (const Rung& r : ladder(knob, bed, options.quick)) {
      const sim::Case c = rung_case(bed, r);
      const std::string sig = signature(c, r);
      auto [it, added] = unit_of.emplace(sig, static_cast<int>(units.size()));
      if (added) {
        Unit u{c, r, false, sig};
        // A DEM rung settles its own pour unless its DEM is the reference's.
        sim::Case dem_only = c;
        dem_only.gas = reference.gas;
        dem_only.time.gas_every = reference.time.gas_every;
        sim::derive(dem_only);
        u.own_bed = r.dem && signature(dem_only, Rung{}) != signature(reference, Rung{});
        units.push_back(u);
      }
      RungResult rr;
      rr.rung = r;
      rr.unit = it->second;
      study.rungs.push_back(rr);
    }
  }
  study.units = static_cast<int>(units.size());
  return units;
}

// A unit's work, in particle steps: its gas phases' simulated time over its dt, its own pour
// counted as one simulated second (the order of the run, not a figure anyone reads).
double expected_work(const Unit& u, const PhasePlan& plan) {
  const Rung& r = u.rung;
  double sim_time =
      r.sweep.fluidize_time + r.sweep.hold * static_cast<double>(r.sweep.levels.size());
  if (!r.sweep_only) sim_time += plan.fixed_time + plan.warmup + plan.duration;
  if (u.own_bed) sim_time += 1.0;
  return sim_time / u.c.derived.dt * static_cast<double>(u.c.particles.count);
}

// The particle steps of settling one pouring's reference bed, counted as one simulated second at
// the reference dt (as expected_work counts a DEM rung's own pour).
double reference_bed_work(const Study& study) {
  const sim::Case reference = reference_case(study.bed);
  return 1.0 / reference.derived.dt * reference.particles.count;
}

// The study's particle steps: every unit x pouring (expected_work) and each pouring's reference
// bed.
double planned_particle_steps(const Study& study, const std::vector<Unit>& units) {
  double total = reference_bed_work(study) * study.pourings;
  for (const Unit& u : units) total += expected_work(u, study.plan) * study.pourings;
  return total;
}

// Its wall time at `rate` particle steps per second a unit, study.jobs at a time.
std::string planned_duration(const Study& study, const std::vector<Unit>& units, double rate) {
  return duration_text(planned_particle_steps(study, units) / (rate * std::max(1, study.jobs)));
}

// The hash a unit's file carries: its settings, its pouring's seed and the u_mf break rule that
// read its sweep (sim::kFixedBedFormError): a unit read under another rule is run again, not mixed
// in (its file keeps no sweep to read again).
std::string unit_hash(const Unit& unit, int pouring, const sim::Case& bed) {
  char rule[64];
  std::snprintf(rule, sizeof rule, "\nu_mf break allowance %.6g", sim::kFixedBedFormError);
  return settings_hash(unit.signature + "\nseed " + std::to_string(bed.particles.seed + pouring) +
                       rule);
}

// `--plan`: the units in the order they run, what each costs in simulated time and particle steps
// (the settling of a DEM rung's own pour, and of each pouring's reference bed, counted as one
// simulated second, as expected_work does), how many of its pourings out_dir/units holds finished
// for these settings, and the wall time that makes at `rate` (and what --resume leaves of it).
void print_plan(const Study& study, const std::vector<Unit>& units, double rate,
                const std::filesystem::path& out_dir) {
  const PhasePlan& plan = study.plan;
  std::vector<std::size_t> order(units.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return expected_work(units[a], plan) > expected_work(units[b], plan);
  });
  std::printf("# fluidbed precision --plan: %s, %d particles, %d pourings, %d units at a time\n",
              study.bed.source.c_str(), study.bed.particles.count, study.pourings, study.jobs);
  std::printf("%4s %10s %6s %10s %14s %7s  %s\n", "unit", "dt [s]", "gas/", "sim [s]", "p-steps",
              "stored", "rungs");
  // What --resume leaves: the units not stored, and the reference bed of each pouring with one.
  int stored_all = 0;
  double left_work = 0;
  std::vector<bool> pouring_left(static_cast<std::size_t>(study.pourings), false);
  for (std::size_t i : order) {
    const Unit& u = units[i];
    const double work = expected_work(u, plan);
    std::string rungs;
    for (const RungResult& r : study.rungs)
      if (r.unit == static_cast<int>(i))
        rungs += (rungs.empty() ? "" : ", ") + r.rung.knob + " " + r.rung.label;
    int stored = 0;
    for (int p = 0; p < study.pourings; ++p) {
      if (load_unit(out_dir, static_cast<int>(i), p, unit_hash(u, p, study.bed))) {
        ++stored;
        continue;
      }
      left_work += work;
      pouring_left[static_cast<std::size_t>(p)] = true;
    }
    stored_all += stored;
    const std::string of = std::to_string(stored) + "/" + std::to_string(study.pourings);
    std::printf("%4zu %10.3g %6d %10.1f %14.3g %7s  %s\n", i, u.c.derived.dt, u.c.derived.gas_every,
                work * u.c.derived.dt / u.c.particles.count, work, of.c_str(), rungs.c_str());
  }
  const sim::Case reference = reference_case(study.bed);
  std::printf("%4s %10.3g %6d %10.1f %14.3g %7s  each pouring's reference bed, settled once\n", "-",
              reference.derived.dt, reference.derived.gas_every, 1.0, reference_bed_work(study),
              "");
  const double longest = units.empty() ? 0.0 : expected_work(units[order.front()], plan) / rate;
  std::printf(
      "total: %zu units x %d pourings + %d reference beds = %.3g particle steps; at %.3g particle "
      "steps/s a unit, %d at a time: %s (the longest unit alone: %s)\n",
      units.size(), study.pourings, study.pourings, planned_particle_steps(study, units), rate,
      study.jobs, planned_duration(study, units, rate).c_str(), duration_text(longest).c_str());
  if (stored_all > 0) {
    for (const bool left : pouring_left) left_work += left ? reference_bed_work(study) : 0.0;
    std::printf(
        "stored: %d of %zu unit x pourings in %s for these settings; --resume runs the rest "
        "(about %s)\n",
        stored_all, units.size() * static_cast<std::size_t>(study.pourings),
        (out_dir / "units").string().c_str(),
        duration_text(left_work / (rate * std::max(1, study.jobs))).c_str());
  }
}

// Every unit x pouring, interleaved (pouring-major, so that each rung's pourings are spread over
// the run), each pouring's gas phases from its reference bed; results[unit][pouring].
// A pouring's reference bed and what its settling measured, as it travels between MPI ranks.
struct SettledBed {
  UnitResult result;
  sim::ParticleTable bed;
};
void to_json(nlohmann::json& j, const SettledBed& s) { j = {{"result", s.result}, {"bed", s.bed}}; }
void from_json(const nlohmann::json& j, SettledBed& s) {
  j.at("result").get_to(s.result);
  j.at("bed").get_to(s.bed);
}

std::vector<std::vector<UnitResult>> run_units(Study& study, const std::vector<Unit>& units,
                                               int per_unit_threads,
                                               const std::filesystem::path& out_dir) {
  const sim::Case& bed = study.bed;
  const PrecisionOptions& options = study.options;
  const sim::Case reference = reference_case(bed);
  const int n_units = static_cast<int>(units.size());
  std::vector<std::vector<UnitResult>> results(n_units, std::vector<UnitResult>(study.pourings));
  // What an earlier run of these settings finished (--resume), and what is left to run.
  std::vector<int> todo;
  std::vector<bool> pouring_needed(study.pourings, false);
  int on_disk = 0;
  for (int i = 0; i < n_units * study.pourings; ++i) {
    const int p = i / n_units, u = i % n_units;
    const std::string hash = unit_hash(units[u], p, bed);
    std::optional<UnitResult> earlier = load_unit(out_dir, u, p, hash);
    on_disk += earlier ? 1 : 0;
    if (earlier && options.resume) {
      results[u][p] = *earlier;
      ++study.resumed;
    } else {
      todo.push_back(i);
      pouring_needed[p] = true;
    }
  }
  // Longest first (ties in the interleaved order): with `jobs` workers the run then ends when the
  // work does, not hours later on one long unit started last.
  std::stable_sort(todo.begin(), todo.end(), [&](int a, int b) {
    return expected_work(units[a % n_units], study.plan) >
           expected_work(units[b % n_units], study.plan);
  });
  if (options.resume)
    std::fprintf(stderr, "precision: %d of %d units from %s, %zu to run\n", study.resumed,
                 n_units * study.pourings, (out_dir / "units").string().c_str(), todo.size());
  else if (on_disk > 0)
    std::fprintf(stderr,
                 "precision: %s holds %d finished units of these settings; running them again "
                 "(--resume reuses them)\n",
                 (out_dir / "units").string().c_str(), on_disk);

  // One reference bed per pouring that still has units to run, settled once; its settled
  // quantities stand for every rung that does not change the DEM.
  std::vector<UnitResult> reference_settled(study.pourings);
  std::vector<std::shared_ptr<sim::ParticleTable>> beds(study.pourings);
  std::vector<int> pourings_to_settle;
  for (int p = 0; p < study.pourings; ++p)
    if (pouring_needed[p]) pourings_to_settle.push_back(p);
  const auto settle = [&](int p) {
    sim::Case c = with_seed(reference, p, bed);
    c.numerics.threads = per_unit_threads;
    measure_settled(c, reference_settled[p], &beds[p]);
  };
  if (cluster::active()) {  // each rank settles a pouring; every rank gets every bed
    cluster::UnitPlan plan;
    plan.count = pourings_to_settle.size();
    plan.label = [&](std::size_t k) {
      return "reference pour, pouring " + std::to_string(pourings_to_settle[k] + 1);
    };
    plan.progress = options.progress;
    const std::vector<SettledBed> settled =
        cluster::run_units<SettledBed>(plan, [&](std::size_t k) {
          const int p = pourings_to_settle[k];
          settle(p);
          return SettledBed{reference_settled[p], *beds[p]};
        });
    for (std::size_t k = 0; k < settled.size(); ++k) {
      const int p = pourings_to_settle[k];
      reference_settled[p] = settled[k].result;
      beds[p] = std::make_shared<sim::ParticleTable>(settled[k].bed);
    }
  } else {
    parallel_for(static_cast<int>(pourings_to_settle.size()), study.jobs,
                 [&](int k) { settle(pourings_to_settle[k]); });
  }

  // Unit todo[k], run here.
  const auto run_unit = [&](int k) {
    const int i = todo[k];
    const int p = i / n_units, u = i % n_units;
    UnitResult out;
    sim::Case c = with_seed(units[u].c, p, bed);
    c.numerics.threads = per_unit_threads;
    try {
      if (units[u].own_bed) {
        measure_settled(c, out);
      } else {
        out.q = reference_settled[p].q;
        out.settled = reference_settled[p].settled;
      }
      measure_gas(c, units[u].rung, study.plan, beds[p], out);
    } catch (const std::exception& e) {
      out.error = e.what();
    }
    return out;
  };
  std::mutex print;
  int done = 0;
  const int total = static_cast<int>(todo.size());
  std::string save_error;  // the first unit file that could not be written
  // Unit todo[k] has finished (here or on another rank): on disk, and a line for the user.
  const auto keep = [&](int k, const UnitResult& out) {
    const int i = todo[k];
    const int p = i / n_units, u = i % n_units;
    std::string saved;
    try {
      // A unit the stop cut short is run again by --resume, not read back as a result.
      if (!is_interruption(out.error)) save_unit(out_dir, u, p, unit_hash(units[u], p, bed), out);
    } catch (const std::exception& e) {
      saved = e.what();
    }
    std::lock_guard<std::mutex> lock(print);
    results[u][p] = out;
    const int n = ++done;
    if (!saved.empty() && save_error.empty()) save_error = saved;
    if (options.progress)
      std::fprintf(stderr, "  [%d/%d] %s %s, pouring %d: %.1f s wall, %.2f wall s per sim s%s%s\n",
                   n, total, units[u].rung.knob.c_str(), units[u].rung.label.c_str(), p + 1,
                   out.cost.gas_wall + out.cost.settle_wall, out.cost.wall_per_sim(),
                   out.error.empty() ? "" : ": ", out.error.c_str());
  };
  if (cluster::active()) {  // todo is longest first already: the plan keeps that order
    cluster::UnitPlan plan;
    plan.count = todo.size();
    plan.label = [&](std::size_t k) {
      const Unit& unit = units[todo[k] % n_units];
      return unit.rung.knob + " " + unit.rung.label + ", pouring " +
             std::to_string(todo[k] / n_units + 1);
    };
    plan.progress = false;  // keep() says it, with the unit's cost
    const std::vector<UnitResult> ran = cluster::run_units<UnitResult>(
        plan, [&](std::size_t k) { return run_unit(static_cast<int>(k)); },
        [&](std::size_t k, const UnitResult& out) { keep(static_cast<int>(k), out); });
    for (std::size_t k = 0; k < ran.size(); ++k)  // every rank holds them all
      results[todo[k] % n_units][todo[k] / n_units] = ran[k];
  } else {
    parallel_for(total, study.jobs, [&](int k) { keep(k, run_unit(k)); });
  }
  // The report still gets written; the user learns which file failed and what to do.
  if (!save_error.empty()) std::fprintf(stderr, "precision: %s\n", save_error.c_str());
  return results;
}

// The pouring-to-pouring standard deviation of a quantity pooled over the study's distinct
// settings (each counted once, with its pourings' n - 1 degrees of freedom); NaN with none.
double pooled_spread(const Study& study, const QuantityDef& q) {
  std::vector<int> seen;
  double sum2 = 0;
  int dof = 0;
  for (const RungResult& r : study.rungs) {
    if (std::find(seen.begin(), seen.end(), r.unit) != seen.end()) continue;
    seen.push_back(r.unit);
    std::vector<double> v;
    for (const UnitResult& u : r.pourings)
      if (std::isfinite(u.q.*q.field)) v.push_back(u.q.*q.field);
    if (v.size() < 2) continue;
    double sd = 0;
    sim::mean_sd(v, &sd);
    sum2 += sd * sd * static_cast<double>(v.size() - 1);
    dof += static_cast<int>(v.size()) - 1;
  }
  return dof > 0 ? std::sqrt(sum2 / dof) : kNaN;
}

// Each rung's pourings, cost and errors against its ladder's truth rung; the front; the
// self-check.
void aggregate(Study& study, const std::vector<std::vector<UnitResult>>& results) {
  for (RungResult& r : study.rungs) {
    r.pourings = results[r.unit];
    std::vector<double> cost, rate, wall;
    r.failed = 0;
    for (const UnitResult& u : r.pourings) {
      if (!u.error.empty()) {  // it stopped: its cost is not that of the setting
        ++r.failed;
        continue;
      }
      cost.push_back(u.cost.wall_per_sim());
      rate.push_back(u.cost.gas_wall > 0 ? u.cost.particle_steps / u.cost.gas_wall : kNaN);
      wall.push_back(u.cost.gas_wall);
    }
    r.cost = median(cost);
    r.particle_steps_per_s = median(rate);
    r.gas_wall = median(wall);
  }
  for (RungResult& r : study.rungs) {
    const RungResult* truth = nullptr;
    for (const RungResult& t : study.rungs)
      if (t.rung.knob == r.rung.knob && t.rung.truth) truth = &t;
    r.score = 0;
    for (const QuantityDef& q : quantities()) {
      r.errors.push_back(truth ? paired_error(r.pourings, truth->pourings, q) : QuantityError{});
      const QuantityError& e = r.errors.back();
      if (std::string(q.key) != "restitution_sd" && std::isfinite(e.error) && e.beyond_spread)
        r.score = std::max(r.score, e.error);
    }
  }
  // The front of cost against the largest error, over the fidelity knobs (not the protocol,
  // not the drag law: a model choice).
  // A rung that blew up in any pouring is not a usable setting: not on the front.
  const auto candidate = [](const RungResult& r) {
    return r.rung.knob != "protocol" && r.rung.knob != "drag" && std::isfinite(r.cost) &&
           r.failed == 0;
  };
  for (RungResult& r : study.rungs) {
    if (!candidate(r)) continue;
    r.pareto = true;
    for (const RungResult& o : study.rungs) {
      if (!candidate(o)) continue;
      const bool better = o.cost <= r.cost && o.score <= r.score;
      const bool strictly = o.cost < r.cost || o.score < r.score;
      if (better && strictly) r.pareto = false;
    }
  }
  study.spread.clear();
  for (const QuantityDef& q : quantities()) study.spread.push_back(pooled_spread(study, q));
  // The study's own check: the skin changes only the order of sums, after which the trajectories
  // diverge as two realisations of the same bed do. A paired difference of n pourings then has a
  // standard deviation of at most sqrt(2/n) sigma, sigma the pouring-to-pouring spread; sigma is
  // pooled over every distinct setting of the study (a spread of 2-3 pourings alone is far too
  // uncertain: it can come out 10x small). A skin rung fails where |delta| > 4 sqrt(2/n) sigma
  // (4 sigma: ~11 quantities x the skin rungs are tested at once). u_mf and the plateau are left
  // out: their break-point fit is bimodal on small beds (the level beside the knee goes to either
  // branch: 1.95 or 2.45 m/s on the 300-particle CI bed, both pourings of one setting often in
  // the same mode), so a pooled spread does not describe them.
  for (const RungResult& r : study.rungs) {
    if (r.rung.knob != "skin" || r.rung.truth) continue;
    for (std::size_t k = 0; k < quantities().size(); ++k) {
      const QuantityError& e = r.errors[k];
      const std::string key = quantities()[k].key;
      if (key == "restitution_mean" || key == "restitution_sd") continue;  // one pair, no list
      if (key == "umf" || key == "plateau") continue;                      // bimodal (above)
      const double sigma = pooled_spread(study, quantities()[k]);
      if (e.n < 2 || !std::isfinite(sigma)) continue;
      const double bound = 4 * std::sqrt(2.0 / e.n) * sigma;
      if (std::fabs(e.delta) > bound) {
        study.self_check = false;
        study.self_check_note += "skin " + r.rung.label + " moved " + key + " by " +
                                 std::to_string(e.delta) + " (bound " + std::to_string(bound) +
                                 " from the pooled spread " + std::to_string(sigma) + "); ";
      }
    }
  }
}

// The pourings of every unit as DIR/results.json holds them (`--report-only`): the same case
// and options give the same rungs in the same order.
std::vector<std::vector<UnitResult>> read_units(const Study& study, const std::vector<Unit>& units,
                                                const nlohmann::json& j,
                                                const std::filesystem::path& file) {
  const auto& rungs = j.at("rungs");
  if (rungs.size() != study.rungs.size())
    throw std::runtime_error(file.string() + ": " + std::to_string(rungs.size()) +
                             " rungs, this case and these knobs give " +
                             std::to_string(study.rungs.size()) + "; give the study's own");
  std::vector<std::vector<UnitResult>> results(units.size());
  for (std::size_t i = 0; i < rungs.size(); ++i) {
    const RungResult& r = study.rungs[i];
    if (rungs[i].at("label").get<std::string>() != r.rung.label)
      throw std::runtime_error(file.string() + ": rung " + std::to_string(i) + " is '" +
                               rungs[i].at("label").get<std::string>() + "', expected '" +
                               r.rung.label + "'");
    std::vector<UnitResult>& out = results[r.unit];
    if (!out.empty()) continue;
    for (const auto& p : rungs[i].at("pourings")) out.push_back(unit_from_json(p));
  }
  return results;
}

}  // namespace

QuantityError paired_error(const std::vector<UnitResult>& rung,
                           const std::vector<UnitResult>& truth, const QuantityDef& q) {
  QuantityError e;
  std::vector<double> x, y, d;
  for (std::size_t p = 0; p < rung.size() && p < truth.size(); ++p) {
    const double a = rung[p].q.*q.field, b = truth[p].q.*q.field;
    if (!std::isfinite(a) || !std::isfinite(b)) continue;
    x.push_back(a), y.push_back(b), d.push_back(a - b);
  }
  e.n = static_cast<int>(d.size());
  if (d.empty()) {
    e.rung_mean = e.truth_mean = e.delta = e.delta_se = e.spread = e.error = kNaN;
    e.delta_ci = e.error_ci = kNaN;
    return e;
  }
  double sd_d = kNaN, sd_y = kNaN;
  e.rung_mean = sim::mean_sd(x, nullptr);
  e.truth_mean = sim::mean_sd(y, &sd_y);
  e.delta = sim::mean_sd(d, &sd_d);
  e.delta_se = sd_d / std::sqrt(static_cast<double>(d.size()));
  e.spread = sd_y;
  const double norm = q.absolute ? 1.0 : std::fabs(e.truth_mean);  // error = |delta| / norm
  e.error = std::fabs(e.delta) / norm;
  // A quantity the pouring does not change (the restitution of a pair) has no spread: any
  // difference is beyond it.
  const double spread = std::isfinite(e.spread) ? e.spread : 0.0;
  e.beyond_spread = std::fabs(e.delta) > spread;
  // Three pourings resolve a mean difference only beyond 4.3 of its standard errors.
  e.delta_ci = sim::student_t_975(e.n - 1) * e.delta_se;
  e.error_ci = e.delta_ci / norm;
  e.resolved = !std::isfinite(e.delta_ci) || std::fabs(e.delta) > e.delta_ci;
  return e;
}

Study run_study(const sim::Case& bed, const PrecisionOptions& options,
                const std::filesystem::path& out_dir) {
  const auto wall0 = Clock::now();
  Study study;
  study.bed = bed;
  study.options = options;
  study.plan = PhasePlan::of(bed, options.quick);
  study.pourings = options.seeds > 0 ? options.seeds : (options.quick ? 2 : 3);
  // In an MPI world a unit per rank at a time, each on its share of its machine's cores.
  study.jobs = cluster::active()  ? cluster::size()
               : options.jobs > 0 ? options.jobs
                                  : detail::cores();
  const std::vector<std::string> knobs = options.knobs.empty() ? knob_names() : options.knobs;
  const std::vector<Unit> units = plan_units(study, knobs);
  const int per_unit_threads =
      std::max(1, detail::per_job_case(bed, cluster::active() ? cluster::ranks_here() : study.jobs)
                      .numerics.threads);
  std::fprintf(stderr,
               "precision: %zu rungs of %zu knobs, %zu distinct settings x %d pourings, %d at a "
               "time\n",
               study.rungs.size(), knobs.size(), units.size(), study.pourings, study.jobs);
  study.plan_rate = options.rate > 0 ? options.rate : kPlanRate;
  const double rate = study.plan_rate;
  study.planned_steps = planned_particle_steps(study, units);
  if (options.plan) {
    print_plan(study, units, rate, out_dir);
    return study;
  }
  if (!options.report_only)
    std::fprintf(stderr,
                 "precision: about %s at %.3g particle steps/s a unit (every unit; --plan lists "
                 "them)\n",
                 planned_duration(study, units, rate).c_str(), rate);
  std::filesystem::create_directories(out_dir);
  if (options.report_only) {  // the earlier run's numbers, command and wall time
    const std::filesystem::path file = out_dir / "results.json";
    std::ifstream in(file);
    if (!in) throw std::runtime_error(file.string() + ": cannot read (run the study first)");
    const nlohmann::json j = nlohmann::json::parse(in);
    study.pourings = j.at("pourings").get<int>();
    study.jobs = j.at("jobs").get<int>();
    study.options.command = j.at("command").get<std::string>();
    aggregate(study, read_units(study, units, j, file));
    study.wall_seconds = j.at("wall_seconds").get<double>();
    study.resumed = j.value("resumed_units", 0);
    study.date = j.value("date", std::string("?"));
    study.build = j.contains("fluidbed") ? j.at("fluidbed") : nlohmann::json();
    study.redrawn = today_utc();
  } else {
    study.date = today_utc();
    study.build = build_json();
    aggregate(study, run_units(study, units, per_unit_threads, out_dir));
    study.wall_seconds = sim::seconds_since(wall0);
  }
  write_study(study, out_dir);
  if (!study.self_check)
    std::fprintf(stderr, "precision: SELF-CHECK FAILED: %s\n", study.self_check_note.c_str());
  std::fprintf(stderr, "precision: %.0f s wall; %s\n", study.wall_seconds,
               (out_dir / "report.md").string().c_str());
  return study;
}

}  // namespace precision
}  // namespace app
