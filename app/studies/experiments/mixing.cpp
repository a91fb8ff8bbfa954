// The mixing experiment (paper Fig. 9): DM and the Lacey index against time, several pourings per
// angle, and which angle mixes best against the pouring-to-pouring spread.
#include "sim/analysis.h"

#include "render/chart.h"

#include "app/studies/experiments.h"
#include "app/studies/experiments/internal.h"
#include "app/studies/experiments/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <sstream>
#include <string>
#include <tuple>

namespace app {

using namespace detail;

namespace detail {

namespace {

MixingRanking rank_mixing(const std::vector<MixingSummary>& out, double MixingSummary::*value,
                          double MixingSummary::*sd, int seeds) {
  std::vector<std::size_t> order(out.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return out[a].*value > out[b].*value; });
  const MixingSummary &best = out[order[0]], &next = out[order[1]];
  MixingRanking k;
  k.angle_deg = best.angle_deg;
  k.next_angle_deg = next.angle_deg;
  k.best = best.*value;
  k.next = next.*value;
  k.margin = k.best - k.next;
  k.spread = seeds < 2 ? std::nan("")
                       : std::hypot(std::isfinite(best.*sd) ? best.*sd : 0.0,
                                    std::isfinite(next.*sd) ? next.*sd : 0.0);
  return k;
}

// One angle's plateaus, spreads and rise over its pourings.
MixingSummary summarise(const FluidizedAngle& a) {
  MixingSummary m;
  m.angle_deg = a.angle_deg;
  m.seeds = static_cast<int>(a.mixing.size());
  std::vector<double> dm_p, lacey_p, random, per_cell;
  for (const auto& s : a.mixing) {
    dm_p.push_back(s.dm_plateau);
    lacey_p.push_back(s.lacey_plateau);
    random.push_back(sim::mean_of(s.dm_random, s.dm_random.size() / 2, s.dm_random.size()));
    per_cell.push_back(s.lacey_particles_per_cell);
  }
  std::vector<double> rise;
  for (const auto& s : a.mixing) rise.push_back(s.dm_last_quarter - s.dm_third_quarter);
  m.dm_rise = sim::mean_sd(rise, nullptr);
  m.dm_plateau = sim::mean_sd(dm_p, &m.dm_spread);
  m.rising = m.dm_rise > (std::isfinite(m.dm_spread) ? std::max(m.dm_spread, 0.02) : 0.05);
  m.lacey_plateau = sim::mean_sd(lacey_p, &m.lacey_spread);
  m.dm_random = sim::mean_sd(random, nullptr);
  m.lacey_particles_per_cell = sim::mean_sd(per_cell, nullptr);
  // n of a random mixture's 1 - DM ~ 1/sqrt(n): the particles per box.
  m.particles_per_box = std::isfinite(m.dm_random) && m.dm_random < 1
                            ? 1.0 / ((1 - m.dm_random) * (1 - m.dm_random))
                            : std::nan("");
  return m;
}

// results.json "mixing": one angle's summary and its pourings.
nlohmann::json summary_json(const FluidizedAngle& a, const MixingSummary& m) {
  nlohmann::json per_seed = nlohmann::json::array();
  for (const auto& s : a.mixing)
    per_seed.push_back({{"seed", s.seed},
                        {"settled_height", s.settled_height},
                        {"dm_plateau", finite_or_null(s.dm_plateau)},
                        {"lacey_plateau", finite_or_null(s.lacey_plateau)},
                        {"dm_third_quarter", finite_or_null(s.dm_third_quarter)},
                        {"dm_last_quarter", finite_or_null(s.dm_last_quarter)}});
  return {{"angle_deg", a.angle_deg},
          {"dm_plateau", finite_or_null(m.dm_plateau)},
          {"dm_spread", finite_or_null(m.dm_spread)},
          {"dm_random_mixture", finite_or_null(m.dm_random)},
          {"lacey_plateau", finite_or_null(m.lacey_plateau)},
          {"lacey_spread", finite_or_null(m.lacey_spread)},
          {"lacey_particles_per_cell", finite_or_null(m.lacey_particles_per_cell)},
          {"dm_rise_last_quarter", finite_or_null(m.dm_rise)},
          {"still_rising", m.rising},
          {"seeds", m.seeds},
          {"per_seed", per_seed}};
}

// One angle's DM and Lacey curves (mean and sd over the pourings at each sample time) on the two
// charts; its results.json "mixing_series" entry.
nlohmann::json add_series(const FluidizedAngle& a, int colour, render::Chart& dm_chart,
                          render::Chart& lacey_chart) {
  // Mean and spread over the seeds at each sample time (the runs share their sample times).
  std::size_t n = a.mixing.front().t.size();
  for (const auto& s : a.mixing) n = std::min(n, s.t.size());
  render::Series dm_s, lacey_s;
  dm_s.label = lacey_s.label = angle_name(a.angle_deg);
  dm_s.colour = lacey_s.colour = curve_colour(colour);
  dm_s.points = lacey_s.points = false;
  nlohmann::json t_j, dm_j, dm_sd_j, lacey_j, lacey_sd_j;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> d, l;
    for (const auto& s : a.mixing) {
      if (std::isfinite(s.dm[i])) d.push_back(s.dm[i]);
      if (std::isfinite(s.lacey[i])) l.push_back(s.lacey[i]);
    }
    double d_sd = 0, l_sd = 0;
    const double d_m = sim::mean_sd(d, &d_sd), l_m = sim::mean_sd(l, &l_sd);
    const double t = a.mixing.front().t[i];
    t_j.push_back(t);
    dm_j.push_back(finite_or_null(d_m));
    dm_sd_j.push_back(finite_or_null(d_sd));
    lacey_j.push_back(finite_or_null(l_m));
    lacey_sd_j.push_back(finite_or_null(l_sd));
    if (std::isfinite(d_m)) {
      dm_s.x.push_back(t);
      dm_s.y.push_back(d_m);
      dm_s.y_error.push_back(std::isfinite(d_sd) ? d_sd : 0.0);
    }
    if (std::isfinite(l_m)) {
      lacey_s.x.push_back(t);
      lacey_s.y.push_back(l_m);
      lacey_s.y_error.push_back(std::isfinite(l_sd) ? l_sd : 0.0);
    }
  }
  dm_chart.series.push_back(dm_s);
  lacey_chart.series.push_back(lacey_s);
  return {{"angle_deg", a.angle_deg}, {"t", t_j},         {"dm", dm_j},
          {"dm_sd", dm_sd_j},         {"lacey", lacey_j}, {"lacey_sd", lacey_sd_j}};
}

// The paper's best-mixed angle, as the report quotes it.
std::string paper_best(const PaperReference& reference) {
  if (!std::isfinite(reference.best_mixing_angle_deg))
    return reference.found
               ? "reference.toml gives no best-mixed angle (mixing.best_angle_deg)."
               : "The paper's best-mixed angle: " + no_reference_phrase(reference) + ".";
  std::ostringstream text;
  text << "The paper: highest at " << reference.best_mixing_angle_deg << " deg.";
  return text.str();
}

// report.md's mixing section (and the rankings, also into results.json).
void mixing_markdown(Report& r, const std::vector<FluidizedAngle>& results, const FluidizedRun& run,
                     MixingReport& report) {
  const std::vector<MixingSummary>& out = report.angles;
  std::ostringstream& md = r.md;
  const int seeds = std::max(1, run.seeds);
  md << "## Mixing (paper Fig. 9)\n\n"
     << "Two tracer groups (the lower and upper halves of the settled bed along gravity, "
        "`particles.tracer = \"lower_upper\"`; the paper's Fig. 8 is missing from our copy). "
        "Sampling boxes A-D, one in each quadrant of the settled bed: Y 0.1-0.4 and 0.6-0.9 of "
        "W, Z 0.1-0.4 and 0.6-0.9 of the settled height (so DM = 0 when the gas goes on). DM is "
        "paper Eq. 15 over the four boxes; a random mixture scores 1 - 1/sqrt(n), not 1 "
        "(docs/model.md), "
        "so the table gives that level too. The Lacey index is taken over "
     << kLaceyCellsY << " x " << kLaceyCellsZ
     << " cells of the column (n per occupied cell in the table). Curves: the mean over " << seeds
     << " pouring" << (seeds > 1 ? "s" : "")
     << ", bars +-1 standard deviation between them. Plateau: the mean over the second half of "
        "the run ("
     << fixed(0.5 * run.total(), 2) << "-" << fixed(run.total(), 2)
     << " s), spread: its standard deviation between the pourings.\n\n"
     << "![DM against time](dm_vs_t.png)\n![Lacey against time](lacey_vs_t.png)\n\n"
     << "| angle | DM plateau | spread (sd, " << seeds
     << " seeds) | rise, 3rd to 4th quarter | random-mixture DM | Lacey plateau | spread | "
        "particles per Lacey cell |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& m : out)
    md << "| " << m.angle_deg << " | " << fixed(m.dm_plateau, 3) << " | " << fixed(m.dm_spread, 3)
       << " | " << fixed(m.dm_rise, 3) << (m.rising ? " (still rising)" : "") << " | "
       << fixed(m.dm_random, 3) << " | " << fixed(m.lacey_plateau, 3) << " | "
       << fixed(m.lacey_spread, 3) << " | " << fixed(m.lacey_particles_per_cell, 0) << " |\n";
  if (std::any_of(out.begin(), out.end(), [](const MixingSummary& m) { return m.rising; }))
    md << "\n**Not a plateau everywhere.** Where DM still rises from the third to the fourth "
          "quarter of the run by more than the spread, the \"plateau\" is the mean of a rising "
          "curve: the run was shorter than the mixing time there (`experiment.duration` sets "
          "it).\n";
  md << "\nConvergence (DM, third against fourth quarter of each run):\n\n"
        "| angle | seed | third quarter | fourth quarter |\n|---|---|---|---|\n";
  for (const FluidizedAngle& a : results)
    for (const auto& s : a.mixing)
      md << "| " << a.angle_deg << " | " << s.seed << " | " << fixed(s.dm_third_quarter, 3) << " | "
         << fixed(s.dm_last_quarter, 3) << " |\n";
  // Which angle mixes best, and is it more than the pouring-to-pouring spread? By DM, then by
  // Lacey.
  if (out.size() > 1) {
    report.by_dm = rank_mixing(out, &MixingSummary::dm_plateau, &MixingSummary::dm_spread, seeds);
    report.by_lacey =
        rank_mixing(out, &MixingSummary::lacey_plateau, &MixingSummary::lacey_spread, seeds);
    for (const auto& [index, key, k] :
         {std::tuple{"DM", "mixing_best_dm", *report.by_dm},
          std::tuple{"Lacey", "mixing_best_lacey", *report.by_lacey}}) {
      md << "\nBest mixed by " << index << ": " << k.angle_deg << " deg (" << fixed(k.best, 3)
         << "), then " << k.next_angle_deg << " deg (" << fixed(k.next, 3) << "): a difference of "
         << fixed(k.margin, 3) << " against a combined pouring-to-pouring spread of "
         << fixed(k.spread, 3) << " ("
         << (!std::isfinite(k.spread)  ? "one pouring per angle: no spread to compare with"
             : k.margin > 2 * k.spread ? "larger than twice the spread"
             : k.margin > k.spread     ? "larger than the spread, less than twice it"
                                       : "within the spread: not resolved")
         << "). " << paper_best(r.reference) << "\n";
      r.json[key] = {{"angle_deg", k.angle_deg},
                     {"margin", k.margin},
                     {"margin_spread", finite_or_null(k.spread)}};
    }
  }
  md << "\n";
}

}  // namespace

MixingReport mixing_section(Report& r, const std::vector<FluidizedAngle>& results,
                            const FluidizedRun& run) {
  MixingReport report;
  nlohmann::json mixing = nlohmann::json::array(), series = nlohmann::json::array();
  render::Chart dm_chart, lacey_chart;
  dm_chart.title = "Degree of mixedness (paper Eq. 15), boxes A-D";
  lacey_chart.title = "Lacey index over the column";
  dm_chart.x_label = lacey_chart.x_label = "time since the gas went on, s";
  dm_chart.y_label = "DM";
  lacey_chart.y_label = "Lacey index";
  dm_chart.x_from_zero = dm_chart.y_from_zero = true;
  lacey_chart.x_from_zero = lacey_chart.y_from_zero = true;
  int colour = 0;
  for (const FluidizedAngle& a : results) {
    report.angles.push_back(summarise(a));
    mixing.push_back(summary_json(a, report.angles.back()));
    series.push_back(add_series(a, colour++, dm_chart, lacey_chart));
  }
  r.json["mixing"] = mixing;
  r.json["mixing_series"] = series;
  r.figure(dm_chart, "dm_vs_t.png");
  r.figure(lacey_chart, "lacey_vs_t.png");
  mixing_markdown(r, results, run, report);
  return report;
}

}  // namespace detail

int experiment_mixing(const sim::Case& bed, const ExperimentOptions& options,
                      const std::filesystem::path& out_dir) {
  return fluidized_experiment(
      bed, options, out_dir, mixing_seeds(bed, options), "Mixing against inclination", "mixing",
      [](Report& r, const std::vector<FluidizedAngle>& results, const FluidizedRun& run) {
        for (const auto& m : mixing_section(r, results, run).angles)
          std::fprintf(stderr, "  %4.0f deg: DM plateau %.3f +- %.3f (random %.3f), Lacey %.3f\n",
                       m.angle_deg, m.dm_plateau, m.dm_spread, m.dm_random, m.lacey_plateau);
      });
}

}  // namespace app
