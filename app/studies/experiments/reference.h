// The seed paper's numbers the reports set beside FluidBed's (docs/model.md section 6), read from
// `reference.toml` beside the case file (cases/default/reference.toml documents the keys).
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace app {

struct PaperReference {
  std::filesystem::path file;  // where the values were looked for (empty: the case has no file)
  bool found = false;          // the file exists (and was read)
  std::vector<std::pair<double, double>> umf;  // (angle, deg; u_mf, m/s), paper Fig. 2
  double best_mixing_angle_deg = 0;            // the angle that mixes best (Fig. 9); NaN: not given
  // u_mf at `angle_deg` (to 1e-9 deg); NaN where the file gives none.
  double umf_at(double angle_deg) const;
};

// The file beside a case: the directory of case_source (a path) / "reference.toml"; empty when
// case_source is not a file (a case from a string).
std::filesystem::path reference_beside(const std::string& case_source);

// Reads `file`. A missing file (or an empty path) gives found = false and no values; a file that
// is not valid TOML, or a value of the wrong type or range, throws std::runtime_error naming the
// file and the key (e.g. "umf[1].velocity").
PaperReference read_reference(const std::filesystem::path& file);

}  // namespace app
