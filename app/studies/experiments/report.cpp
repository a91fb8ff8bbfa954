#include "app/studies/experiments/report.h"

#include "sim/clock.h"

#include "app/run/output_files.h"
#include "app/run/version.h"
#include "app/studies/experiments/jobs.h"

#include <cmath>
#include <cstdio>

namespace app::detail {

void Report::figure(const render::Chart& chart, const std::string& name) {
  write_chart(chart, dir / name);
  figures.push_back(name);
}

Report make_report(const sim::Case& bed, const std::filesystem::path& out_dir) {
  Report r;
  r.dir = out_dir;
  r.reference = read_reference(reference_beside(bed.source));
  return r;
}

render::Chart zeroed_chart(std::string title, std::string x_label, std::string y_label) {
  render::Chart c;
  c.title = std::move(title);
  c.x_label = std::move(x_label);
  c.y_label = std::move(y_label);
  c.x_from_zero = c.y_from_zero = true;
  return c;
}

std::string plus_minus(const MeanSpread& s, int digits) {
  return fixed(s.mean, digits) + (std::isfinite(s.sd) ? " +- " + fixed(s.sd, digits) : "");
}

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

nlohmann::json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

std::string angle_name(double angle) {
  char name[32];
  std::snprintf(name, sizeof name, "%g deg", angle);
  return name;
}

int curve_colour(int k) { return k < 3 ? k : k + 1; }

void describe_bed(std::ostringstream& md, const sim::Case& bed, bool quick) {
  md << "Case `" << bed.source << "`: " << bed.particles.count << " particles of "
     << bed.particles.diameter * 1e3 << " mm, " << bed.particles.density << " kg/m^3, column "
     << bed.column.width << " x " << bed.column.depth << " x " << bed.column.height << " m, gas "
     << bed.gas.cells_y << " x " << bed.gas.cells_z << " cells; DEM dt " << bed.derived.dt
     << " s (t_c/" << fixed(bed.derived.steps_per_contact, 1) << "), k_n " << bed.contact.stiffness
     << " N/m, e " << bed.contact.restitution << ", mu " << bed.contact.friction
     << (quick ? "; **quick** variant (CI)" : "") << ".\n\n";
}

std::string no_reference_phrase(const PaperReference& reference) {
  return reference.file.empty() ? "no reference values were found (the case is not a file)"
                                : "no reference values were found: no " + reference.file.string();
}

std::string no_reference_note(const PaperReference& reference) {
  return "No reference values were found (" +
         (reference.file.empty() ? std::string("the case is not a file")
                                 : "no " + reference.file.string()) +
         "): the paper's numbers are left out.";
}

void finish_report(Report& r, const sim::Case& bed, const ExperimentOptions& options, double wall,
                   const char* what) {
  nlohmann::json j = {{"fluidbed", build_json()},        {"wall_seconds", wall},
                      {"jobs", angle_jobs(options)},     {"mpi_ranks", cluster::size()},
                      {"quick", options.quick},          {"case", bed.source},
                      {"particles", bed.particles.count}};
  j.update(r.json);
  write_file_atomic(r.dir / "results.json", j.dump(2) + "\n");
  r.md << "Wall time: " << fixed(wall, 1) << " s (" << how_run(options) << ").\n";
  write_file_atomic(r.dir / "report.md", r.md.str());
  std::fprintf(stderr, "wrote %s: results.json, report.md", r.dir.c_str());
  for (const auto& f : r.figures) std::fprintf(stderr, ", %s", f.c_str());
  std::fprintf(stderr, " (%s, %.1f s)\n", what, wall);
}

}  // namespace app::detail
