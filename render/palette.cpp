#include "render/palette.h"

#include "render/data_file.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace render {

namespace {

std::vector<Rgb> read_colours(const toml::table& root, const std::string& source,
                              const std::string& table, const char* list, std::size_t at_least) {
  const std::string key = table + "." + list;
  const toml::array* colours = root.at_path(key).as_array();
  if (colours == nullptr) refuse_data(source, key, "missing: a list of [red, green, blue] colours");
  if (colours->size() < at_least)
    refuse_data(source, key, "needs at least " + std::to_string(at_least) + " colours");
  std::vector<Rgb> out;
  for (std::size_t i = 0; i < colours->size(); ++i) {
    const std::string at = key + "[" + std::to_string(i) + "]";
    const toml::array* c = colours->get(i)->as_array();
    if (c == nullptr || c->size() != 3) refuse_data(source, at, "must be [red, green, blue]");
    Rgb rgb;
    for (std::size_t k = 0; k < 3; ++k) {
      const std::optional<double> v = c->get(k)->value<double>();
      if (!v || !(*v >= 0.0 && *v <= 1.0))
        refuse_data(source, at, "each of red, green, blue must be a number in [0, 1]");
      rgb[k] = static_cast<float>(*v);
    }
    out.push_back(rgb);
  }
  return out;
}

// Piecewise-linear through equally spaced stops, s in [0, 1].
Rgb through(const std::vector<Rgb>& stops, double s) {
  const std::size_t n = stops.size();
  const double x = s * static_cast<double>(n - 1);
  const auto i = std::min(static_cast<std::size_t>(x), n - 2);
  const auto w = static_cast<float>(x - static_cast<double>(i));
  Rgb c;
  for (std::size_t k = 0; k < 3; ++k) c[k] = stops[i][k] * (1 - w) + stops[i + 1][k] * w;
  return c;
}

double finite_or_zero(double t) { return std::isfinite(t) ? t : 0.0; }

// Set by use_palette() before any thread draws; read-only afterwards.
std::unique_ptr<const Palette>& replaced() {
  static std::unique_ptr<const Palette> p;
  return p;
}

}  // namespace

Palette parse_palette(std::string_view toml_text, const std::string& source) {
  const toml::table root = parse_data_toml(toml_text, source);
  Palette p;
  p.groups = read_colours(root, source, "groups", "colours", 1);
  p.void_fraction = read_colours(root, source, "void_fraction", "stops", 2);
  p.speed = read_colours(root, source, "speed", "stops", 2);
  p.vertical_velocity = read_colours(root, source, "vertical_velocity", "stops", 2);
  return p;
}

const Palette& palette() {
  if (const std::unique_ptr<const Palette>& p = replaced()) return *p;
  // A magic static: parsed once, safely from any thread.
  static const Palette built_in =
      parse_palette(default_palette_toml(), "assets/palettes/palettes.toml (built in)");
  return built_in;
}

void use_palette(Palette p) { replaced() = std::make_unique<const Palette>(std::move(p)); }

Rgb group_colour(std::int32_t group) {
  const std::vector<Rgb>& g = palette().groups;
  const auto n = static_cast<std::int64_t>(g.size());
  return g[static_cast<std::size_t>(((group % n) + n) % n)];
}

Rgb sequential_colour(double t) {
  return through(palette().void_fraction, std::clamp(finite_or_zero(t), 0.0, 1.0));
}

Rgb speed_colour(double t) {
  return through(palette().speed, std::clamp(finite_or_zero(t), 0.0, 1.0));
}

Rgb diverging_colour(double t) {
  return through(palette().vertical_velocity,
                 (std::clamp(finite_or_zero(t), -1.0, 1.0) + 1.0) * 0.5);
}

}  // namespace render
