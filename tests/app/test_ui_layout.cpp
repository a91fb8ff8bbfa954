// The UI's layout is data (assets/ui/layout.toml): the shipped file is the built-in default and the
// one found at start, its font size follows the window's height within its bounds, and a bad file
// is refused with the key named.
#include "render/data_file.h"

#include "app/ui/layout.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace {

std::string refused(const std::string& text) {
  try {
    app::parse_ui_layout(text, "layout.toml");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

TEST(UiLayout, TheShippedFileIsTheDefaultAndIsFound) {
  EXPECT_EQ(render::read_data_file(std::string(FLUIDBED_SOURCE_DIR) + "/assets/ui/layout.toml"),
            std::string(app::default_ui_layout_toml()));
  const app::UiLayout l = app::load_ui_layout();
  EXPECT_EQ(l.panel_width, 420.0f);
  EXPECT_EQ(l.status_height, 24.0f);
  EXPECT_EQ(l.font, "");
  EXPECT_EQ(l.font_size(720), 15.0f);
  EXPECT_EQ(l.font_size(1080), 22.0f);  // 15 * 1.5 = 22.5, capped at max
  EXPECT_EQ(l.font_size(360), 13.0f);   // 7.5, raised to min
}

TEST(UiLayout, BadFilesAreRefusedWithTheKey) {
  const std::string good(app::default_ui_layout_toml());
  std::string narrow = good;
  narrow.replace(narrow.find("panel_width = 420"), 17, "panel_width = 42");
  EXPECT_EQ(refused(narrow), "layout.toml: window.panel_width: must be in [200, 2000] pixels");
  std::string no_font = good;
  no_font.replace(no_font.find("file = \"\""), 9, "");
  EXPECT_EQ(refused(no_font),
            "layout.toml: font.file: missing: a TrueType file, or \"\" for the default");
  std::string upside = good;
  upside.replace(upside.find("min = 13.0"), 10, "min = 30.0");
  EXPECT_EQ(refused(upside), "layout.toml: font.min: must be <= font.max");
  EXPECT_NE(refused("[window\n").find("layout.toml: line 1"), std::string::npos);
}

}  // namespace
