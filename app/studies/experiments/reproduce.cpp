// `fluidbed reproduce`: every experiment on one bed, one results.json and one report.md set
// beside the paper's numbers (reference.toml beside the case).
#include "sim/analysis.h"

#include "app/studies/experiments.h"
#include "app/studies/experiments/internal.h"
#include "app/studies/experiments/jobs.h"
#include "app/studies/experiments/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace app {

using namespace detail;

namespace {

// Everything the summary at the top of the report compares with the paper.
struct Reproduced {
  const sim::Case& bed;
  const ExperimentOptions& options;
  const PaperReference& reference;
  const FluidizedRun& run;
  const std::vector<UmfPourings>& pourings;  // per angle, every pouring's sweep
  const std::vector<FluidizedAngle>& fluid;
  const std::vector<FractionResult>& fractions;
  const MixingReport& mixing_report;
  double umf0 = 0;  // the fraction's threshold, m/s
  std::string source;
  double wall = 0, umf_wall = 0, fluid_wall = 0;  // s
  // The index of `angle` among the options' angles, -1 when it was not run.
  int at(double angle) const {
    for (std::size_t i = 0; i < options.angles.size(); ++i)
      if (std::abs(options.angles[i] - angle) < 1e-9) return static_cast<int>(i);
    return -1;
  }
};

// The heading, the bed, the wall times and the table of FluidBed against the paper per angle.
void summary_table(std::ostringstream& top, const Reproduced& x) {
  const sim::Case& bed = x.bed;
  const ExperimentOptions& options = x.options;
  const PaperReference& reference = x.reference;
  const std::vector<FluidizedAngle>& fluid = x.fluid;
  const std::vector<FractionResult>& fractions = x.fractions;
  const std::vector<MixingSummary>& mixing = x.mixing_report.angles;
  const double wall = x.wall, umf_wall = x.umf_wall, fluid_wall = x.fluid_wall;
  const FluidizedRun& run = x.run;
  top << "# FluidBed against Chaikittisilp et al. (2006)\n\n";
  describe_bed(top, bed, options.quick);
  top << "Made by `fluidbed reproduce`" << (options.quick ? " --quick" : "") << " in "
      << fixed(wall, 0) << " s of wall time (u_mf sweeps " << fixed(umf_wall, 0) << " s, runs at "
      << run.velocity << " m/s " << fixed(fluid_wall, 0) << " s; " << how_run(options) << ").\n\n"
      << "| angle | u_mf FluidBed, m/s (" << x.pourings.front().pourings.size() << " pouring"
      << (x.pourings.front().pourings.size() > 1 ? "s" : "")
      << ") | weight | onset | paper | Ergun (eps_mf) | held levels | DM plateau +- "
         "spread | Lacey | fluidized fraction | upper / lower voidage |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < options.angles.size(); ++i)
    top << "| " << options.angles[i] << " | " << fixed(x.pourings[i].fit.mean, 2) << " +- "
        << fixed(x.pourings[i].total, 2) << " | " << fixed(x.pourings[i].weight.mean, 2) << " | "
        << fixed(x.pourings[i].onset.mean, 2) << " | "
        << fixed(reference.umf_at(options.angles[i]), 1) << " | "
        << fixed(x.pourings[i].pourings.front().ergun_g, 2) << " | "
        << x.pourings[i].held_lid + x.pourings[i].held_walls << " of " << x.pourings[i].levels
        << " | " << fixed(mixing[i].dm_plateau, 3) << " +- " << fixed(mixing[i].dm_spread, 3)
        << " | " << fixed(mixing[i].lacey_plateau, 3) << " | " << fixed(fractions[i].fraction, 3)
        << " | " << fixed(fluid[i].side.ratio, 3) << " |\n";
  top << "\nu_mf: the break fit's mean over the pourings +- the full error bar (pouring spread, "
         "read-out spread, hold protocol, fit statistics and dt bias in quadrature; the table "
         "under Fig. 2 gives each term); *weight* and *onset*: the other two read-outs' means.\n";
  if (!reference.found) top << "\n" << no_reference_note(reference) << "\n";
}

// u_mf from 0 to 30 deg against the paper's (reference.toml: umf at 0 and 30 deg).
void umf_claim(std::ostringstream& top, const Reproduced& x, int i0, int i30) {
  const UmfPourings &a0 = x.pourings[i0], &a30 = x.pourings[i30];
  const double u0 = a0.fit.mean, u30 = a30.fit.mean, ours = u30 / u0;
  const double ours_error = ours * std::hypot(a0.total / u0, a30.total / u30);
  top << "- **u_mf falls with the angle.** FluidBed " << fixed(u0, 2) << " +- "
      << fixed(a0.total, 2) << " -> " << fixed(u30, 2) << " +- " << fixed(a30.total, 2)
      << " m/s from 0 to 30 deg (x" << fixed(ours, 2) << " +- " << fixed(ours_error, 2) << ")";
  const double paper0 = x.reference.umf_at(0), paper30 = x.reference.umf_at(30);
  if (!std::isfinite(paper0) || !std::isfinite(paper30)) {
    top << ": " << (ours < 1 ? "the trend agrees" : "the trend does NOT agree")
        << " with the paper's falling u_mf ("
        << (x.reference.found ? std::string("reference.toml gives no u_mf at 0 and 30 deg")
                              : no_reference_phrase(x.reference))
        << ").\n";
    return;
  }
  const double paper_ratio = paper30 / paper0;
  const auto off = [](double ours_u, double paper_u) {
    return fixed(100 * std::abs(ours_u / paper_u - 1), 0) + "% " +
           (ours_u < paper_u ? "below" : "above");
  };
  top << ", the paper " << paper0 << " -> " << paper30 << " m/s (x" << fixed(paper_ratio, 2)
      << "): " << (ours < 1 ? "the trend agrees" : "the trend does NOT agree") << "; the ratio "
      << (std::abs(ours - paper_ratio) <= std::max(ours_error, 0.05) ? "agrees" : "differs")
      << " within its error. At 0 deg the three read-outs are " << off(u0, paper0)
      << " (break fit), " << off(a0.weight.mean, paper0) << " (weight) and "
      << off(a0.onset.mean, paper0) << " (onset) the paper's " << paper0
      << " m/s; Ergun with the bed's own eps_mf (" << fixed(a0.eps_mf.mean, 3) << ") gives "
      << fixed(a0.pourings.front().ergun_g, 2)
      << " m/s. At 30 deg, predicted from the bed chosen at 0 "
      << "deg with nothing changed: " << off(u30, paper30) << " the paper's " << paper30
      << " m/s.\n";
}

// Where the voids rise at 0 and 30 deg.
void bubbles_claim(std::ostringstream& top, const Reproduced& x, int i0, int i30) {
  const std::vector<FluidizedAngle>& fluid = x.fluid;
  const sim::Case& bed = x.bed;
  const double r30 = fluid[i30].side.ratio, r0 = fluid[i0].side.ratio;
  top << "- **Bubbles hug the upper wall at 30 deg, central at 0 deg.** Upper/lower voidage "
      << fixed(r0, 3) << " at 0 deg, " << fixed(r30, 3)
      << " at 30 deg: " << (r30 > 1.05 && std::abs(r0 - 1) < 0.1 ? "agrees" : "does not agree")
      << ". Snapshots "
      << "at 30 deg: " << fluid[i30].bubbles << " bubbles / " << fluid[i30].slugs << " slugs / "
      << fluid[i30].plugs << " plugs; at 0 deg " << fluid[i0].bubbles << " / " << fluid[i0].slugs
      << " / " << fluid[i0].plugs << ". "
      << (fluid[i0].slugs + fluid[i0].plugs > fluid[i0].bubbles &&
                  fluid[i30].slugs + fluid[i30].plugs > fluid[i30].bubbles
              ? "Most snapshots hold slugs or plugs spanning the column, not the paper's "
                "bubbles: in a bed " +
                    fixed(bed.column.depth / bed.particles.diameter, 1) +
                    " diameters deep with one gas cell through the depth a void fills the "
                    "depth and grows across the width (see the pictures)."
              : "Most snapshots hold bubbles narrower than the column, as in the paper.")
      << "\n";
}

// The fluidized fraction from the first to the last angle.
void fraction_claim(std::ostringstream& top, const Reproduced& x) {
  const std::vector<FractionResult>& fractions = x.fractions;
  const double umf0 = x.umf0;
  const std::string& source = x.source;
  const double first = fractions.front().fraction, last = fractions.back().fraction;
  top << "- **The fluidized fraction falls slightly with the angle.** " << fixed(first, 3) << " at "
      << fractions.front().angle_deg << " deg, " << fixed(last, 3) << " at "
      << fractions.back().angle_deg << " deg: "
      << (last >= first ? "does not fall: does not agree"
          : first - last <= 0.15
              ? "falls slightly, agrees"
              : "falls by " + fixed(first - last, 2) +
                    ": the trend agrees, the size does not (the paper: slightly)")
      << " (threshold u_mf " << fixed(umf0, 2) << " m/s, " << source << ").\n";
}

// Which angle mixes best, by DM and by Lacey, against the paper's (reference.toml:
// mixing.best_angle_deg).
void mixing_claim(std::ostringstream& top, const Reproduced& x) {
  const MixingReport& mixing_report = x.mixing_report;
  const std::vector<MixingSummary>& mixing = mixing_report.angles;
  const FluidizedRun& run = x.run;
  const double paper_best = x.reference.best_mixing_angle_deg;
  // How close the plateaus come to a random mixture's DM (1 - 1/sqrt(n) for n per box).
  double lowest = 1e300;
  int rising = 0;
  for (const auto& m : mixing) {
    lowest = std::min(lowest, m.dm_plateau / m.dm_random);
    rising += m.rising ? 1 : 0;
  }
  // The paper ranks by DM (its Eq. 15); the Lacey index is reported beside it, not compared.
  const auto claim = [&](const char* index, const MixingRanking& k, bool papers_metric) {
    std::ostringstream text;
    text << "by " << index << " at " << k.angle_deg << " deg, ahead by " << fixed(k.margin, 3)
         << (std::isfinite(k.spread)
                 ? " against a pouring-to-pouring spread of " + fixed(k.spread, 3)
                 : std::string(" (no pouring-to-pouring spread: one pouring)"))
         << " ("
         << (!papers_metric                              ? "not the paper's ranking metric"
             : !std::isfinite(paper_best)                ? "no paper value to compare"
             : std::abs(k.angle_deg - paper_best) < 1e-9 ? "agrees"
                                                         : "does not agree")
         << (!std::isfinite(k.spread) || k.margin > k.spread ? "" : "; the order is not resolved")
         << ")";
    return text.str();
  };
  if (std::isfinite(paper_best))
    top << "- **Mixing is best at " << paper_best << " deg.** ";
  else
    top << "- **Which angle mixes best.** The paper's: "
        << (x.reference.found ? std::string("reference.toml gives no mixing.best_angle_deg")
                              : no_reference_phrase(x.reference))
        << ". ";
  top << "FluidBed mixes best " << claim("DM", *mixing_report.by_dm, true) << ", and "
      << claim("the Lacey index", *mixing_report.by_lacey, false) << ". "
      << (rising > 0 ? "DM still rises at the end of the run at " + std::to_string(rising) +
                           " of " + std::to_string(mixing.size()) +
                           " angles: the order is that of the mixing over " +
                           fixed(run.total(), 1) + " s, not of final states. "
                     : std::string())
      << (lowest > 0.9 ? "Every plateau is within 10% of the random-mixture level 1 - "
                         "1/sqrt(n) of its boxes: DM saturates there."
                       : "The lowest plateau is " + fixed(100 * lowest, 0) +
                             "% of the random-mixture level 1 - 1/sqrt(n): not every angle "
                             "mixed fully in " +
                             fixed(run.total(), 1) + " s.")
      << "\n";
}

// The summary at the top: FluidBed against the paper, angle by angle, then claim by claim
// (docs/model.md section 5 lists what the paper reports).
std::string summary(const Reproduced& x) {
  std::ostringstream top;
  summary_table(top, x);
  top << "\n## Where FluidBed agrees with the paper, and where not\n\n";
  const int i0 = x.at(0), i10 = x.at(10), i30 = x.at(30);
  if (i0 >= 0 && i30 >= 0) umf_claim(top, x, i0, i30);
  if (i0 >= 0 && i30 >= 0) bubbles_claim(top, x, i0, i30);
  if (x.fractions.size() > 1) fraction_claim(top, x);
  if (x.mixing_report.by_dm && x.mixing_report.by_lacey) mixing_claim(top, x);
  const sim::Case& bed = x.bed;
  if (i10 < 0 && i0 < 0)
    top << "- (Angles 0 and 10 deg were not run: the comparison needs them.)\n";
  top << "\n**Why they differ.** The DEM dt (" << bed.derived.dt
      << " s) resolves a contact with only " << fixed(bed.derived.steps_per_contact, 1)
      << " steps (the realised restitution differs from the set 0.9); the bed is only "
      << fixed(bed.column.depth / bed.particles.diameter, 1)
      << " diameters deep with one gas cell through it, so the walls carry part of the bed and "
         "voids fill the depth; the paper's Table 1 (its exact parameters) and Fig. 8 (its box "
         "layout) are missing from our copy, so the column's height, the gas start, the "
         "tangential stiffness, the wall treatment and the box positions are reconstructed "
         "(docs/model.md section 4; the model study, docs/model_study.md, chooses them from the "
         "paper's 0-degree observations only).\n\n";
  return top.str();
}

}  // namespace

int reproduce(const sim::Case& bed, const ExperimentOptions& options,
              const std::filesystem::path& out_dir) {
  std::filesystem::create_directories(out_dir);
  Report r = make_report(bed, out_dir);  // before the runs: a bad reference.toml fails at once
  const auto wall0 = Clock::now();
  const UmfSweep sweep = umf_sweep(bed, options);
  const FluidizedRun run = fluidized_run(bed, options, mixing_seeds(bed, options));
  std::fprintf(stderr, "reproduce: u_mf sweeps at %zu angle(s), %d pouring(s) each\n",
               options.angles.size(), umf_seeds(bed, options));
  const std::vector<UmfPourings> pourings =
      run_umf_pourings(bed, options, sweep, umf_seeds(bed, options));
  std::vector<UmfAngle> umf;
  for (const UmfPourings& a : pourings) umf.push_back(a.pourings.front());
  const double umf_wall = seconds_since(wall0);
  std::fprintf(stderr, "reproduce: runs at %g m/s, %d pouring(s) per angle\n", run.velocity,
               run.seeds);
  const auto fluid0 = Clock::now();
  const std::vector<FluidizedAngle> fluid = run_all_fluidized(bed, options, run);
  const double fluid_wall = seconds_since(fluid0);

  // The fraction's threshold: the measured u_mf of the vertical bed when swept, else as given.
  auto [umf0, source] = fraction_threshold(bed, options);
  for (const UmfPourings& a : pourings)
    if (std::abs(a.angle_deg) < 1e-9 && options.umf <= 0) {
      umf0 = a.fit.mean;
      source = "measured here at 0 deg";
    }

  umf_section(r, options, sweep, umf);
  umf_pourings_section(r, pourings);
  describe_run(r.md, run);
  bubbles_section(r, bed, fluid);
  std::vector<const FluidizedAngle*> profiled;
  for (const auto& a : fluid)
    if (std::abs(a.angle_deg - 30) < 1e-9) profiled.push_back(&a);
  if (profiled.empty())
    for (const auto& a : fluid) profiled.push_back(&a);
  profiles_report(r, profiled, bed.particles.diameter);
  const auto fractions = fraction_section(r, fluid, umf0, source);
  const MixingReport mixing_report = mixing_section(r, fluid, run);
  r.json["run"] = run_json(run);
  const double wall = seconds_since(wall0);
  r.json["wall_seconds_umf"] = umf_wall;
  r.json["wall_seconds_fluidized"] = fluid_wall;

  const Reproduced x{bed,           options, r.reference, run,  pourings, fluid,     fractions,
                     mixing_report, umf0,    source,      wall, umf_wall, fluid_wall};
  std::ostringstream whole;
  whole << summary(x) << r.md.str();
  std::swap(r.md, whole);
  finish_report(r, bed, options, wall, "reproduce");
  print_umf(umf);
  print_umf_pourings(pourings);
  return 0;
}

}  // namespace app
