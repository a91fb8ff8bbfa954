#include "app/ui_layout.h"

#include "app/data_paths.h"

#include <toml++/toml.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace app {

namespace {

[[noreturn]] void refuse(const std::string& source, const std::string& key,
                         const std::string& what) {
  throw std::invalid_argument(source + ": " + key + ": " + what);
}

float pixels(const toml::table& root, const std::string& source, const char* key, double low,
             double high) {
  const std::optional<double> v = root.at_path(key).value<double>();
  if (!v) refuse(source, key, "missing: a number of pixels");
  if (!(*v >= low && *v <= high))
    refuse(source, key,
           "must be in [" + std::to_string(static_cast<int>(low)) + ", " +
               std::to_string(static_cast<int>(high)) + "] pixels");
  return static_cast<float>(*v);
}

}  // namespace

float UiLayout::font_size(int height) const {
  return std::clamp(font_size_at_720 * static_cast<float>(height) / 720.0f, font_size_min,
                    font_size_max);
}

UiLayout parse_ui_layout(std::string_view toml_text, const std::string& source) {
  toml::table root;
  try {
    root = toml::parse(toml_text, std::string_view(source));
  } catch (const toml::parse_error& e) {
    refuse(source, "line " + std::to_string(e.source().begin.line), std::string(e.description()));
  }
  UiLayout l;
  l.panel_width = pixels(root, source, "window.panel_width", 200, 2000);
  l.status_height = pixels(root, source, "window.status_height", 16, 200);
  l.font_size_at_720 = pixels(root, source, "font.size_at_720", 6, 100);
  l.font_size_min = pixels(root, source, "font.min", 6, 100);
  l.font_size_max = pixels(root, source, "font.max", 6, 100);
  if (l.font_size_min > l.font_size_max) refuse(source, "font.min", "must be <= font.max");
  const std::optional<std::string> font = root.at_path("font.file").value<std::string>();
  if (!font) refuse(source, "font.file", "missing: a TrueType file, or \"\" for the default");
  l.font = *font;
  return l;
}

UiLayout load_ui_layout() {
  const std::filesystem::path file = find_data("assets/ui/layout.toml");
  if (file.empty())
    return parse_ui_layout(default_ui_layout_toml(), "assets/ui/layout.toml (built in)");
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) refuse(file.string(), "file", "cannot be read");
  return parse_ui_layout(text.str(), file.string());
}

}  // namespace app
