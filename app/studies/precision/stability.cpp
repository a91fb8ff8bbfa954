// The stability map: measured outcomes of the DEM step (dt x stiffness x restitution), of the
// gas step (gas_every x U) and of a bed the gas holds on the lid (U about the lid limit) on the
// case's settled bed, against the limits `fluidbed check` applies (docs/model.md section 2.6: the
// packed-bed limit; the rotational mode; the gas convection CFL; the lid-held overlap).
#include "app/studies/precision/stability.h"

#include "sim/diagnostics.h"
#include "sim/initial_state.h"
#include "sim/run_start.h"
#include "sim/state.h"
#include "sim/step.h"

#include "app/run/output_files.h"
#include "app/run/version.h"
#include "app/studies/precision/ladders.h"
#include "app/studies/precision/measure.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace app {
namespace {

enum class Outcome { ok, blow_up, energy_gain, rotation_lost };

const char* name_of(Outcome o) {
  switch (o) {
    case Outcome::ok:
      return "ok";
    case Outcome::blow_up:
      return "blows up";
    case Outcome::energy_gain:
      return "gains energy";
    case Outcome::rotation_lost:
      return "spins";
  }
  return "?";
}

// What `fluidbed check` says of a case: refused (with the first problem), warned, or accepted;
// impact: it warns that a plug can strike the lid hard enough to blow the run up (a failure it
// names, as a refusal does).
struct Verdict {
  bool refused = false, warned = false, impact = false;
  std::string problem;
};

Verdict check_of(const sim::Case& c) {
  Verdict v;
  try {
    const sim::Case loaded = sim::load_case_string(sim::to_toml(c));
    v.warned = !loaded.warnings.empty();
    v.impact = sim::plug_can_strike_lid(loaded.derived);
  } catch (const sim::CaseError& e) {
    v.refused = true;
    v.problem = e.what();
    const auto eol = v.problem.find('\n', v.problem.find('\n') + 1);
    v.problem = v.problem.substr(0, eol);
  }
  return v;
}

struct Point {
  std::string map;  // "dem", "gas" or "lid"
  double dt = 0, dt_over_limit = 0, stiffness = 0, restitution = 0, omega_rot_dt = 0;
  int gas_every = 0;
  double velocity = 0, cfl = 0;
  double lid_overlap = 0;  // check's estimate for a bed held on the lid, d
  double max_overlap = 0;  // the largest overlap the run reached (sampled every 0.01 s), d
  Outcome outcome = Outcome::ok;
  double energy_per_particle = 0;  // (translational + rotational) / N at the end, J
  double rotational_ratio = 0;     // rotational / translational at the end
  std::string blow_up;
  Verdict verdict;
};

// The bed settled at the reference, as the study settles each pouring's.
std::shared_ptr<sim::ParticleTable> settled_bed(const sim::Case& bed) {
  precision::UnitResult settled;
  std::shared_ptr<sim::ParticleTable> table;
  precision::measure_settled(precision::reference_case(bed), settled, &table);
  return table;
}

// Runs the bed `seconds` at the point's settings; the outcome from the end state. Energy gain:
// more kinetic energy per particle than lifting it by one diameter (m g d): a packed bed under
// still air or a bubbling bed holds far less (measured ~1e-7 J against m g d = 3.6e-6 J).
void run_point(const sim::Case& c, const std::shared_ptr<const sim::ParticleTable>& bed,
               double seconds, Point& pt) {
  sim::RunStartOptions start;
  start.initial = bed;
  start.settle = false;
  start.gas = pt.map == "dem" ? sim::GasStart::off : sim::GasStart::always;
  sim::State s;
  try {
    sim::start_run(s, c, start);
    const auto n = static_cast<std::int64_t>(std::ceil(seconds / s.dt));
    const auto sample = std::max<std::int64_t>(1, static_cast<std::int64_t>(0.01 / s.dt));
    for (std::int64_t k = 0; k < n; ++k) {
      sim::step(s);
      if (k % sample == 0)
        pt.max_overlap = std::max(pt.max_overlap, sim::compute_diagnostics(s).max_overlap);
    }
  } catch (const sim::BlowUpError& e) {
    pt.outcome = Outcome::blow_up;
    pt.blow_up = e.what();
    return;
  }
  const sim::Diagnostics d = sim::compute_diagnostics(s);
  pt.max_overlap = std::max(pt.max_overlap, d.max_overlap);
  const double count = static_cast<double>(std::max<std::size_t>(1, s.particles.size()));
  pt.energy_per_particle = (d.kinetic_energy + d.rotational_energy) / count;
  pt.rotational_ratio = d.kinetic_energy > 0 ? d.rotational_energy / d.kinetic_energy : 0;
  const double mgd = c.derived.particle_mass * sim::kGravity * c.particles.diameter;
  if (!std::isfinite(pt.energy_per_particle)) {
    pt.outcome = Outcome::blow_up;
  } else if (pt.map == "dem" && pt.energy_per_particle > mgd) {
    pt.outcome = Outcome::energy_gain;
  } else if (pt.map == "dem" && pt.rotational_ratio > 3) {
    pt.outcome = Outcome::rotation_lost;
  }
}

std::string fmt(const char* f, double v) {
  char text[48];
  std::snprintf(text, sizeof text, f, v);
  return text;
}

const char* verdict_name(const Verdict& v) {
  return v.refused ? "refuses" : v.impact ? "warns of the impact" : v.warned ? "warns" : "accepts";
}

// A failing point check neither refuses nor warns of.
bool missed(const Point& p) {
  const bool failed = p.outcome == Outcome::blow_up || p.outcome == Outcome::energy_gain;
  return failed && !p.verdict.refused && !p.verdict.impact;
}

// stability.json and stability.md, and the summary line on stderr.
void write_map(const sim::Case& bed, const std::vector<Point>& points, double seconds,
               double lid_seconds, const std::filesystem::path& out_dir) {
  // Agreement: every point that fails (blows up or gains energy) must be refused by check, or
  // warned of as a plug striking the lid.
  int unnamed = 0, over_refused = 0, failing = 0;
  for (const Point& p : points) {
    const bool failed = p.outcome == Outcome::blow_up || p.outcome == Outcome::energy_gain;
    failing += failed ? 1 : 0;
    if (missed(p)) ++unnamed;
    if (!failed && p.verdict.refused) ++over_refused;
  }
  nlohmann::json j = nlohmann::json::array();
  std::ostringstream md;
  md << "# Stability map\n\n`fluidbed stability` on " << bed.source << " (" << bed.particles.count
     << " particles, settled at t_c/20, each point run " << seconds
     << " s from that bed). Outcomes: blows up (the run's own checks: overlap, non-finite state), "
        "gains energy (more kinetic energy per particle than m g d), spins (rotational energy > 3x "
        "translational), ok. `check`: what `fluidbed check` says of the same settings.\n\n"
     << "Every failing point refused by `check`, or warned of as a plug striking the lid: "
     << (unnamed == 0 ? "yes" : "**NO**") << " (" << unnamed << " accepted but failed; "
     << over_refused
     << " refused although they ran, the limit's margin).\n\n## DEM: dt x stiffness x "
        "restitution\n\n"
     << (bed.contact.model == sim::ContactModel::hertz
             ? "Hertz-Mindlin: contact.youngs_modulus stepped by the factors of the linear "
               "law's stiffness; k_n is the stiffness the limit uses, the peak tangent stiffness "
               "S_n of a head-on impact at contact.reference_speed (docs/model.md section "
               "2.7).\n\n"
             : "")
     << "| k_n, N/m | e | dt, s | dt / limit | omega_rot dt | outcome | E/N, J | "
        "rot/trans | check |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const Point& p : points) {
    const char* verdict = verdict_name(p.verdict);
    j.push_back({{"map", p.map},
                 {"dt", p.dt},
                 {"dt_over_limit", p.dt_over_limit},
                 {"stiffness", p.stiffness},
                 {"restitution", p.restitution},
                 {"omega_rot_dt", p.omega_rot_dt},
                 {"gas_every", p.gas_every},
                 {"velocity", p.velocity},
                 {"cfl", p.cfl},
                 {"lid_overlap", p.lid_overlap},
                 {"max_overlap", p.max_overlap},
                 {"outcome", name_of(p.outcome)},
                 {"energy_per_particle", p.energy_per_particle},
                 {"rotational_ratio", p.rotational_ratio},
                 {"check", verdict},
                 {"check_problem", p.verdict.problem}});
    if (p.map != "dem") continue;
    md << "| " << p.stiffness << " | " << p.restitution << " | " << fmt("%.3g", p.dt) << " | "
       << fmt("%.2f", p.dt_over_limit) << " | " << fmt("%.2f", p.omega_rot_dt) << " | "
       << name_of(p.outcome) << " | " << fmt("%.2g", p.energy_per_particle) << " | "
       << fmt("%.2f", p.rotational_ratio) << " | " << verdict << " |\n";
  }
  md << "\n## Gas: gas_every x U at the paper's dt\n\n| gas_every | U, m/s | CFL | outcome | check "
        "|\n|---|---|---|---|---|\n";
  for (const Point& p : points)
    if (p.map == "gas")
      md << "| " << p.gas_every << " | " << p.velocity << " | " << fmt("%.2f", p.cfl) << " | "
         << name_of(p.outcome) << " | " << (p.verdict.refused ? "refuses" : "accepts") << " |\n";
  md << "\n## Gas: a bed held on the lid, U about check's limit, at the case's dt\n\nEach run "
     << "starts the gas at U on the settled bed and runs " << lid_seconds
     << " s. Estimate: check's overlap at the lid (Ergun's drag through the settled bed less its "
        "weight, on the top layer's springs; refused above "
     << sim::kLidOverlapLimit
     << " d). Largest overlap: what the run reached (its blow-up limit is 0.5 d).\n\n| U, m/s "
        "| estimate, d | outcome | largest overlap, d | check |\n|---|---|---|---|---|\n";
  for (const Point& p : points)
    if (p.map == "lid")
      md << "| " << fmt("%.3g", p.velocity) << " | " << fmt("%.3f", p.lid_overlap) << " | "
         << name_of(p.outcome) << " | "
         << (p.outcome == Outcome::blow_up ? std::string(">= 0.5") : fmt("%.3f", p.max_overlap))
         << " | " << verdict_name(p.verdict) << " |\n";
  write_file_atomic(out_dir / "stability.json", nlohmann::json({{"fluidbed", build_json()},
                                                                {"points", j},
                                                                {"missed", unnamed},
                                                                {"over_refused", over_refused}})
                                                        .dump(2) +
                                                    "\n");
  write_file_atomic(out_dir / "stability.md", md.str());
  std::fprintf(stderr,
               "stability: %zu points, %d fail (blow up or gain energy), %d of them accepted by "
               "check without a word; %d refused that ran; %s\n",
               points.size(), failing, unnamed, over_refused, (out_dir / "stability.md").c_str());
}

// The point's verdict and outcome at case c (derived), printed when asked.
Point measured(const sim::Case& c, Point pt, const std::shared_ptr<const sim::ParticleTable>& bed,
               double seconds, bool progress) {
  pt.dt = c.derived.dt;
  pt.omega_rot_dt = c.derived.rotational_omega_dt;
  pt.cfl = c.derived.gas_cfl;
  pt.verdict = check_of(c);
  run_point(c, bed, seconds, pt);
  if (progress)
    std::fprintf(
        stderr, "  %s k %g e %g dt %.3g (%.2fx limit) gas every %d U %g (CFL %.2f): %s, check %s\n",
        pt.map.c_str(), pt.stiffness, pt.restitution, pt.dt, pt.dt_over_limit, pt.gas_every,
        pt.velocity, pt.cfl, name_of(pt.outcome), verdict_name(pt.verdict));
  return pt;
}

// DEM: dt as multiples of the packed-bed limit `check` applies, per stiffness and restitution. A
// Hertz-Mindlin bed steps its Young's modulus by the same factors and records the stiffness the
// limit uses (Derived::k_n, the peak tangent stiffness of the reference impact; for the linear
// law k_n itself).
void dem_points(const sim::Case& bed, const StabilityOptions& options,
                const std::shared_ptr<const sim::ParticleTable>& table, double seconds,
                std::vector<Point>& points) {
  const bool hertz = bed.contact.model == sim::ContactModel::hertz;
  const double k0 = hertz ? bed.contact.youngs_modulus : bed.contact.stiffness;
  const std::vector<double> factors =
      options.quick ? std::vector<double>{0.5, 0.95, 1.3, 2.0}
                    : std::vector<double>{0.25, 0.5, 0.8, 0.95, 1.05, 1.2, 1.5, 2.0, 3.0};
  const std::vector<double> stiffness =
      options.quick ? std::vector<double>{k0} : std::vector<double>{k0 / 4, k0, k0 * 4};
  const std::vector<double> restitution =
      options.quick ? std::vector<double>{0.9} : std::vector<double>{0.5, 0.9, 1.0};
  for (double k : stiffness)
    for (double e : restitution)
      for (double f : factors) {
        sim::Case c = precision::reference_case(bed);
        c.gas.model = sim::GasModel::none;
        c.inlet.velocity = 0;
        (hertz ? c.contact.youngs_modulus : c.contact.stiffness) = k;
        c.contact.restitution = e;
        sim::derive(c);
        c.time.fidelity = sim::Fidelity::custom;
        c.time.dt = f * c.derived.stability_limit;
        sim::derive(c);
        Point pt;
        pt.map = "dem";
        pt.dt_over_limit = f;
        pt.stiffness = c.derived.k_n;
        pt.restitution = e;
        points.push_back(measured(c, pt, table, seconds, options.progress));
      }
}

// Gas: gas_every x U at the paper's dt (the CFL grows with both).
void gas_points(const sim::Case& bed, const StabilityOptions& options,
                const std::shared_ptr<const sim::ParticleTable>& table, double seconds,
                std::vector<Point>& points) {
  const std::vector<int> every =
      options.quick ? std::vector<int>{1, 8} : std::vector<int>{1, 2, 4, 8, 16};
  const std::vector<double> velocity =
      options.quick ? std::vector<double>{4, 16} : std::vector<double>{2, 4, 8, 16, 32};
  for (int n : every)
    for (double u : velocity) {
      sim::Case c = precision::reference_case(bed);
      c.time.fidelity = sim::Fidelity::paper;
      c.time.gas_every = n;
      c.inlet.velocity = u;
      sim::derive(c);
      Point pt;
      pt.map = "gas";
      pt.gas_every = n;
      pt.velocity = u;
      pt.stiffness = c.derived.k_n;
      pt.restitution = c.contact.restitution;
      points.push_back(measured(c, pt, table, seconds, options.progress));
    }
}

// A bed held on the lid: U at factors of check's lid limit, at the case's own step (the plug
// needs a second or more to rise to the lid and be pressed on it).
void lid_points(const sim::Case& bed, const StabilityOptions& options,
                const std::shared_ptr<const sim::ParticleTable>& table, double seconds,
                std::vector<Point>& points) {
  const std::vector<double> factors =
      options.quick ? std::vector<double>{0.8, 1.3} : std::vector<double>{0.6, 0.8, 0.95, 1.1, 1.3};
  sim::Case own = precision::reference_case(bed);
  own.time = bed.time;
  sim::derive(own);
  const double limit = own.derived.lid_velocity_limit;
  if (!(limit > 0)) return;
  for (double f : factors) {
    sim::Case c = own;
    c.inlet.velocity = f * limit;
    sim::derive(c);
    Point pt;
    pt.map = "lid";
    pt.velocity = c.inlet.velocity;
    pt.gas_every = c.derived.gas_every;
    pt.stiffness = c.derived.k_n;
    pt.restitution = c.contact.restitution;
    pt.lid_overlap = c.derived.lid_overlap;
    points.push_back(measured(c, pt, table, seconds, options.progress));
  }
}

}  // namespace

int stability_map(const sim::Case& bed, const StabilityOptions& options,
                  const std::filesystem::path& out_dir) {
  std::filesystem::create_directories(out_dir);
  const std::shared_ptr<const sim::ParticleTable> table = settled_bed(bed);
  const double seconds = options.quick ? 0.05 : 0.15;
  std::vector<Point> points;
  dem_points(bed, options, table, seconds, points);
  gas_points(bed, options, table, seconds, points);
  const double lid_seconds = options.quick ? 0.1 : 2.5;
  lid_points(bed, options, table, lid_seconds, points);
  write_map(bed, points, seconds, lid_seconds, out_dir);
  const auto count = std::count_if(points.begin(), points.end(), missed);
  return count == 0 ? 0 : 3;
}

}  // namespace app
