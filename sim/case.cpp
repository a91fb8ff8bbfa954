// Case files: TOML text -> a validated sim::Case (every problem reported in one pass), the derived
// numbers of model.md section 2 (contact, time step) and sections 3 and 6 (gas grid, u_mf, terminal
// velocity), the inlet's U(t), and the way back to TOML (to_toml) and to a readable report.
//
// --- Index ---
// Constants and names · Formatting · CaseError · Overrides · Reading (types, unknown keys,
// gas.cells, inlet.schedule) · Validation (ranges, cross-field rules, the gas grid and inlet) ·
// load_case · gas correlations · output choice names · inlet_velocity · derive · to_toml ·
// describe_derived
#include "sim/case.h"

#include "sim/correlations.h"

#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <utility>

namespace sim {
namespace {

// --- Constants and names ---

constexpr double kSettledSolidFraction = 0.60;   // solid fraction of the settled bed, -
constexpr double kSeedDt = 2.0e-4;               // s, the seed paper's time step
constexpr double kResolvedStepsPerContact = 20;  // "resolved": dt = t_c / 20
constexpr std::int64_t kMaxParticles = 5'000'000;
constexpr std::size_t kHintDistance = 3;     // largest edit distance for a "did you mean" hint
constexpr std::int64_t kMaxGasCells = 2000;  // most gas cells along one direction
constexpr double kEpsMf = 0.45;              // void fraction at minimum fluidization (model.md 6)

constexpr std::int64_t kMinPixels = 16, kMaxPixels = 7680;  // output.resolution, each way
constexpr std::int64_t kMaxMovieFps = 120;                  // output.movie_fps

struct SectionKeys {
  std::string_view name;
  std::vector<std::string_view> keys;
};

// Every key a case file may hold; reading, the unknown-key check and to_toml follow this list.
const std::vector<SectionKeys>& known_keys() {
  static const std::vector<SectionKeys> sections = {
      {"column", {"width", "depth", "height", "angle_deg"}},
      {"particles", {"count", "diameter", "density", "seed", "tracer"}},
      {"contact",
       {"stiffness", "restitution", "friction", "poisson", "wall_restitution", "wall_friction",
        "tangential_damping", "clamp_normal"}},
      {"gas", {"model", "density", "viscosity", "cells", "cell_size", "drag", "eps_floor"}},
      {"inlet", {"velocity", "schedule"}},
      {"time", {"fidelity", "dt", "end", "gas_every"}},
      {"fill", {"packing_fraction", "max_time", "rest_velocity", "max_velocity"}},
      {"numerics", {"skin", "threads"}},
      {"output",
       {"every", "frame_every", "vtk_every", "resolution", "colour_by", "view", "voidage_map",
        "bubble_eps", "movie", "movie_fps", "backend", "vtk_compression"}},
      {"experiment",
       {"angles", "velocity", "warmup", "duration", "sample_every", "seeds", "fluidize_velocity",
        "fluidize_time", "umf_levels", "umf_hold", "umf_skip"}},
  };
  return sections;
}

template <class E, std::size_t N>
using Names = std::array<std::pair<std::string_view, E>, N>;

constexpr Names<TracerLayout, 3> kTracerNames = {{{"lower_upper", TracerLayout::lower_upper},
                                                  {"left_right", TracerLayout::left_right},
                                                  {"none", TracerLayout::none}}};
constexpr Names<TangentialDamping, 2> kDampingNames = {
    {{"mindlin", TangentialDamping::mindlin}, {"normal", TangentialDamping::normal}}};
constexpr Names<Fidelity, 3> kFidelityNames = {
    {{"seed", Fidelity::seed}, {"resolved", Fidelity::resolved}, {"custom", Fidelity::custom}}};
constexpr Names<GasModel, 2> kGasModelNames = {
    {{"none", GasModel::none}, {"coupled", GasModel::coupled}}};
constexpr Names<DragModel, 3> kDragNames = {{{"seed", DragModel::seed},
                                             {"gidaspow", DragModel::gidaspow},
                                             {"gidaspow-smooth", DragModel::gidaspow_smooth}}};

constexpr Names<ColourMode, 3> kColourNames = {
    {{"group", ColourMode::group},
     {"speed", ColourMode::speed},
     {"vertical_velocity", ColourMode::vertical_velocity}}};
constexpr Names<ViewMode, 2> kViewNames = {{{"lab", ViewMode::lab}, {"column", ViewMode::column}}};
constexpr Names<RenderBackend, 2> kBackendNames = {
    {{"osmesa", RenderBackend::osmesa}, {"egl", RenderBackend::egl}}};
constexpr Names<VtkCompression, 3> kCompressionNames = {
    {{"zlib", VtkCompression::zlib}, {"lz4", VtkCompression::lz4}, {"none", VtkCompression::none}}};

template <class E, std::size_t N>
std::string_view name_of(const Names<E, N>& names, E value) {
  for (const auto& [name, candidate] : names) {
    if (candidate == value) return name;
  }
  return "?";
}

// --- Formatting ---

// Shortest text that reads back as the same double and is a TOML float: 0.9, 2e-4, 800.0.
std::string format_double(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  std::string text(buffer.data(), result.ptr);
  const auto e = text.find('e');
  if (e == std::string::npos) {
    if (text.find('.') == std::string::npos) text += ".0";
    return text;
  }
  // 1e-04 -> 1e-4, 1e+22 -> 1e22
  std::string exponent = text.substr(e + 1);
  const bool negative = exponent.front() == '-';
  std::size_t first = (exponent.front() == '-' || exponent.front() == '+') ? 1 : 0;
  while (first + 1 < exponent.size() && exponent[first] == '0') ++first;
  return text.substr(0, e) + "e" + (negative ? "-" : "") + exponent.substr(first);
}

// Rounded to `digits` significant digits for people: 4.6e-4, 0.372, 5915, 9.048e-5.
std::string format_sig(double value, int digits) {
  if (!std::isfinite(value)) return format_double(value);
  if (value == 0) return "0";
  const int exponent = static_cast<int>(std::floor(std::log10(std::fabs(value))));
  std::array<char, 64> buffer{};
  const bool scientific = exponent < -3 || exponent >= 6;
  if (scientific) {
    std::snprintf(buffer.data(), buffer.size(), "%.*e", digits - 1, value);
  } else {
    std::snprintf(buffer.data(), buffer.size(), "%.*f", std::max(0, digits - 1 - exponent), value);
  }
  std::string text(buffer.data());
  std::string mantissa = text;
  std::string suffix;
  if (const auto e = text.find('e'); e != std::string::npos) {
    mantissa = text.substr(0, e);
    const int power = std::stoi(text.substr(e + 1));
    suffix = "e" + std::to_string(power);
  }
  if (mantissa.find('.') != std::string::npos) {
    while (mantissa.back() == '0') mantissa.pop_back();
    if (mantissa.back() == '.') mantissa.pop_back();
  }
  return mantissa + suffix;
}

// The largest number with two significant digits that does not exceed value (a safe suggestion).
double floor_two_digits(double value) {
  if (!(value > 0) || !std::isfinite(value)) return value;
  const double unit = std::pow(10.0, std::floor(std::log10(value)) - 1);
  return std::floor(value / unit * (1 + 1e-12)) * unit;
}

// The smallest number with two significant digits that is not below value.
double ceil_two_digits(double value) {
  if (!(value > 0) || !std::isfinite(value)) return value;
  const double unit = std::pow(10.0, std::floor(std::log10(value)) - 1);
  return std::ceil(value / unit * (1 - 1e-12)) * unit;
}

// A length in m as millimetres for people: 3.0 mm, 10.0 mm, 0.75 mm.
std::string format_mm(double metres) {
  const double mm = metres * 1000;
  if (!(std::fabs(mm) >= 1) || !std::isfinite(mm)) return format_sig(mm, 2) + " mm";
  std::array<char, 64> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "%.1f", mm);
  return std::string(buffer.data()) + " mm";
}

std::string quote(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      std::array<char, 8> escaped{};
      std::snprintf(escaped.data(), escaped.size(), "\\u%04x", static_cast<unsigned>(c));
      out += escaped.data();
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// A TOML value as a person would type it, for "(got ...)".
std::string format_node(const toml::node& node) {
  if (const auto* text = node.as_string()) return quote(text->get());
  if (const auto* integer = node.as_integer()) return std::to_string(integer->get());
  if (const auto* number = node.as_floating_point()) return format_double(number->get());
  if (const auto* flag = node.as_boolean()) return flag->get() ? "true" : "false";
  if (node.is_table()) return "a table";
  if (const auto* array = node.as_array()) {
    std::string out = "[";
    for (const auto& element : *array) {
      out += out.size() > 1 ? ", " : "";
      out += format_node(element);
    }
    return out + "]";
  }
  std::ostringstream out;
  node.visit([&out](const auto& concrete) { out << concrete; });
  return out.str();
}

std::string join(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& line : lines) {
    if (!out.empty()) out += '\n';
    out += line;
  }
  return out;
}

std::string_view trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1);
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> previous(b.size() + 1);
  std::vector<std::size_t> current(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitute = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitute});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

// The candidate within kHintDistance of word, if any ("" otherwise).
std::string_view closest(std::string_view word, const std::vector<std::string_view>& candidates) {
  std::string_view best;
  std::size_t best_distance = kHintDistance + 1;
  for (const auto candidate : candidates) {
    const std::size_t distance = edit_distance(word, candidate);
    if (distance < best_distance) {
      best = candidate;
      best_distance = distance;
    }
  }
  return best;
}

// "; did you mean 'x'?" for the closest candidate within kHintDistance, else the list of
// candidates.
std::string hint(std::string_view word, const std::vector<std::string_view>& candidates) {
  const std::string_view best = closest(word, candidates);
  if (!best.empty()) return "; did you mean '" + std::string(best) + "'?";
  std::string known;
  for (const auto candidate : candidates) {
    known += known.empty() ? "" : ", ";
    known += candidate;
  }
  return " (known: " + known + ")";
}

// --- Overrides ---

// Applies "key.path=value" strings to the parsed table. The value is read as a TOML value
// (1000, 2e-4, true, "text"); what does not parse as one is taken as a bare string (resolved).
void apply_overrides(toml::table& root, const std::vector<std::string>& overrides,
                     std::vector<std::string>& problems) {
  for (const auto& text : overrides) {
    const auto equals = text.find('=');
    const std::string_view key = trim(std::string_view(text).substr(0, equals));
    if (equals == std::string::npos || key.empty()) {
      problems.push_back("override " + quote(text) +
                         ": expected key.path=value, e.g. contact.stiffness=1000");
      continue;
    }
    std::vector<std::string_view> path;
    bool empty_part = false;
    for (std::size_t begin = 0;;) {
      const auto dot = key.find('.', begin);
      const auto part =
          trim(key.substr(begin, dot == std::string_view::npos ? key.npos : dot - begin));
      empty_part = empty_part || part.empty();
      path.push_back(part);
      if (dot == std::string_view::npos) break;
      begin = dot + 1;
    }
    if (empty_part) {
      problems.push_back("override " + quote(text) +
                         ": the key has an empty part; expected section.key=value, e.g. "
                         "contact.stiffness=1000");
      continue;
    }

    const std::string value_text(trim(std::string_view(text).substr(equals + 1)));
    toml::table holder;
    try {
      toml::table parsed = toml::parse("v = " + value_text, std::string_view("<override>"));
      if (parsed.size() == 1 && parsed.contains("v")) holder = std::move(parsed);
    } catch (const toml::parse_error&) {
    }
    if (holder.empty()) holder.insert("v", value_text);

    toml::table* table = &root;
    bool blocked = false;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      toml::node* node = table->get(path[i]);
      if (node == nullptr) {
        table->insert(path[i], toml::table{});
        node = table->get(path[i]);
      }
      if (!node->is_table()) {
        std::string prefix(path[0]);
        for (std::size_t j = 1; j <= i; ++j) prefix += "." + std::string(path[j]);
        problems.push_back("override " + quote(text) + ": " + prefix +
                           " is a value, not a section; expected section.key=value");
        blocked = true;
        break;
      }
      table = node->as_table();
    }
    if (blocked) continue;
    holder.get("v")->visit([&](const auto& value) { table->insert_or_assign(path.back(), value); });
    // Keys that are alternatives of each other: overriding one replaces the other from the file
    // (a sweep may put a schedule on a case that gives a constant velocity).
    if (path.size() == 2) {
      static const std::pair<std::string_view, std::string_view> kAlternatives[] = {
          {"inlet.velocity", "schedule"},
          {"inlet.schedule", "velocity"},
          {"gas.cells", "cell_size"},
          {"gas.cell_size", "cells"}};
      const std::string dotted = std::string(path[0]) + "." + std::string(path[1]);
      for (const auto& [set, other] : kAlternatives)
        if (dotted == set) table->erase(other);
    }
  }
}

// --- Reading (types, unknown keys) ---

// Reads typed values out of the merged table into a Case and collects every problem. A key whose
// value was refused is remembered as bad, so later checks skip it instead of cascading.
class CaseReader {
 public:
  explicit CaseReader(const toml::table& root) : root_(root) {}

  std::vector<std::string> problems;

  void problem(std::string_view path, std::string_view message, std::string_view got) {
    problems.push_back(std::string(path) + ": " + std::string(message) + " (got " +
                       std::string(got) + ")");
    bad_.insert(std::string(path));
  }
  void problem(std::string_view path, std::string_view message) {
    problems.push_back(std::string(path) + ": " + std::string(message));
    bad_.insert(std::string(path));
  }
  // Marks a key as refused without a problem of its own (one of its parts had the problem).
  void mark_bad(std::string_view path) { bad_.insert(std::string(path)); }
  bool bad(std::string_view path) const { return bad_.contains(std::string(path)); }
  bool given(std::string_view path) const { return written_.contains(std::string(path)); }
  // The value as written in the case (or an override); "" when not given.
  std::string written(std::string_view path) const {
    const auto found = written_.find(std::string(path));
    return found != written_.end() ? found->second : std::string();
  }
  // The node of section.key (nullptr when absent) and its path, for values read by hand.
  std::pair<std::string, const toml::node*> lookup(std::string_view section, std::string_view key) {
    return find(section, key);
  }
  // The value as written in the case (or an override), else the value in use.
  std::string got(std::string_view path, double value) const {
    const auto found = written_.find(std::string(path));
    return found != written_.end() ? found->second : format_double(value);
  }

  // Unknown sections and keys, and sections that are not tables.
  void check_names() {
    std::vector<std::string_view> section_names;
    for (const auto& section : known_keys()) section_names.push_back(section.name);
    for (const auto& [section_key, section_node] : root_) {
      const std::string_view section = section_key.str();
      const auto known = std::find_if(known_keys().begin(), known_keys().end(),
                                      [&](const SectionKeys& s) { return s.name == section; });
      if (known == known_keys().end()) {
        problem(section, "unknown section" + hint(section, section_names));
        continue;
      }
      if (!section_node.is_table()) {
        problem(section, "must be a table, written [" + std::string(section) + "]",
                format_node(section_node));
        continue;
      }
      for (const auto& [key, value] : *section_node.as_table()) {
        if (std::find(known->keys.begin(), known->keys.end(), key.str()) == known->keys.end()) {
          problem(std::string(section) + "." + std::string(key.str()),
                  "unknown key" + hint(key.str(), known->keys));
        }
      }
    }
  }

  void number(std::string_view section, std::string_view key, double& out) {
    const auto [path, node] = find(section, key);
    if (node == nullptr) return;
    double value = 0;
    if (const auto* integer = node->as_integer()) {
      value = static_cast<double>(integer->get());
    } else if (const auto* floating = node->as_floating_point()) {
      value = floating->get();
    } else {
      problem(path, "must be a number", format_node(*node));
      return;
    }
    if (!std::isfinite(value)) {
      problem(path, "must be a finite number", format_node(*node));
      return;
    }
    out = value;
  }

  template <class T>
  void integer(std::string_view section, std::string_view key, std::int64_t min, std::int64_t max,
               std::string_view note, T& out) {
    const auto [path, node] = find(section, key);
    if (node == nullptr) return;
    const auto* integer = node->as_integer();
    if (integer == nullptr) {
      problem(path, "must be an integer", format_node(*node));
      return;
    }
    const std::int64_t value = integer->get();
    if (value < min) {
      problem(path, "must be >= " + std::to_string(min) + std::string(note), format_node(*node));
    } else if (value > max) {
      problem(path, "must be <= " + std::to_string(max) + std::string(note), format_node(*node));
    } else {
      out = static_cast<T>(value);
    }
  }

  void boolean(std::string_view section, std::string_view key, bool& out) {
    const auto [path, node] = find(section, key);
    if (node == nullptr) return;
    if (const auto* flag = node->as_boolean()) {
      out = flag->get();
    } else {
      problem(path, "must be true or false", format_node(*node));
    }
  }

  template <class E, std::size_t N>
  void choice(std::string_view section, std::string_view key, const Names<E, N>& names, E& out) {
    const auto [path, node] = find(section, key);
    if (node == nullptr) return;
    if (const auto* text = node->as_string()) {
      for (const auto& [name, value] : names) {
        if (name == text->get()) {
          out = value;
          return;
        }
      }
    }
    std::string message = "must be one of ";
    std::vector<std::string_view> candidates;
    for (const auto& [name, value] : names) {
      if (message.back() != ' ') message += ", ";
      message += quote(name);
      candidates.push_back(name);
    }
    problem(path, message, format_node(*node));
    if (const auto* text = node->as_string()) {
      const std::string_view best = closest(text->get(), candidates);
      if (!best.empty()) problems.back() += "; did you mean '" + std::string(best) + "'?";
    }
  }

 private:
  std::pair<std::string, const toml::node*> find(std::string_view section, std::string_view key) {
    std::string path = std::string(section) + "." + std::string(key);
    const toml::node* section_node = root_.get(section);
    if (section_node == nullptr || !section_node->is_table()) return {std::move(path), nullptr};
    const toml::node* node = section_node->as_table()->get(key);
    if (node != nullptr) written_.emplace(path, format_node(*node));
    return {std::move(path), node};
  }

  const toml::table& root_;
  std::set<std::string> bad_;
  std::map<std::string, std::string> written_;
};

// A finite number (integer or float), or nothing.
std::optional<double> number_of(const toml::node& node) {
  double value = 0;
  if (const auto* integer = node.as_integer()) {
    value = static_cast<double>(integer->get());
  } else if (const auto* floating = node.as_floating_point()) {
    value = floating->get();
  } else {
    return std::nullopt;
  }
  if (!std::isfinite(value)) return std::nullopt;
  return value;
}

// gas.cells = [ny, nz]: two integers, each in 1..kMaxGasCells.
void read_cells(CaseReader& in, GasConfig& gas) {
  const auto [path, node] = in.lookup("gas", "cells");
  if (node == nullptr) return;
  const auto* array = node->as_array();
  if (array == nullptr || array->size() != 2 || !(*array)[0].is_integer() ||
      !(*array)[1].is_integer()) {
    in.problem(path, "must be an array of two integers [ny, nz] (cells across W, along H)",
               format_node(*node));
    return;
  }
  const std::int64_t ny = (*array)[0].as_integer()->get();
  const std::int64_t nz = (*array)[1].as_integer()->get();
  if (ny < 1 || ny > kMaxGasCells || nz < 1 || nz > kMaxGasCells) {
    in.problem(path, "each count must be in 1.." + std::to_string(kMaxGasCells),
               format_node(*node));
    return;
  }
  gas.cells_y = static_cast<int>(ny);
  gas.cells_z = static_cast<int>(nz);
}

// output.resolution = [width, height]: two integers, each in kMinPixels..kMaxPixels.
void read_resolution(CaseReader& in, OutputConfig& output) {
  const auto [path, node] = in.lookup("output", "resolution");
  if (node == nullptr) return;
  const auto* array = node->as_array();
  if (array == nullptr || array->size() != 2 || !(*array)[0].is_integer() ||
      !(*array)[1].is_integer()) {
    in.problem(path, "must be an array of two integers [width, height] in pixels, e.g. [1280, 720]",
               format_node(*node));
    return;
  }
  const std::int64_t width = (*array)[0].as_integer()->get();
  const std::int64_t height = (*array)[1].as_integer()->get();
  if (width < kMinPixels || width > kMaxPixels || height < kMinPixels || height > kMaxPixels) {
    in.problem(path,
               "each size must be in " + std::to_string(kMinPixels) + ".." +
                   std::to_string(kMaxPixels) + " pixels",
               format_node(*node));
    return;
  }
  output.width = static_cast<int>(width);
  output.height = static_cast<int>(height);
}

// inlet.schedule = [[t, U], ...]: each entry two finite numbers, t >= 0 and non-decreasing,
// 0 <= U <= kMaxInletVelocity. A problem names the entry (0-based); the schedule is then refused.
void read_schedule(CaseReader& in, InletConfig& inlet) {
  const auto [path, node] = in.lookup("inlet", "schedule");
  if (node == nullptr) return;
  const auto* array = node->as_array();
  if (array == nullptr) {
    in.problem(path, "must be an array of [t, U] points (s, m/s), e.g. [[0.0, 4.5], [2.0, 3.0]]",
               format_node(*node));
    return;
  }
  std::vector<InletPoint> points;
  bool ok = true;
  const toml::node* previous_t = nullptr;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& entry = (*array)[i];
    const std::string entry_path = path + "[" + std::to_string(i) + "]";
    const auto* pair = entry.as_array();
    const std::optional<double> t =
        pair != nullptr && pair->size() == 2 ? number_of((*pair)[0]) : std::nullopt;
    const std::optional<double> u =
        pair != nullptr && pair->size() == 2 ? number_of((*pair)[1]) : std::nullopt;
    if (!t || !u) {
      in.problem(entry_path, "must be [t, U], two finite numbers (s, m/s)", format_node(entry));
      ok = false;
      continue;
    }
    const toml::node& t_node = (*pair)[0];
    const toml::node& u_node = (*pair)[1];
    if (*t < 0) {
      in.problem(entry_path, "t must be >= 0 s", "t = " + format_node(t_node));
      ok = false;
    } else if (previous_t != nullptr && *t < *number_of(*previous_t)) {
      in.problem(entry_path, "times must not decrease",
                 "t = " + format_node(t_node) + " after " + format_node(*previous_t));
      ok = false;
    }
    if (*u < 0) {
      in.problem(entry_path, "U must be >= 0 m/s", "U = " + format_node(u_node));
      ok = false;
    } else if (*u > kMaxInletVelocity) {
      in.problem(entry_path, "U must be <= " + format_sig(kMaxInletVelocity, 3) + " m/s",
                 "U = " + format_node(u_node));
      ok = false;
    }
    previous_t = &t_node;
    points.push_back({*t, *u});
  }
  if (ok) {
    inlet.schedule = std::move(points);
  } else {
    in.mark_bad(path);
  }
}

// A list of numbers, e.g. experiment.angles = [0, 10, 20, 30]: at least `min_size` finite
// numbers, each in [lo, hi]. A problem names the entry (0-based); the list is then refused.
void read_number_list(CaseReader& in, std::string_view section, std::string_view key,
                      std::size_t min_size, double lo, double hi, std::string_view unit,
                      std::vector<double>& out) {
  const auto [path, node] = in.lookup(section, key);
  if (node == nullptr) return;
  const auto* array = node->as_array();
  const std::string range =
      "[" + format_double(lo) + ", " + format_double(hi) + "]" + std::string(unit);
  if (array == nullptr || array->size() < min_size) {
    in.problem(path,
               "must be an array of at least " + std::to_string(min_size) + " number" +
                   (min_size == 1 ? "" : "s") + " in " + range,
               format_node(*node));
    return;
  }
  std::vector<double> values;
  bool ok = true;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const std::optional<double> v = number_of((*array)[i]);
    if (!v || *v < lo || *v > hi) {
      in.problem(path + "[" + std::to_string(i) + "]", "must be a number in " + range,
                 format_node((*array)[i]));
      ok = false;
      continue;
    }
    values.push_back(*v);
  }
  if (ok) {
    out = std::move(values);
  } else {
    in.mark_bad(path);
  }
}

void read_values(CaseReader& in, Case& setup) {
  constexpr std::int64_t kIntMax = std::numeric_limits<int>::max();
  in.number("column", "width", setup.column.width);
  in.number("column", "depth", setup.column.depth);
  in.number("column", "height", setup.column.height);
  in.number("column", "angle_deg", setup.column.angle_deg);

  in.integer("particles", "count", 1, kMaxParticles, "", setup.particles.count);
  in.number("particles", "diameter", setup.particles.diameter);
  in.number("particles", "density", setup.particles.density);
  in.integer("particles", "seed", 0, std::numeric_limits<std::int64_t>::max(), "",
             setup.particles.seed);
  in.choice("particles", "tracer", kTracerNames, setup.particles.tracer);

  in.number("contact", "stiffness", setup.contact.stiffness);
  in.number("contact", "restitution", setup.contact.restitution);
  in.number("contact", "friction", setup.contact.friction);
  in.number("contact", "poisson", setup.contact.poisson);
  in.number("contact", "wall_restitution", setup.contact.wall_restitution);
  in.number("contact", "wall_friction", setup.contact.wall_friction);
  in.choice("contact", "tangential_damping", kDampingNames, setup.contact.tangential_damping);
  in.boolean("contact", "clamp_normal", setup.contact.clamp_normal);

  in.choice("gas", "model", kGasModelNames, setup.gas.model);
  in.number("gas", "density", setup.gas.density);
  in.number("gas", "viscosity", setup.gas.viscosity);
  read_cells(in, setup.gas);
  in.number("gas", "cell_size", setup.gas.cell_size);
  in.choice("gas", "drag", kDragNames, setup.gas.drag);
  in.number("gas", "eps_floor", setup.gas.eps_floor);

  in.number("inlet", "velocity", setup.inlet.velocity);
  read_schedule(in, setup.inlet);

  in.choice("time", "fidelity", kFidelityNames, setup.time.fidelity);
  in.number("time", "dt", setup.time.dt);
  in.number("time", "end", setup.time.end);
  in.integer("time", "gas_every", 1, 1000, "; 1 = a gas step every DEM step", setup.time.gas_every);

  in.number("fill", "packing_fraction", setup.fill.packing_fraction);
  in.number("fill", "max_time", setup.fill.max_time);
  in.number("fill", "rest_velocity", setup.fill.rest_velocity);
  in.number("fill", "max_velocity", setup.fill.max_velocity);

  in.number("numerics", "skin", setup.numerics.skin);
  in.integer("numerics", "threads", 0, kIntMax, "; 0 means all available cores",
             setup.numerics.threads);

  OutputConfig& output = setup.output;
  in.number("output", "every", output.every);
  in.number("output", "frame_every", output.frame_every);
  in.number("output", "vtk_every", output.vtk_every);
  read_resolution(in, output);
  in.choice("output", "colour_by", kColourNames, output.colour_by);
  in.choice("output", "view", kViewNames, output.view);
  in.boolean("output", "voidage_map", output.voidage_map);
  in.number("output", "bubble_eps", output.bubble_eps);
  in.boolean("output", "movie", output.movie);
  in.integer("output", "movie_fps", 1, kMaxMovieFps, " frames per second", output.movie_fps);
  in.choice("output", "backend", kBackendNames, output.backend);
  in.choice("output", "vtk_compression", kCompressionNames, output.vtk_compression);

  ExperimentConfig& experiment = setup.experiment;
  read_number_list(in, "experiment", "angles", 1, 0, 90, " degrees", experiment.angles);
  in.number("experiment", "velocity", experiment.velocity);
  in.number("experiment", "warmup", experiment.warmup);
  in.number("experiment", "duration", experiment.duration);
  in.number("experiment", "sample_every", experiment.sample_every);
  in.integer("experiment", "seeds", 1, 100, " pourings per angle", experiment.seeds);
  in.number("experiment", "fluidize_velocity", experiment.fluidize_velocity);
  in.number("experiment", "fluidize_time", experiment.fluidize_time);
  read_number_list(in, "experiment", "umf_levels", 4, 0, kMaxInletVelocity, " m/s",
                   experiment.umf_levels);
  in.number("experiment", "umf_hold", experiment.umf_hold);
  in.number("experiment", "umf_skip", experiment.umf_skip);
}

// --- Validation (ranges, cross-field rules) ---

// Cells of about `size` along `length`: max(1, round(length / size)) (may exceed an int).
double cell_count(double length, double size) { return std::max(1.0, std::round(length / size)); }

// The gas grid (gas.cells / gas.cell_size), the inlet against gas.model, and the cells against
// the particle size. Resolves gas.cell_size > 0 into gas.cells_y / cells_z.
void validate_gas(CaseReader& in, Case& setup) {
  const auto good = [&in](std::initializer_list<std::string_view> paths) {
    return std::none_of(paths.begin(), paths.end(),
                        [&in](std::string_view p) { return in.bad(p); });
  };
  GasConfig& gas = setup.gas;
  const ColumnConfig& column = setup.column;
  const InletConfig& inlet = setup.inlet;
  const bool size_given = good({"gas.cell_size"}) && gas.cell_size > 0;

  // The grid: either gas.cells or gas.cell_size > 0, not both.
  bool grid_ok = good({"gas.cells", "gas.cell_size"});
  if (grid_ok && size_given && in.given("gas.cells")) {
    in.problem("gas.cell_size",
               "conflicts with gas.cells = " + in.written("gas.cells") +
                   "; give one of them (gas.cell_size = 0 uses gas.cells)",
               in.got("gas.cell_size", gas.cell_size));
    grid_ok = false;
  }
  if (grid_ok && size_given) {
    if (!good({"column.width", "column.height"})) {
      grid_ok = false;
    } else {
      const double ny = cell_count(column.width, gas.cell_size);
      const double nz = cell_count(column.height, gas.cell_size);
      if (ny > kMaxGasCells || nz > kMaxGasCells) {
        in.problem("gas.cell_size",
                   "gives " + format_sig(ny, 6) + " x " + format_sig(nz, 6) +
                       " cells (W/size x H/size); at most " + std::to_string(kMaxGasCells) +
                       " each way, use a larger gas.cell_size",
                   in.got("gas.cell_size", gas.cell_size));
        grid_ok = false;
      } else {
        gas.cells_y = static_cast<int>(ny);
        gas.cells_z = static_cast<int>(nz);
      }
    }
  }

  // The inlet: a velocity or a schedule, and either needs the coupled gas.
  const bool has_schedule = good({"inlet.schedule"}) && !inlet.schedule.empty();
  if (has_schedule && in.given("inlet.velocity") && good({"inlet.velocity"})) {
    in.problem("inlet.velocity",
               "conflicts with inlet.schedule, which sets U(t); remove one of them",
               in.got("inlet.velocity", inlet.velocity));
  }
  if (good({"gas.model"}) && gas.model == GasModel::none) {
    const std::string none = " with gas.model = \"none\"";
    if (good({"inlet.velocity"}) && inlet.velocity > 0) {
      in.problem("inlet.velocity", "needs gas.model = \"coupled\"",
                 in.got("inlet.velocity", inlet.velocity) + none);
    }
    if (has_schedule) {
      const std::size_t n = inlet.schedule.size();
      in.problem("inlet.schedule", "needs gas.model = \"coupled\"",
                 std::to_string(n) + (n == 1 ? " point" : " points") + none);
    }
  }

  // Cells larger than a particle (model.md section 3), for the coupled gas.
  if (gas.model != GasModel::coupled || !grid_ok ||
      !good({"gas.model", "column.width", "column.height", "particles.diameter"})) {
    return;
  }
  const double diameter = setup.particles.diameter;
  const std::string key = size_given ? "gas.cell_size" : "gas.cells";
  const std::string particle = " is smaller than a particle (" + format_mm(diameter) +
                               "); cells must be larger than a particle (model.md section 3); ";
  constexpr double kSlack = 1e-12;  // W/ny may miss d_p by a rounding error when they are equal
  struct Direction {
    double length;
    int cells;
    const char* name;
  };
  std::string smallest;
  double size_needed = 0;  // the least gas.cell_size that makes every cell large enough
  for (const Direction& dir : {Direction{column.width, gas.cells_y, "across W"},
                               Direction{column.height, gas.cells_z, "along H"}}) {
    const double cell = dir.length / dir.cells;
    if (cell >= diameter * (1 - kSlack)) continue;
    const double most = std::floor(dir.length / diameter * (1 + kSlack));
    if (!size_given) {
      in.problem(key,
                 "a cell of " + format_mm(cell) + particle + "use at most " + format_sig(most, 6) +
                     " cells " + dir.name,
                 in.given(key) ? in.written(key)
                               : "[" + std::to_string(gas.cells_y) + ", " +
                                     std::to_string(gas.cells_z) + "], the default");
    } else {
      // round(L/size) <= most needs L/size < most + 1/2: a size above L / (most + 1/2).
      size_needed = std::max(size_needed, ceil_two_digits(dir.length / (most + 0.5) * 1.001));
      if (smallest.empty()) smallest = format_mm(cell);
    }
  }
  if (size_given && !smallest.empty()) {
    in.problem(key,
               "a cell of " + smallest + particle + "use a gas.cell_size of at least " +
                   format_mm(size_needed),
               in.written(key));
  }
}

void validate(CaseReader& in, Case& setup) {
  // A rule on a key already refused is skipped: its value in `setup` is the default, not the
  // file's.
  const auto require = [&in](std::string_view path, bool ok, std::string_view message, double got) {
    if (!ok && !in.bad(path)) in.problem(path, message, in.got(path, got));
  };
  const auto good = [&in](std::initializer_list<std::string_view> paths) {
    return std::none_of(paths.begin(), paths.end(),
                        [&in](std::string_view p) { return in.bad(p); });
  };
  const ColumnConfig& column = setup.column;
  const ParticlesConfig& particles = setup.particles;
  const ContactConfig& contact = setup.contact;

  // Single values.
  require("column.width", column.width > 0, "must be > 0 m", column.width);
  require("column.depth", column.depth > 0, "must be > 0 m", column.depth);
  require("column.height", column.height > 0, "must be > 0 m", column.height);
  require("column.angle_deg", column.angle_deg >= 0 && column.angle_deg <= 90,
          "must be in [0, 90] degrees from vertical", column.angle_deg);
  require("particles.diameter", particles.diameter > 0, "must be > 0 m", particles.diameter);
  require("particles.density", particles.density > 0, "must be > 0 kg/m^3", particles.density);
  require("contact.stiffness", contact.stiffness > 0, "must be > 0 N/m", contact.stiffness);
  require("contact.restitution", contact.restitution > 0 && contact.restitution <= 1,
          "must be in (0, 1]; 0 is not allowed, the dashpot uses ln e", contact.restitution);
  require("contact.friction", contact.friction >= 0, "must be >= 0", contact.friction);
  require("contact.poisson", contact.poisson >= 0 && contact.poisson < 0.5, "must be in [0, 0.5)",
          contact.poisson);
  require("contact.wall_restitution",
          contact.wall_restitution < 0 ||
              (contact.wall_restitution > 0 && contact.wall_restitution <= 1),
          "must be in (0, 1], or < 0 for the same as contact.restitution",
          contact.wall_restitution);
  // wall_friction: any value; < 0 means the same as contact.friction.
  require("gas.density", setup.gas.density > 0, "must be > 0 kg/m^3", setup.gas.density);
  require("gas.viscosity", setup.gas.viscosity > 0, "must be > 0 Pa s", setup.gas.viscosity);
  require("gas.cell_size", setup.gas.cell_size >= 0, "must be >= 0 m; 0 uses gas.cells",
          setup.gas.cell_size);
  require("gas.eps_floor", setup.gas.eps_floor >= 0.05 && setup.gas.eps_floor < 0.9,
          "must be in [0.05, 0.9)", setup.gas.eps_floor);
  require("inlet.velocity", setup.inlet.velocity >= 0, "must be >= 0 m/s", setup.inlet.velocity);
  require("inlet.velocity", setup.inlet.velocity <= kMaxInletVelocity,
          "must be <= " + format_sig(kMaxInletVelocity, 3) + " m/s", setup.inlet.velocity);
  require("time.end", setup.time.end > 0, "must be > 0 s", setup.time.end);
  require("time.dt", setup.time.dt >= 0, "must be >= 0 s; 0 lets time.fidelity choose",
          setup.time.dt);
  require("fill.packing_fraction",
          setup.fill.packing_fraction >= 0.05 && setup.fill.packing_fraction <= 0.35,
          "must be in [0.05, 0.35]", setup.fill.packing_fraction);
  require("fill.max_time", setup.fill.max_time > 0, "must be > 0 s", setup.fill.max_time);
  require("fill.rest_velocity", setup.fill.rest_velocity > 0, "must be > 0 m/s",
          setup.fill.rest_velocity);
  require("numerics.skin", setup.numerics.skin >= 0.05 && setup.numerics.skin <= 1.0,
          "must be in [0.05, 1.0] particle diameters", setup.numerics.skin);
  require("output.every", setup.output.every > 0, "must be > 0 s", setup.output.every);
  require("output.frame_every", setup.output.frame_every >= 0, "must be >= 0 s; 0 = no frames",
          setup.output.frame_every);
  require("output.vtk_every", setup.output.vtk_every >= 0, "must be >= 0 s; 0 = no ParaView files",
          setup.output.vtk_every);
  require(
      "output.bubble_eps",
      setup.output.bubble_eps == 0 || (setup.output.bubble_eps > 0 && setup.output.bubble_eps < 1),
      "must be in (0, 1), or 0 for no bubble outlines", setup.output.bubble_eps);

  // Pairs of values.
  if (good({"column.depth", "particles.diameter"})) {
    require("column.depth", column.depth >= particles.diameter,
            "must be at least 1.0 particle diameter (particles.diameter = " +
                format_double(particles.diameter) + " m)",
            column.depth);
  }
  if (good({"column.width", "particles.diameter"})) {
    require("column.width", column.width >= particles.diameter,
            "must be at least 1.0 particle diameter (particles.diameter = " +
                format_double(particles.diameter) + " m)",
            column.width);
  }
  if (good({"particles.density", "gas.density"})) {
    require("particles.density", particles.density > setup.gas.density,
            "must be greater than gas.density = " + format_double(setup.gas.density) +
                " kg/m^3, or the particles float",
            particles.density);
  }
  validate_gas(in, setup);
  if (good({"fill.rest_velocity", "fill.max_velocity"})) {
    require("fill.max_velocity", setup.fill.max_velocity >= setup.fill.rest_velocity,
            "must be >= fill.rest_velocity = " + format_double(setup.fill.rest_velocity) + " m/s",
            setup.fill.max_velocity);
  }
  const ExperimentConfig& experiment = setup.experiment;
  const std::string max_u = format_double(kMaxInletVelocity);
  require("experiment.velocity",
          experiment.velocity > 0 && experiment.velocity <= kMaxInletVelocity,
          "must be in (0, " + max_u + "] m/s", experiment.velocity);
  require("experiment.warmup", experiment.warmup >= 0, "must be >= 0 s", experiment.warmup);
  require("experiment.duration", experiment.duration > 0, "must be > 0 s", experiment.duration);
  require("experiment.sample_every", experiment.sample_every > 0, "must be > 0 s",
          experiment.sample_every);
  if (good({"experiment.sample_every", "experiment.duration"}))
    require("experiment.sample_every", experiment.sample_every <= 0.5 * experiment.duration,
            "must be <= half of experiment.duration = " + format_double(experiment.duration) +
                " s (at least two averaged snapshots)",
            experiment.sample_every);
  require("experiment.fluidize_velocity",
          experiment.fluidize_velocity > 0 && experiment.fluidize_velocity <= kMaxInletVelocity,
          "must be in (0, " + max_u + "] m/s", experiment.fluidize_velocity);
  require("experiment.fluidize_time", experiment.fluidize_time >= 0, "must be >= 0 s",
          experiment.fluidize_time);
  require("experiment.umf_skip", experiment.umf_skip >= 0, "must be >= 0 s", experiment.umf_skip);
  if (good({"experiment.umf_hold", "experiment.umf_skip"}))
    require("experiment.umf_hold", experiment.umf_hold > experiment.umf_skip,
            "must be > experiment.umf_skip = " + format_double(experiment.umf_skip) +
                " s (something left to average)",
            experiment.umf_hold);
  if (good({"output.every", "time.end"})) {
    require("output.every", setup.output.every <= setup.time.end,
            "must be <= time.end = " + format_double(setup.time.end) + " s", setup.output.every);
  }
  for (const auto& [path, every] :
       {std::pair<std::string_view, double>{"output.frame_every", setup.output.frame_every},
        {"output.vtk_every", setup.output.vtk_every}}) {
    if (good({path, "time.end"})) {
      require(path, every <= setup.time.end,
              "must be <= time.end = " + format_double(setup.time.end) + " s; 0 = none", every);
    }
  }
  if (good({"time.dt", "time.fidelity"})) {
    const bool fidelity_given = in.given("time.fidelity");
    if (setup.time.dt > 0 && !fidelity_given) setup.time.fidelity = Fidelity::custom;
    if (setup.time.fidelity == Fidelity::custom) {
      require("time.dt", setup.time.dt > 0, "time.fidelity = \"custom\" needs time.dt > 0 s",
              setup.time.dt);
    } else if (setup.time.dt > 0) {
      require(
          "time.dt", false,
          "conflicts with time.fidelity = " + quote(name_of(kFidelityNames, setup.time.fidelity)) +
              ", which chooses dt itself; remove one of them, or set time.fidelity = "
              "\"custom\"",
          setup.time.dt);
    }
  }

  // Rules on the derived numbers, only when every value they use was accepted.
  if (!good({"particles.count", "particles.diameter", "particles.density", "contact.stiffness",
             "contact.restitution", "contact.poisson", "contact.wall_restitution", "gas.density",
             "column.width", "column.depth", "column.height", "column.angle_deg", "time.dt",
             "time.fidelity"})) {
    return;
  }
  Case trial = setup;
  derive(trial);
  const Derived& d = trial.derived;
  if (d.dt > d.stability_limit) {
    const std::string limit = format_sig(d.stability_limit, 2);
    const std::string suggestion = format_sig(floor_two_digits(d.stability_limit), 2);
    if (setup.time.fidelity == Fidelity::custom) {
      in.problem("time.dt", format_sig(d.dt, 3) + " s is above the stability limit " + limit +
                                " s of this contact law in a packed bed; use <= " + suggestion +
                                " s or time.fidelity = \"resolved\" (and no time.dt)");
    } else {
      in.problem("time.fidelity",
                 quote(name_of(kFidelityNames, setup.time.fidelity)) + " uses dt = " +
                     format_sig(d.dt, 3) + " s, above the stability limit " + limit +
                     " s of this contact law in a packed bed; use time.fidelity = \"resolved\", "
                     "a softer contact.stiffness, or time.dt <= " +
                     suggestion + " s");
    }
  }
  // Frames and ParaView files at most once per step.
  const std::string step_in_use =
      "the time step dt = " + format_sig(d.dt, 3) + " s (" +
      (setup.time.fidelity == Fidelity::custom
           ? std::string("time.dt")
           : "time.fidelity = " + quote(name_of(kFidelityNames, setup.time.fidelity))) +
      ")";
  for (const auto& [path, every] :
       {std::pair<std::string_view, double>{"output.frame_every", setup.output.frame_every},
        {"output.vtk_every", setup.output.vtk_every}}) {
    if (every > 0 && every < d.dt && !in.bad(path)) {
      in.problem(path,
                 "is shorter than " + step_in_use + "; raise " + std::string(path) +
                     " to at least dt = " + format_sig(ceil_two_digits(d.dt), 2) +
                     " s (or 0 for none)",
                 in.got(path, every));
    }
  }
  if (d.expected_bed_height >= column.height) {
    in.problem(
        "particles.count",
        "the settled bed (solid fraction 0.60) would be " + format_sig(d.expected_bed_height, 3) +
            " m high, which does not fit below column.height = " + format_double(column.height) +
            " m; lower particles.count or raise column.height",
        std::to_string(particles.count));
  } else if (!in.bad("fill.packing_fraction")) {
    const double cloud =
        particles.count * d.particle_volume / (column.width * column.depth * column.height);
    if (cloud > setup.fill.packing_fraction) {
      in.problem("fill.packing_fraction",
                 "the poured cloud of particles.count = " + std::to_string(particles.count) +
                     " particles would fill " + format_sig(cloud, 3) +
                     " of the column, more than fill.packing_fraction allows; lower "
                     "particles.count, raise column.height or raise fill.packing_fraction (<= "
                     "0.35)",
                 in.got("fill.packing_fraction", setup.fill.packing_fraction));
    }
  }
}

// --- load_case ---

Case load_text(const std::string& text, const std::string& source,
               const std::vector<std::string>& overrides) {
  std::vector<std::string> problems;
  toml::table root;
  try {
    root = toml::parse(text, std::string_view(source));
  } catch (const toml::parse_error& error) {
    problems.push_back("case file: line " + std::to_string(error.source().begin.line) +
                       ", column " + std::to_string(error.source().begin.column) + ": " +
                       std::string(error.description()));
  }
  const bool parsed = problems.empty();
  apply_overrides(root, overrides, problems);
  if (!parsed) throw CaseError(std::move(problems));

  Case setup;
  setup.source = source;
  CaseReader in(root);
  in.check_names();
  read_values(in, setup);
  validate(in, setup);
  problems.insert(problems.end(), in.problems.begin(), in.problems.end());
  if (!problems.empty()) throw CaseError(std::move(problems));
  derive(setup);
  return setup;
}

// Model.md section 2: the damping ratio that gives restitution e for a linear spring-dashpot.
double damping_ratio(double restitution) {
  const double log_e = std::log(restitution);
  return -log_e / std::sqrt(std::numbers::pi * std::numbers::pi + log_e * log_e);
}

// Duration of a linear spring-dashpot contact, t_c = pi / sqrt(k/m - (eta/2m)^2).
double contact_time(double stiffness, double mass, double eta) {
  const double damped = stiffness / mass - (eta / (2 * mass)) * (eta / (2 * mass));
  return std::numbers::pi / std::sqrt(damped);
}

// Contacts of a particle in a packed bed, for the packed-bed stability limit.
constexpr double kPackedNeighbours = 6.0;

// Largest stable step of velocity Verlet on a damped oscillator: 2 (sqrt(1 + zeta^2) - zeta) /
// omega_n.
double stability_limit(double zeta, double omega_n) {
  return 2 * (std::sqrt(1 + zeta * zeta) - zeta) / omega_n;
}

// The u_mf correlations live in sim/analysis.cpp (ergun_umf, wen_yu_umf); derive() also runs on
// cases that failed validation, where they refuse the inputs: the Derived value is then 0.
template <class Correlation>
double umf_or_zero(Correlation correlation) {
  try {
    return correlation();
  } catch (const std::invalid_argument&) {
    return 0;
  }
}

// C_D Re of a single sphere: Schiller-Naumann up to Re = 1000, the constant `newton` above
// (model.md section 3). Written as C_D Re so that Re = 0 is harmless.
double drag_coefficient_times_re(double re, double newton) {
  return re <= 1000 ? 24 * (1 + 0.15 * std::pow(re, 0.687)) : newton * re;
}

// Terminal velocity of a single sphere in still gas: the drag 0.5 C_D rho_g (pi d^2/4) U^2 =
// (pi/8) mu d U (C_D Re) balances the weight less buoyancy (rho_p - rho_g) (pi d^3/6) g. Found by
// bisection: C_D >= 0.43 everywhere (Schiller-Naumann falls to 0.439 at Re = 1000), so the drag at
// C_D = 0.4's terminal velocity already exceeds the weight.
double terminal_velocity(double delta_rho, double rho_g, double mu, double diameter, double g,
                         double newton) {
  if (!(delta_rho > 0 && rho_g > 0 && mu > 0 && diameter > 0 && g > 0)) return 0;
  const double weight = delta_rho * std::numbers::pi * diameter * diameter * diameter / 6 * g;
  const auto drag = [&](double u) {
    const double re = rho_g * u * diameter / mu;
    return std::numbers::pi / 8 * mu * diameter * u * drag_coefficient_times_re(re, newton);
  };
  double low = 0;
  double high = std::sqrt(4 * delta_rho * g * diameter / (3 * 0.4 * rho_g));
  for (int i = 0; i < 200 && high - low > 1e-15 * high; ++i) {
    const double middle = 0.5 * (low + high);
    (drag(middle) < weight ? low : high) = middle;
  }
  return 0.5 * (low + high);
}

// C_D of a sphere above Re = 1000 for the drag law (model.md section 3).
double newton_drag_coefficient(DragModel drag) { return drag == DragModel::seed ? 0.43 : 0.44; }

}  // namespace

// --- Names of the output choices ---

std::string_view name_of(ColourMode mode) { return name_of(kColourNames, mode); }
std::string_view name_of(ViewMode mode) { return name_of(kViewNames, mode); }
std::string_view name_of(RenderBackend backend) { return name_of(kBackendNames, backend); }
std::string_view name_of(VtkCompression compression) {
  return name_of(kCompressionNames, compression);
}

// --- inlet_velocity ---

double inlet_velocity(const InletConfig& inlet, double t) {
  const std::vector<InletPoint>& points = inlet.schedule;
  if (points.empty()) return inlet.velocity;
  // The first point later than t; at a step (equal times) that skips to the later point.
  const auto next = std::upper_bound(points.begin(), points.end(), t,
                                     [](double time, const InletPoint& p) { return time < p.t; });
  if (next == points.begin()) return points.front().u;
  if (next == points.end()) return points.back().u;
  const InletPoint& before = *(next - 1);
  return before.u + (next->u - before.u) * (t - before.t) / (next->t - before.t);
}

// --- CaseError ---

CaseError::CaseError(std::vector<std::string> problems)
    : std::runtime_error(join(problems)), problems_(std::move(problems)) {}

Case load_case(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
  std::error_code ignored;
  std::ifstream file(path, std::ios::binary);
  if (!file || std::filesystem::is_directory(path, ignored)) {
    throw CaseError({path.string() + ": cannot open case file"});
  }
  std::ostringstream text;
  text << file.rdbuf();
  return load_text(text.str(), path.string(), overrides);
}

Case load_case_string(const std::string& toml_text, const std::vector<std::string>& overrides) {
  return load_text(toml_text, "<string>", overrides);
}

// --- derive ---

// Model.md section 2. Also resolves wall_restitution/wall_friction < 0 to the particle-particle
// values, so the code reading the Case never sees the "same as" marker.
void derive(Case& setup) {
  ContactConfig& contact = setup.contact;
  if (contact.wall_restitution < 0) contact.wall_restitution = contact.restitution;
  if (contact.wall_friction < 0) contact.wall_friction = contact.friction;

  Derived& d = setup.derived;
  const double diameter = setup.particles.diameter;
  const double radius = diameter / 2;
  const double k_n = contact.stiffness;
  d.particle_volume = std::numbers::pi * diameter * diameter * diameter / 6;
  d.particle_mass = setup.particles.density * d.particle_volume;
  d.moment_of_inertia = 0.4 * d.particle_mass * radius * radius;
  d.reduced_mass_pp = d.particle_mass / 2;
  d.zeta_pp = damping_ratio(contact.restitution);
  d.zeta_pw = damping_ratio(contact.wall_restitution);
  d.eta_n_pp = 2 * d.zeta_pp * std::sqrt(d.reduced_mass_pp * k_n);
  d.eta_n_pw = 2 * d.zeta_pw * std::sqrt(d.particle_mass * k_n);
  d.k_t = 2 * (1 - contact.poisson) / (2 - contact.poisson) * k_n;
  d.contact_time_pp = contact_time(k_n, d.reduced_mass_pp, d.eta_n_pp);
  d.contact_time_pw = contact_time(k_n, d.particle_mass, d.eta_n_pw);
  d.tsuji_dt = 2 * std::numbers::pi * std::sqrt(d.particle_mass / k_n) / 10;
  switch (setup.time.fidelity) {
    case Fidelity::seed:
      d.dt = kSeedDt;
      break;
    case Fidelity::resolved:
      d.dt = d.contact_time_pp / kResolvedStepsPerContact;
      break;
    case Fidelity::custom:
      d.dt = setup.time.dt;
      break;
  }
  // One pair (model.md section 2) and, stricter, a particle pressed by kPackedNeighbours
  // neighbours in a packed bed (omega^2 = Z k_n / m): at the pair limit a settled bed blows up
  // (measured at dt 2e-4 s: k_n 2500 N/m and up blow up, 1200 N/m settles; Z = 6 puts the limit at
  // 1410 N/m for the defaults).
  d.stability_limit_pair = std::min(stability_limit(d.zeta_pp, std::sqrt(k_n / d.reduced_mass_pp)),
                                    stability_limit(d.zeta_pw, std::sqrt(k_n / d.particle_mass)));
  d.stability_limit =
      std::min(d.stability_limit_pair,
               stability_limit(d.zeta_pp, std::sqrt(kPackedNeighbours * k_n / d.particle_mass)));
  d.steps_per_contact = d.dt > 0 ? d.contact_time_pp / d.dt : 0;

  const double base_area = setup.column.width * setup.column.depth;
  const double solid_volume = setup.particles.count * d.particle_volume;
  const double theta = setup.column.angle_deg * std::numbers::pi / 180;
  d.expected_bed_height = solid_volume / (kSettledSolidFraction * base_area);
  d.bed_weight_per_area = solid_volume * (setup.particles.density - setup.gas.density) * kGravity *
                          std::cos(theta) / base_area;

  // Gas (model.md sections 3 and 6). A gas.cell_size > 0 chooses the grid.
  GasConfig& gas = setup.gas;
  if (gas.cell_size > 0 && std::isfinite(gas.cell_size)) {
    constexpr double kMostCells = 1e9;  // validation allows 2000; this only keeps an int an int
    gas.cells_y =
        static_cast<int>(std::min(cell_count(setup.column.width, gas.cell_size), kMostCells));
    gas.cells_z =
        static_cast<int>(std::min(cell_count(setup.column.height, gas.cell_size), kMostCells));
  }
  d.gas_cell_y = gas.cells_y > 0 ? setup.column.width / gas.cells_y : 0;
  d.gas_cell_z = gas.cells_z > 0 ? setup.column.height / gas.cells_z : 0;
  const double delta_rho = setup.particles.density - gas.density;
  const BedMaterial material{diameter, setup.particles.density, gas.density, gas.viscosity};
  d.umf_ergun = umf_or_zero([&] { return ergun_umf(material, kEpsMf, kGravity); });
  d.umf_ergun_tilted =
      umf_or_zero([&] { return ergun_umf(material, kEpsMf, kGravity * std::cos(theta)); });
  d.umf_wen_yu = umf_or_zero([&] { return wen_yu_umf(material, kGravity); });
  d.terminal_velocity = terminal_velocity(delta_rho, gas.density, gas.viscosity, diameter, kGravity,
                                          newton_drag_coefficient(gas.drag));
}

// --- to_toml ---

std::string to_toml(const Case& setup) {
  std::ostringstream out;
  const auto line = [&out](std::string_view key, const std::string& value,
                           std::string_view comment) {
    std::string assignment = std::string(key) + " = " + value;
    if (assignment.size() >= 32) assignment += "  ";  // a long value still gets its gap
    out << std::left << std::setw(32) << assignment << "# " << comment << '\n';
  };
  const auto number = [](double value) { return format_double(value); };
  const auto text = [](std::string_view value) { return quote(value); };

  const ColumnConfig& column = setup.column;
  const ParticlesConfig& particles = setup.particles;
  const ContactConfig& contact = setup.contact;
  out << "# FluidBed case as resolved by sim::to_toml: every key, the value in use, SI units.\n";
  out << "\n[column]\n";
  line("width", number(column.width), "m, W, along Y (Y = 0 is the upper wall when tilted)");
  line("depth", number(column.depth), "m, D, along X (the thin direction)");
  line("height", number(column.height), "m, H, along Z (Z = 0 is the gas distributor)");
  line("angle_deg", number(column.angle_deg), "degrees from vertical, 0..90");
  out << "\n[particles]\n";
  line("count", std::to_string(particles.count), "-");
  line("diameter", number(particles.diameter), "m");
  line("density", number(particles.density), "kg/m^3");
  line("seed", std::to_string(particles.seed), "-, random seed of the pouring");
  line("tracer", text(name_of(kTracerNames, particles.tracer)), "lower_upper | left_right | none");
  out << "\n[contact]\n";
  line("stiffness", number(contact.stiffness), "N/m, k_n (linear spring)");
  line("restitution", number(contact.restitution), "-, particle-particle");
  line("friction", number(contact.friction), "-, particle-particle");
  line("poisson", number(contact.poisson), "-, k_t = 2(1-nu)/(2-nu) k_n");
  line("wall_restitution", number(contact.wall_restitution), "-, < 0: same as restitution");
  line("wall_friction", number(contact.wall_friction), "-, < 0: same as friction");
  line("tangential_damping", text(name_of(kDampingNames, contact.tangential_damping)),
       "mindlin | normal");
  line("clamp_normal", contact.clamp_normal ? "true" : "false", "no attractive normal force");
  const GasConfig& gas = setup.gas;
  out << "\n[gas]\n";
  line("model", text(name_of(kGasModelNames, gas.model)), "none (DEM only) | coupled");
  line("density", number(gas.density), "kg/m^3");
  line("viscosity", number(gas.viscosity), "Pa s");
  line("cells", "[" + std::to_string(gas.cells_y) + ", " + std::to_string(gas.cells_z) + "]",
       "-, [ny across W, nz along H]");
  // A cell_size given at load has been resolved into cells; writing both would conflict.
  line("cell_size", number(0.0), "m; 0 = use cells (a size given was resolved into cells)");
  line("drag", text(name_of(kDragNames, gas.drag)), "seed | gidaspow | gidaspow-smooth");
  line("eps_floor", number(gas.eps_floor), "-, lowest void fraction the solver sees");
  out << "\n[inlet]\n";
  if (setup.inlet.schedule.empty()) {
    line("velocity", number(setup.inlet.velocity), "m/s, superficial gas velocity");
    line("schedule", "[]", "[[t s, U m/s], ...]; empty: constant velocity");
  } else {
    out << "# velocity: not used, the schedule sets U(t)\n";
    std::string points = "[";
    for (const InletPoint& point : setup.inlet.schedule) {
      points += points.size() > 1 ? ", " : "";
      points += "[" + number(point.t) + ", " + number(point.u) + "]";
    }
    line("schedule", points + "]", "[[t s, U m/s], ...], piecewise linear");
  }
  out << "\n[time]\n";
  const bool custom = setup.time.fidelity == Fidelity::custom;
  line("fidelity", text(name_of(kFidelityNames, setup.time.fidelity)), "seed | resolved | custom");
  line("dt", number(custom ? setup.time.dt : 0.0), "s; 0 = chosen by fidelity");
  line("end", number(setup.time.end), "s of simulated time after settling");
  line("gas_every", std::to_string(setup.time.gas_every), "-, DEM steps per gas step");
  out << "\n[fill]\n";
  line("packing_fraction", number(setup.fill.packing_fraction), "-, poured cloud, 0.05..0.35");
  line("max_time", number(setup.fill.max_time), "s, give up settling after this");
  line("rest_velocity", number(setup.fill.rest_velocity), "m/s, settled below this rms speed");
  line("max_velocity", number(setup.fill.max_velocity), "m/s, ... and no particle faster");
  out << "\n[numerics]\n";
  line("skin", number(setup.numerics.skin), "-, neighbour-list skin in diameters");
  line("threads", std::to_string(setup.numerics.threads), "-, OpenMP threads; 0 = all");
  out << "\n[output]\n";
  const OutputConfig& output = setup.output;
  line("every", number(output.every), "s of simulated time between outputs");
  line("frame_every", number(output.frame_every), "s between rendered frames (PNG); 0 = none");
  line("vtk_every", number(output.vtk_every), "s between ParaView files (.vtp/.vti); 0 = none");
  line("resolution",
       "[" + std::to_string(output.width) + ", " + std::to_string(output.height) + "]",
       "pixels, [width, height], each 16..7680");
  line("colour_by", text(name_of(kColourNames, output.colour_by)),
       "group | speed | vertical_velocity");
  line("view", text(name_of(kViewNames, output.view)),
       "lab (tilted, gravity down) | column (upright)");
  line("voidage_map", output.voidage_map ? "true" : "false", "void-fraction map beside the bed");
  line("bubble_eps", number(output.bubble_eps), "-, void fraction of bubble outlines; 0 = none");
  line("movie", output.movie ? "true" : "false", "frames -> movie.mp4 (ffmpeg, if installed)");
  line("movie_fps", std::to_string(output.movie_fps), "frames per second of the movie, 1..120");
  line("backend", text(name_of(kBackendNames, output.backend)), "osmesa | egl (headless GL)");
  line("vtk_compression", text(name_of(kCompressionNames, output.vtk_compression)),
       "zlib | lz4 | none");
  const ExperimentConfig& experiment = setup.experiment;
  const auto list = [&number](const std::vector<double>& values) {
    std::string written = "[";
    for (std::size_t i = 0; i < values.size(); ++i) written += (i ? ", " : "") + number(values[i]);
    return written + "]";
  };
  out << "\n[experiment]\n";
  line("angles", list(experiment.angles), "degrees, the angles swept");
  line("velocity", number(experiment.velocity), "m/s, runs at the bubbling velocity");
  line("warmup", number(experiment.warmup), "s after the gas goes on, not time-averaged");
  line("duration", number(experiment.duration), "s time-averaged after that");
  line("sample_every", number(experiment.sample_every), "s between analysed snapshots");
  line("seeds", std::to_string(experiment.seeds), "-, pourings per angle for mixing");
  line("fluidize_velocity", number(experiment.fluidize_velocity), "m/s, u_mf sweep start");
  line("fluidize_time", number(experiment.fluidize_time), "s at that velocity");
  line("umf_levels", list(experiment.umf_levels), "m/s, held from high to low");
  line("umf_hold", number(experiment.umf_hold), "s each level is held");
  line("umf_skip", number(experiment.umf_skip), "s of each level discarded");
  return out.str();
}

// --- describe_derived ---

std::string describe_derived(const Case& setup) {
  Case resolved = setup;
  derive(resolved);
  const Derived& d = resolved.derived;
  std::ostringstream out;
  const auto row = [&out](std::string_view label, std::string_view symbol, const std::string& value,
                          std::string_view unit, std::string_view note = {}) {
    out << "  " << std::left << std::setw(26) << label << std::setw(10) << symbol << std::right
        << std::setw(11) << value << "  " << std::left;
    if (note.empty()) {
      out << unit << '\n';
    } else {
      out << std::setw(8) << unit << "  " << note << '\n';
    }
  };
  const auto v = [](double value) { return format_sig(value, 4); };

  out << "Derived numbers (model.md section 2)\n";
  row("particle volume", "V_p", v(d.particle_volume), "m^3", "pi d^3 / 6");
  row("particle mass", "m", v(d.particle_mass), "kg");
  row("moment of inertia", "I", v(d.moment_of_inertia), "kg m^2", "2/5 m r^2");
  row("reduced mass p-p", "m*", v(d.reduced_mass_pp), "kg", "m / 2");
  row("tangential stiffness", "k_t", v(d.k_t), "N/m", "2(1-nu)/(2-nu) k_n");
  row("damping ratio p-p", "zeta_pp", v(d.zeta_pp), "-");
  row("damping ratio p-w", "zeta_pw", v(d.zeta_pw), "-");
  row("normal dashpot p-p", "eta_n_pp", v(d.eta_n_pp), "N s/m");
  row("normal dashpot p-w", "eta_n_pw", v(d.eta_n_pw), "N s/m");
  row("contact time p-p", "t_c_pp", v(d.contact_time_pp), "s");
  row("contact time p-w", "t_c_pw", v(d.contact_time_pw), "s");
  row("Tsuji step T/10", "T/10", v(d.tsuji_dt), "s", "2 pi sqrt(m/k_n) / 10");
  row("time step in use", "dt", v(d.dt), "s",
      "fidelity \"" + std::string(name_of(kFidelityNames, resolved.time.fidelity)) + "\"");
  row("dt / t_c_pp", "", v(d.contact_time_pp > 0 ? d.dt / d.contact_time_pp : 0), "-",
      v(d.steps_per_contact) + " steps per p-p contact");
  row("stability limit", "dt_max", v(d.stability_limit), "s",
      "packed bed (6 contacts); margin dt_max / dt = " +
          v(d.dt > 0 ? d.stability_limit / d.dt : 0));
  row("  one pair", "", v(d.stability_limit_pair), "s", "model.md section 2");
  row("expected bed height", "h_bed", v(d.expected_bed_height), "m", "at solid fraction 0.60");
  row("bed weight per area", "dP", v(d.bed_weight_per_area / 1000), "kPa",
      "fluidized plateau at " + format_sig(resolved.column.angle_deg, 3) + " deg");

  const GasConfig& gas = resolved.gas;
  const double diameter = resolved.particles.diameter;
  out << "\nGas (model.md section 3)\n";
  if (gas.model == GasModel::none) {
    out << "  gas.model = \"none\": DEM only, no gas is solved; the numbers below are for "
           "reference\n";
  }
  row("gas model", "", std::string(name_of(kGasModelNames, gas.model)), "",
      "drag \"" + std::string(name_of(kDragNames, gas.drag)) + "\", eps floor " + v(gas.eps_floor));
  row("grid", "ny x nz", std::to_string(gas.cells_y) + " x " + std::to_string(gas.cells_z), "-");
  const auto per_particle = [&](double cell) {
    return diameter > 0 ? "= " + format_sig(cell / diameter, 3) + " d_p" : std::string();
  };
  row("cell size across W", "dy", v(d.gas_cell_y * 1000), "mm", per_particle(d.gas_cell_y));
  row("cell size along H", "dz", v(d.gas_cell_z * 1000), "mm", per_particle(d.gas_cell_z));
  row("u_mf Ergun", "u_mf", v(d.umf_ergun), "m/s", "eps_mf 0.45, g");
  row("u_mf Ergun tilted", "u_mf_t", v(d.umf_ergun_tilted), "m/s",
      "eps_mf 0.45, g cos(" + format_sig(resolved.column.angle_deg, 3) + " deg)");
  row("u_mf Wen-Yu", "u_mf_WY", v(d.umf_wen_yu), "m/s", "C1 = 33.7, C2 = 0.0408");
  const double re_t =
      gas.viscosity > 0 ? gas.density * d.terminal_velocity * diameter / gas.viscosity : 0;
  row("terminal velocity", "u_t", v(d.terminal_velocity), "m/s",
      "single sphere, C_D " + format_sig(newton_drag_coefficient(gas.drag), 2) +
          " above Re 1000; Re = " + format_sig(re_t, 3));
  const InletConfig& inlet = resolved.inlet;
  if (inlet.schedule.empty()) {
    row("inlet velocity", "U", v(inlet.velocity), "m/s",
        d.umf_ergun > 0 && inlet.velocity > 0
            ? "= " + format_sig(inlet.velocity / d.umf_ergun, 3) + " u_mf (Ergun)"
            : std::string());
  } else {
    const auto [low, high] =
        std::minmax_element(inlet.schedule.begin(), inlet.schedule.end(),
                            [](const InletPoint& a, const InletPoint& b) { return a.u < b.u; });
    row("inlet velocity", "U(t)", v(low->u) + ".." + v(high->u), "m/s",
        "schedule of " + std::to_string(inlet.schedule.size()) +
            (inlet.schedule.size() == 1 ? " point" : " points") +
            " to t = " + v(inlet.schedule.back().t) + " s");
  }
  row("gas time step", "dt_gas", v(d.dt * resolved.time.gas_every), "s",
      "every " + std::to_string(resolved.time.gas_every) + " DEM step" +
          (resolved.time.gas_every == 1 ? "" : "s"));
  return out.str();
}

}  // namespace sim
