// The layout of the UI's window as data: assets/ui/layout.toml (the build carries the shipped
// file as its default; an installed or edited copy is read at start). GL-free.
#pragma once

#include <string>
#include <string_view>

namespace app {

struct UiLayout {
  float panel_width = 0;    // px, the control panel on the right
  float status_height = 0;  // px, the status line along the bottom
  std::string font;         // a TrueType file; "" = assets/fonts/ui.ttf, else DejaVu Sans
  float font_size_at_720 = 0, font_size_min = 0, font_size_max = 0;  // px

  // The font size for a window `height` pixels high.
  float font_size(int height) const;
};

// A layout file's text; throws std::invalid_argument naming `source`, the key and the fix.
UiLayout parse_ui_layout(std::string_view toml_text, const std::string& source);

// The shipped assets/ui/layout.toml as built.
std::string_view default_ui_layout_toml();

// assets/ui/layout.toml where app::find_data finds it, else the built-in copy. Throws as
// parse_ui_layout (the caller reports it as a bad data file).
UiLayout load_ui_layout();

}  // namespace app
