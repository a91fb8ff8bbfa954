// The experiments' shared report writer: one results.json and one report.md under construction
// (Markdown + JSON), the charts they show, and the paper's reference values beside the case.
#pragma once

#include "sim/angles.h"
#include "sim/case.h"
#include "sim/clock.h"

#include "render/chart.h"

#include "app/studies/experiments.h"
#include "app/studies/experiments/reference.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace app::detail {

using sim::Clock;
using sim::kPi;

using sim::seconds_since;

// One results.json and one report.md under construction, the folder their figures go to, and the
// paper's values for the bed (reference.toml beside the case; found = false when there is none).
struct Report {
  std::filesystem::path dir;
  nlohmann::json json;
  std::ostringstream md;
  std::vector<std::string> figures;
  PaperReference reference;
  void figure(const render::Chart& chart, const std::string& name);
};

// A report into out_dir with the reference values beside the bed's case file.
Report make_report(const sim::Case& bed, const std::filesystem::path& out_dir);

// v with `digits` decimals, "-" when not finite.
std::string fixed(double v, int digits);
// "mean +- sd" to `digits` decimals ("mean" alone without an sd).
std::string plus_minus(const MeanSpread& s, int digits);
nlohmann::json finite_or_null(double v);
std::string angle_name(double angle);  // "30 deg"

// An empty chart with its title and axes, both axes from zero (the reports' curves of dP, U, t).
render::Chart zeroed_chart(std::string title, std::string x_label, std::string y_label);

// Palette index of the k-th curve of a chart: the group colours without the yellow (index 3),
// which is hard to read on white.
int curve_colour(int k);

// The report's opening lines: the bed and the fidelity.
void describe_bed(std::ostringstream& md, const sim::Case& bed, bool quick);

// Where a report would quote the paper but reference.toml was not found: the sentence ("No
// reference values were found (no DIR/reference.toml): ...") and the phrase for inside one ("no
// reference values were found: no DIR/reference.toml").
std::string no_reference_note(const PaperReference& reference);
std::string no_reference_phrase(const PaperReference& reference);

// Writes DIR/results.json (the envelope: wall_seconds, jobs, quick, case, particles; then
// r.json) and DIR/report.md (r.md and the wall time), and says so on stderr.
void finish_report(Report& r, const sim::Case& bed, const ExperimentOptions& options, double wall,
                   const char* what);

}  // namespace app::detail
