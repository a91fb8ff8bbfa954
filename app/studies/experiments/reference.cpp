#include "app/studies/experiments/reference.h"

#include <toml++/toml.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace app {

namespace {

[[noreturn]] void bad(const std::filesystem::path& file, const std::string& key,
                      const std::string& what) {
  throw std::runtime_error(file.string() + ": " + key + ": " + what);
}

// A finite number (integer or floating point) at node, else an error naming `key`.
double number_at(const std::filesystem::path& file, const toml::node* node,
                 const std::string& key) {
  if (!node) bad(file, key, "missing");
  const std::optional<double> v = node->value<double>();
  if (!v || !(node->is_floating_point() || node->is_integer())) bad(file, key, "must be a number");
  if (!std::isfinite(*v)) bad(file, key, "must be finite");
  return *v;
}

}  // namespace

double PaperReference::umf_at(double angle_deg) const {
  for (const auto& [angle, value] : umf)
    if (std::abs(angle - angle_deg) < 1e-9) return value;
  return std::nan("");
}

std::filesystem::path reference_beside(const std::string& case_source) {
  std::error_code ec;
  if (case_source.empty() || !std::filesystem::is_regular_file(case_source, ec)) return {};
  return std::filesystem::path(case_source).parent_path() / "reference.toml";
}

PaperReference read_reference(const std::filesystem::path& file) {
  PaperReference ref;
  ref.file = file;
  ref.best_mixing_angle_deg = std::nan("");
  std::error_code ec;
  if (file.empty() || !std::filesystem::exists(file, ec)) return ref;
  toml::table root;
  try {
    root = toml::parse_file(file.string());
  } catch (const toml::parse_error& error) {
    std::ostringstream what;
    what << file.string() << ": not valid TOML: " << error.description() << " (line "
         << error.source().begin.line << ")";
    throw std::runtime_error(what.str());
  }
  for (const auto& [key, node] : root)
    if (key.str() != "umf" && key.str() != "mixing")
      bad(file, std::string(key.str()), "unknown key (known: umf, mixing)");
  if (const toml::node* umf = root.get("umf")) {
    const toml::array* levels = umf->as_array();
    if (!levels) bad(file, "umf", "must be an array of tables ([[umf]])");
    for (std::size_t i = 0; i < levels->size(); ++i) {
      const std::string at = "umf[" + std::to_string(i) + "]";
      const toml::table* entry = levels->get(i)->as_table();
      if (!entry) bad(file, at, "must be a table with angle_deg and velocity");
      for (const auto& [key, node] : *entry)
        if (key.str() != "angle_deg" && key.str() != "velocity")
          bad(file, at + "." + std::string(key.str()), "unknown key (known: angle_deg, velocity)");
      const double angle = number_at(file, entry->get("angle_deg"), at + ".angle_deg");
      const double velocity = number_at(file, entry->get("velocity"), at + ".velocity");
      if (!(velocity > 0)) bad(file, at + ".velocity", "must be > 0 (m/s)");
      ref.umf.emplace_back(angle, velocity);
    }
  }
  if (const toml::node* mixing = root.get("mixing")) {
    const toml::table* table = mixing->as_table();
    if (!table) bad(file, "mixing", "must be a table ([mixing])");
    for (const auto& [key, node] : *table)
      if (key.str() != "best_angle_deg")
        bad(file, "mixing." + std::string(key.str()), "unknown key (known: best_angle_deg)");
    if (const toml::node* best = table->get("best_angle_deg"))
      ref.best_mixing_angle_deg = number_at(file, best, "mixing.best_angle_deg");
  }
  ref.found = true;
  return ref;
}

}  // namespace app
