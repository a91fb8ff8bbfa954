#include "app/ui/layout.h"

#include "render/data_file.h"

#include "app/run/data_paths.h"

#include <algorithm>
#include <stdexcept>

namespace app {

namespace {

float pixels(const toml::table& root, const std::string& source, const char* key, double low,
             double high) {
  const std::optional<double> v = root.at_path(key).value<double>();
  if (!v) render::refuse_data(source, key, "missing: a number of pixels");
  if (!(*v >= low && *v <= high))
    render::refuse_data(source, key,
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
  const toml::table root = render::parse_data_toml(toml_text, source);
  UiLayout l;
  l.panel_width = pixels(root, source, "window.panel_width", 200, 2000);
  l.status_height = pixels(root, source, "window.status_height", 16, 200);
  l.font_size_at_720 = pixels(root, source, "font.size_at_720", 6, 100);
  l.font_size_min = pixels(root, source, "font.min", 6, 100);
  l.font_size_max = pixels(root, source, "font.max", 6, 100);
  if (l.font_size_min > l.font_size_max)
    render::refuse_data(source, "font.min", "must be <= font.max");
  const std::optional<std::string> font = root.at_path("font.file").value<std::string>();
  if (!font)
    render::refuse_data(source, "font.file", "missing: a TrueType file, or \"\" for the default");
  l.font = *font;
  return l;
}

UiLayout load_ui_layout() {
  const std::filesystem::path file = find_data("assets/ui/layout.toml");
  if (file.empty())
    return parse_ui_layout(default_ui_layout_toml(), "assets/ui/layout.toml (built in)");
  return parse_ui_layout(render::read_data_file(file), file.string());
}

}  // namespace app
