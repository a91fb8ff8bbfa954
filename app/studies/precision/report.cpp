// The study's files: results.json (every rung, pouring and quantity), report.md (the presets, the
// ladders, one work-precision figure per quantity, the front, the protocol, the drag law, the gap
// to the paper) and presets.toml (what `fluidbed check` prints about each preset).
#include "app/studies/experiments/report.h"

#include "sim/fidelity.h"

#include "render/chart.h"

#include "app/run/output_files.h"
#include "app/run/version.h"
#include "app/studies/experiments/reference.h"
#include "app/studies/precision/results.h"
#include "app/studies/precision/unit_store.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

namespace app::precision {
namespace {

namespace fs = std::filesystem;
using detail::finite_or_null;
using detail::fixed;

constexpr double kErrorFloor = 1e-5;  // errors below this are drawn at it (log axis)

std::string percent(double error) {
  if (!std::isfinite(error)) return "-";
  char text[32];
  std::snprintf(text, sizeof text, std::fabs(error) < 0.001 ? "%.3f%%" : "%.1f%%", 100 * error);
  return text;
}

// An error as the report writes it: absolute (restitution) to 3 decimals, else a percentage.
std::string error_text(const QuantityDef& q, double error) {
  return q.absolute ? fixed(error, 3) : percent(error);
}

// An error cell: the error (absolute for restitution, else relative) and its 95% half-width; bold
// when the difference exceeds the pouring-to-pouring spread and the pourings resolve it, italic
// when it exceeds the spread but lies within its own 95% interval (not resolved).
std::string error_cell(const QuantityError& e, const QuantityDef& q) {
  if (e.n == 0) return "-";
  const std::string mark = !e.beyond_spread ? "" : e.resolved ? "**" : "*";
  return mark + error_text(q, e.error) + mark +
         (std::isfinite(e.error_ci) ? " +- " + error_text(q, e.error_ci) : "");
}

bool fidelity_knob(const std::string& knob) { return knob != "protocol" && knob != "drag"; }

std::vector<std::string> knobs_in(const Study& s) {
  std::vector<std::string> out;
  for (const RungResult& r : s.rungs)
    if (std::find(out.begin(), out.end(), r.rung.knob) == out.end()) out.push_back(r.rung.knob);
  return out;
}

nlohmann::json results_json(const Study& s) {
  nlohmann::json rungs = nlohmann::json::array();
  for (const RungResult& r : s.rungs) {
    nlohmann::json pourings = nlohmann::json::array();
    for (const UnitResult& u : r.pourings) pourings.push_back(unit_json(u));
    nlohmann::json errors;
    for (std::size_t k = 0; k < quantities().size(); ++k) {
      const QuantityError& e = r.errors[k];
      errors[quantities()[k].key] = {{"n", e.n},
                                     {"mean", finite_or_null(e.rung_mean)},
                                     {"truth_mean", finite_or_null(e.truth_mean)},
                                     {"delta", finite_or_null(e.delta)},
                                     {"delta_se", finite_or_null(e.delta_se)},
                                     {"spread", finite_or_null(e.spread)},
                                     {"error", finite_or_null(e.error)},
                                     {"delta_ci", finite_or_null(e.delta_ci)},
                                     {"error_ci", finite_or_null(e.error_ci)},
                                     {"beyond_spread", e.beyond_spread},
                                     {"resolved", e.resolved}};
    }
    rungs.push_back({{"knob", r.rung.knob},
                     {"label", r.rung.label},
                     {"value", r.rung.value},
                     {"truth", r.rung.truth},
                     {"paper", r.rung.paper},
                     {"unit", r.unit},
                     {"wall_per_sim", finite_or_null(r.cost)},
                     {"particle_steps_per_s", finite_or_null(r.particle_steps_per_s)},
                     {"gas_wall", finite_or_null(r.gas_wall)},
                     {"score", r.score},
                     {"pareto", r.pareto},
                     {"failed_pourings", r.failed},
                     {"errors", errors},
                     {"pourings", pourings}});
  }
  return {{"study", "precision"},
          {"fluidbed", s.build},
          {"date", s.date},
          {"command", s.options.command},
          {"quick", s.options.quick},
          {"case", s.bed.source},
          {"particles", s.bed.particles.count},
          {"angle_deg", s.bed.column.angle_deg},
          {"pourings", s.pourings},
          {"jobs", s.jobs},
          {"units", s.units},
          {"wall_seconds", s.wall_seconds},
          {"resumed_units", s.resumed},
          {"self_check", s.self_check},
          {"self_check_note", s.self_check_note},
          {"phases",
           {{"fixed_velocity", s.plan.fixed_velocity},
            {"fixed_time", s.plan.fixed_time},
            {"bubbling_velocity", s.plan.bubbling_velocity},
            {"warmup", s.plan.warmup},
            {"duration", s.plan.duration},
            {"sample_every", s.plan.sample_every}}},
          {"rungs", rungs}};
}

const RungResult* find(const Study& s, const std::string& knob, const std::string& label) {
  for (const RungResult& r : s.rungs)
    if (r.rung.knob == knob && r.rung.label == label) return &r;
  return nullptr;
}

// One figure per quantity: error against cost, one line per fidelity knob (its truth rung, error
// 0 by definition, left out), the paper's settings marked.
void figures(const Study& s, detail::Report& r) {
  for (std::size_t k = 0; k < quantities().size(); ++k) {
    const QuantityDef& q = quantities()[k];
    render::Chart chart;
    chart.title = std::string("Work-precision: ") + q.name;
    chart.x_label = "cost, wall s per simulated s";
    chart.y_label = q.absolute ? "absolute error" : "relative error";
    chart.x_log = chart.y_log = true;
    render::Series paper;
    paper.label = "paper's setting";
    paper.line = false;
    paper.colour = detail::curve_colour(5);
    int colour = 0;
    for (const std::string& knob : knobs_in(s)) {
      if (!fidelity_knob(knob)) continue;
      render::Series line;
      line.label = knob;
      line.colour = detail::curve_colour(colour++);
      std::vector<std::pair<double, double>> points;
      for (const RungResult& rr : s.rungs) {
        if (rr.rung.knob != knob || rr.rung.truth) continue;
        const double e = rr.errors[k].error;
        if (!std::isfinite(e) || !(rr.cost > 0)) continue;
        points.emplace_back(rr.cost, std::max(e, kErrorFloor));
        if (rr.rung.paper) paper.x.push_back(rr.cost), paper.y.push_back(std::max(e, kErrorFloor));
      }
      std::sort(points.begin(), points.end());
      for (const auto& [x, y] : points) line.x.push_back(x), line.y.push_back(y);
      if (!line.x.empty()) chart.series.push_back(line);
    }
    if (!paper.x.empty()) chart.series.push_back(paper);
    if (chart.series.empty()) continue;
    r.figure(chart, std::string("wp_") + q.key + ".png");
  }
}

// A table with one row per quantity and one column per rung of `knob`: the truth rung's mean +-
// the pouring spread, the others' error +- its 95% half-width (error_cell).
void rung_table(const Study& s, const std::string& knob, std::ostringstream& md) {
  std::vector<const RungResult*> rungs;
  for (const RungResult& r : s.rungs)
    if (r.rung.knob == knob) rungs.push_back(&r);
  const RungResult* paper = find(s, "presets", "paper");
  md << "| |";
  for (const RungResult* r : rungs) {
    const bool named = r->rung.label.find("paper") != std::string::npos;
    md << " " << r->rung.label << (r->rung.paper && !named ? " (paper)" : "") << " |";
  }
  md << "\n|---|";
  for (std::size_t i = 0; i < rungs.size(); ++i) md << "---|";
  md << "\n| dt, gas every |";
  for (const RungResult* r : rungs) {
    const sim::Case c = rung_case(s.bed, r->rung);
    md << " " << fixed(c.derived.dt * 1e6, 1) << " us (t_c/"
       << fixed(c.derived.steps_per_contact, 1) << "), " << c.derived.gas_every << " |";
  }
  bool any_failed = false;
  for (const RungResult* r : rungs) any_failed = any_failed || r->failed > 0;
  if (any_failed) {  // a blow-up is a finding: said before the numbers of the pourings that ran
    md << "\n| **blew up** |";
    for (const RungResult* r : rungs)
      md << " "
         << (r->failed > 0 ? "**" + std::to_string(r->failed) + " of " +
                                 std::to_string(r->pourings.size()) + " pourings**"
                           : std::string("none"))
         << " |";
  }
  md << "\n| wall s per sim s |";
  for (const RungResult* r : rungs) md << " " << fixed(r->cost, 2) << " |";
  if (knob == "presets" && paper) {
    md << "\n| speed-up over paper |";
    for (const RungResult* r : rungs) md << " " << fixed(paper->cost / r->cost, 2) << " |";
  }
  md << "\n| M particle-steps/s |";
  for (const RungResult* r : rungs) md << " " << fixed(r->particle_steps_per_s / 1e6, 2) << " |";
  md << "\n| gas phases, wall s |";
  for (const RungResult* r : rungs) md << " " << fixed(r->gas_wall, 1) << " |";
  for (std::size_t k = 0; k < quantities().size(); ++k) {
    const QuantityDef& q = quantities()[k];
    md << "\n| " << q.name << ", " << q.unit << " |";
    for (const RungResult* r : rungs) {
      const QuantityError& e = r->errors[k];
      const double size = std::fabs(e.truth_mean);
      const int digits = size >= 100 ? 0 : size >= 10 ? 1 : 3;
      if (r->rung.truth)
        md << " " << fixed(e.truth_mean, digits) << " +- " << fixed(e.spread, digits) << " |";
      else
        md << " " << error_cell(e, q) << " |";
    }
  }
  // Each pouring's u_mf: which level of its sweep the break-point fit took.
  md << "\n| u_mf by pouring, m/s |";
  for (const RungResult* r : rungs) {
    std::string cell;
    for (const UnitResult& u : r->pourings)
      cell += (cell.empty() ? "" : ", ") + (std::isfinite(u.q.umf) ? fixed(u.q.umf, 2) : "-");
    md << " " << (cell.empty() ? "-" : cell) << " |";
  }
  md << "\n";
}

// The index of a quantity in quantities().
std::size_t quantity_index(const char* key) {
  for (std::size_t k = 0; k < quantities().size(); ++k)
    if (std::string(quantities()[k].key) == key) return k;
  return 0;
}

// The gap to the paper's u_mf at this angle, split: the numerical part (the paper preset against
// the resolved one), the protocol part (the case's holds against the longest), what remains.
void paper_gap(const Study& s, const Study& ladders, const detail::Report& r,
               std::ostringstream& md) {
  const double paper_umf = r.reference.umf_at(s.bed.column.angle_deg);
  const RungResult* paper = find(s, "presets", "paper");
  const RungResult* resolved = find(s, "presets", "resolved");
  md << "\n## The gap to the paper\n\n";
  if (!std::isfinite(paper_umf) || !paper || !resolved) {
    md << "Needs the presets knob and the paper's u_mf at " << s.bed.column.angle_deg
       << " deg (reference.toml beside the case).\n";
    return;
  }
  const std::size_t k_umf = quantity_index("umf"), k_solid = quantity_index("solid_fraction");
  const QuantityError& e = paper->errors[k_umf];
  const double fb_resolved = e.truth_mean, fb_paper = e.rung_mean;
  md << "The paper gives u_mf = " << fixed(paper_umf, 2) << " m/s at " << s.bed.column.angle_deg
     << " deg (its 20,000-particle bed). FluidBed on this bed at the paper's settings (preset "
        "`paper`): "
     << fixed(fb_paper, 2) << " m/s; resolved: " << fixed(fb_resolved, 2) << " m/s (pouring spread "
     << fixed(e.spread, 2) << " m/s).\n\n"
     << "- **numerical part** (the paper's dt against t_c/20): " << fixed(fb_paper - fb_resolved, 2)
     << " m/s" << (std::isfinite(e.delta_ci) ? " +- " + fixed(e.delta_ci, 2) + " (95%)" : "")
     << (!e.beyond_spread ? ", within the pouring spread"
         : e.resolved     ? ", beyond the pouring spread"
                          : ", beyond the pouring spread but not resolved by these pourings")
     << ";\n";
  // Measured on another bed (the ladder bed), a shift is carried over as a fraction of u_mf.
  const bool elsewhere = &ladders != &s;
  const std::string where = elsewhere ? " on the " + std::to_string(ladders.bed.particles.count) +
                                            "-particle bed, as a fraction of its u_mf"
                                      : "";
  const auto shift = [&](const QuantityError& p) {
    return elsewhere ? p.delta / std::fabs(p.truth_mean) * fb_resolved : p.delta;
  };
  double protocol_shift = 0;
  const RungResult* hold = nullptr;
  for (const RungResult& rr : ladders.rungs)
    if (rr.rung.knob == "protocol" && rr.rung.paper) hold = &rr;
  if (hold && !hold->rung.truth) {
    const QuantityError& p = hold->errors[k_umf];
    protocol_shift = shift(p);
    md << "- **protocol part** (the case's sweep, " << hold->rung.label
       << ", against the longest hold" << where << "): " << fixed(protocol_shift, 2) << " m/s ("
       << percent(p.delta / std::fabs(p.truth_mean)) << ", pouring spread "
       << percent(p.spread / std::fabs(p.truth_mean))
       << "): held levels still settling read high;\n";
  }
  md << "- **what remains** (resolved, with the longest hold, against the paper's value): "
     << fixed(fb_resolved - protocol_shift - paper_umf, 2) << " m/s on this bed of "
     << s.bed.particles.count << " particles, which settles to a solid fraction of "
     << fixed(paper->errors[k_solid].truth_mean, 3)
     << " at t_c/20. Where this is not the paper's bed, the remainder is not the paper's gap: it "
        "mixes the model with a different bed (the paper gives only a bed height of about 40 cm "
        "for its 20,000 particles; docs/model_study.md).";
  const RungResult* gidaspow = find(ladders, "drag", "gidaspow");
  if (gidaspow)
    md << " The drag law moves u_mf by " << fixed(shift(gidaspow->errors[k_umf]), 2)
       << " m/s (Gidaspow's constants against the paper's" << where << ").";
  md << "\n";
}

std::string preset_line(const Study& s, const RungResult& r) {
  std::ostringstream line;
  bool first = true;
  for (std::size_t k = 0; k < quantities().size(); ++k) {
    const QuantityError& e = r.errors[k];
    const QuantityDef& q = quantities()[k];
    if (e.n == 0 || !std::isfinite(e.error) || std::string(q.key) == "restitution_sd") continue;
    line << (first ? "" : ", ") << q.name << " "
         << error_text(q, q.absolute ? e.delta : e.delta / std::fabs(e.truth_mean));
    if (std::isfinite(e.error_ci) && e.error_ci > 0) line << " +- " << error_text(q, e.error_ci);
    const double spread =
        k < s.spread.size() && std::isfinite(s.spread[k]) ? s.spread[k] : e.spread;
    if (std::isfinite(spread) && spread > 0 && !q.absolute)
      line << " (spread " << percent(spread / std::fabs(e.truth_mean)) << ")";
    first = false;
  }
  return line.str();
}

void write_presets_toml(const Study& s, const fs::path& file) {
  // (written whole through a temporary name, as every file of a report)
  const RungResult* paper = find(s, "presets", "paper");
  std::ostringstream t;
  // One [[study]] of docs/precision/presets.toml, which holds one per bed measured.
  t << "# The fidelity presets' measured cost and error (sim/fidelity.cpp) on one bed, written by\n"
    << "# `" << s.options.command << "`; append to docs/precision/presets.toml (in place of\n"
    << "# that bed's earlier [[study]]). Errors against \"resolved\", paired by pouring; spread: "
       "the\n"
    << "# pouring-to-pouring standard deviation pooled over the study's settings.\n"
    << "[[study]]\n"
    << "date = \"" << s.date << "\"\n"
    << "command = \"" << s.options.command << "\"\n"
    << "particles = " << s.bed.particles.count << "\n"
    << "bed = \"" << s.bed.particles.count << " particles, " << s.bed.column.angle_deg << " deg, "
    << s.pourings << " pourings" << (s.options.quick ? ", quick" : "") << "\"\n";
  for (const RungResult& r : s.rungs) {
    if (r.rung.knob != "presets") continue;
    t << "\n[[study.preset]]\nname = \"" << r.rung.label << "\"\n"
      << "wall_per_sim = " << fixed(r.cost, 3) << "\n"
      << "speedup_over_paper = " << (paper ? fixed(paper->cost / r.cost, 3) : "0") << "\n"
      << "errors = \"" << (r.rung.truth ? "the reference" : preset_line(s, r)) << "\"\n";
  }
  write_file_atomic(file, t.str());
}

// A case file's path as the report shows it: relative to the working folder when inside it.
std::string shown_path(const fs::path& file) {
  std::error_code error;
  const fs::path relative = fs::relative(file, error);
  return !error && !relative.empty() && *relative.begin() != ".." ? relative.string()
                                                                  : file.string();
}

// The two beds of a study whose case names an experiment.ladder_bed.
void ladder_bed_note(const Study& s, const Study& l, std::ostringstream& md) {
  md << "**Two beds.** The presets ran on this bed (" << s.bed.particles.count << " particles, "
     << fixed(s.wall_seconds, 0) << " s wall); every other knob's ladder on the bed of `"
     << shown_path(l.bed.source) << "` (" << l.bed.particles.count << " particles, tilted to "
     << s.bed.column.angle_deg << " deg, " << l.pourings << " pourings, " << l.units
     << " distinct settings, " << fixed(l.wall_seconds, 0)
     << " s wall; its own report: [ladders/report.md](ladders/report.md)), the case's "
        "`experiment.ladder_bed`. Together: "
     << fixed(s.wall_seconds + l.wall_seconds, 0)
     << " s wall. A ladder measures what one knob does to the contacts and the gas; its "
        "errors are relative, and the presets on this bed show how they add up here.\n\n";
}

}  // namespace

void write_study(const Study& s, const fs::path& dir, const Study* ladders) {
  detail::Report r = detail::make_report(s.bed, dir);
  figures(s, r);
  // The ladders (and so the skin's self-check): this study's, or those of the ladder bed's study
  // in dir/ladders.
  const Study& l = ladders ? *ladders : s;
  std::ostringstream& md = r.md;
  md << "# Speed against error\n\n"
     << "`" << s.options.command << "` on " << s.date << ": " << s.bed.particles.count
     << " particles at " << s.bed.column.angle_deg << " deg, " << s.pourings << " pourings, "
     << s.units << " distinct settings, " << s.jobs << " at a time; " << fixed(s.wall_seconds, 0)
     << " s wall";
  if (s.resumed > 0)
    md << " (resumed: " << s.resumed << " of " << s.units * s.pourings
       << " unit x pourings came from an earlier run)";
  md << (s.options.quick ? " (**quick**: short ladders and phases)" : "") << ".";
  if (!s.redrawn.empty())
    md << " Report and figures redrawn from its results.json on " << s.redrawn << " by fluidbed "
       << git_commit() << " (`--report-only`).";
  md << "\n\n"
     << "**Method.** Every rung is the reference (fidelity `resolved`: dt = t_c/20, a gas step "
        "every DEM step, the case's cells, stiffness, drag and skin) with one knob changed. Each "
        "pouring's bed is settled once at the reference and every rung's gas phases start from "
        "it: the fixed bed at "
     << s.plan.fixed_velocity << " m/s for " << s.plan.fixed_time << " s, the bubbling bed at "
     << s.plan.bubbling_velocity << " m/s (" << s.plan.warmup << " s warm-up, " << s.plan.duration
     << " s measured), then the u_mf sweep. A rung that changes the DEM also settles its own "
        "pour (same seed) for the settled-bed numbers and the head-on restitution of its step. "
        "Errors are against the ladder's most resolved rung (dt: the smallest; stiffness: the "
        "case's; cells, drag, skin: the case's; contact: the case's law; gas_cells_x: the most "
        "cells through the depth; protocol: the longest hold; presets: `resolved`), "
        "paired by pouring: relative |mean difference| / |reference|, absolute for the "
        "restitution, +- the 95% half-width of that mean, t_0.975(n - 1) x its standard error "
        "over the n paired differences (4.30 standard errors with 3 pourings, 2.78 with 5). "
        "**Bold**: the difference exceeds the reference's pouring-to-pouring standard deviation "
        "and its own 95% interval excludes zero; *italic*: it exceeds the spread but the "
        "pourings do not resolve it (more pourings decide). The front counts both. Cost: wall s "
        "per simulated s of the gas phases, the median over the pourings, all rungs interleaved "
        "in one run.\n\n"
     << "**Self-check** (the neighbour skin changes only the order of sums, so no quantity may "
        "move by more than 4 sqrt(2/n) x its pouring spread pooled over every setting of the "
        "study; u_mf and the plateau, whose break-point fit can flip between two modes, are left "
        "out): "
     << (l.self_check ? "passed." : "**FAILED**: " + l.self_check_note) << "\n\n";
  if (ladders) ladder_bed_note(s, *ladders, md);
  if (find(s, "presets", "paper")) {
    md << "## The presets\n\n";
    rung_table(s, "presets", md);
  }
  md << "\n## Work-precision figures\n\n";
  for (const std::string& f : r.figures) md << "![" << f << "](" << f << ")\n";
  if (ladders) {
    md << "\n## On the " << l.bed.particles.count << "-particle bed: the ladders\n\n"
       << "From [ladders/report.md](ladders/report.md).\n\n";
    for (const QuantityDef& q : quantities()) {
      const std::string f = std::string("ladders/wp_") + q.key + ".png";
      if (fs::exists(dir / f)) md << "![" << f << "](" << f << ")\n";
    }
  }
  md << "\n## The front (cost against the largest error beyond the pouring spread)\n\n"
     << "| knob | rung | wall s per sim s | largest error beyond the spread |\n|---|---|---|---|\n";
  for (const RungResult& rr : l.rungs)
    if (rr.pareto)
      md << "| " << rr.rung.knob << " | " << rr.rung.label << " | " << fixed(rr.cost, 2) << " | "
         << percent(rr.score) << " |\n";
  md << "\n## The ladders\n\nThe truth rung shows its mean +- the pouring spread; the others "
        "their error.\n";
  for (const std::string& knob : knobs_in(l)) {
    if (knob == "presets") continue;
    md << "\n### " << knob << "\n\n";
    if (knob == "protocol")
      md << "The u_mf sweep alone, from the settled bed: a longer hold costs more wall time at "
            "the same rate, so compare the gas phases' wall s.\n\n";
    if (knob == "drag")
      md << "A model choice, not a numerical setting: the model's sensitivity, not an error.\n\n";
    rung_table(l, knob, md);
  }
  paper_gap(s, l, r, md);
  nlohmann::json j = results_json(s);
  if (ladders)
    j["ladder_bed"] = {{"case", ladders->bed.source},
                       {"particles", ladders->bed.particles.count},
                       {"wall_seconds", ladders->wall_seconds},
                       {"results", "ladders/results.json"}};
  write_file_atomic(dir / "results.json", j.dump(2) + "\n");
  write_file_atomic(dir / "report.md", md.str());
  write_presets_toml(s, dir / "presets.toml");
  std::fprintf(stderr, "wrote %s: results.json, report.md, presets.toml and %zu figures\n",
               dir.c_str(), r.figures.size());
}

}  // namespace app::precision
