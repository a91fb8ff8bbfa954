// Colours: tracer groups are told apart, the sequential map runs dark to light.
#include "render/data_file.h"
#include "render/palette.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

double luminance(const render::Rgb& c) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; }

TEST(Palette, FirstEightGroupsAreDistinct) {
  for (int a = 0; a < 8; ++a)
    for (int b = a + 1; b < 8; ++b) {
      const render::Rgb ca = render::group_colour(a), cb = render::group_colour(b);
      const double d = std::hypot(ca[0] - cb[0], ca[1] - cb[1], ca[2] - cb[2]);
      EXPECT_GT(d, 0.15) << "groups " << a << " and "
                         << b;  // visibly different, not just off-by-one
    }
}

TEST(Palette, GroupsWrapAndNegativeGroupsAreValid) {
  EXPECT_EQ(render::group_colour(9), render::group_colour(1));
  EXPECT_EQ(render::group_colour(-1), render::group_colour(7));
}

TEST(Palette, SequentialMapIsMonotoneInLuminanceAndClamped) {
  double prev = -1;
  for (int k = 0; k <= 100; ++k) {
    const double l = luminance(render::sequential_colour(k / 100.0));
    EXPECT_GT(l, prev) << "at t = " << k / 100.0;
    prev = l;
  }
  EXPECT_EQ(render::sequential_colour(-3.0), render::sequential_colour(0.0));
  EXPECT_EQ(render::sequential_colour(7.0), render::sequential_colour(1.0));
  EXPECT_EQ(render::sequential_colour(NAN), render::sequential_colour(0.0));
}

TEST(Palette, TheSpeedMapIsMonotoneInLuminanceAndUnlikeTheVoidFractions) {
  double prev = -1, apart = 0;
  for (int k = 0; k <= 100; ++k) {
    const render::Rgb s = render::speed_colour(k / 100.0), v = render::sequential_colour(k / 100.0);
    EXPECT_GT(luminance(s), prev) << "at t = " << k / 100.0;
    prev = luminance(s);
    apart += std::hypot(s[0] - v[0], s[1] - v[1], s[2] - v[2]) / 101;
  }
  EXPECT_GT(apart, 0.25) << "speed and void fraction would read as one scale";
}

// The palette is data: the shipped file is what the build carries, its values are those drawn
// (Okabe-Ito orange for group 0), an edited palette replaces them, and a bad file is refused with
// the key named.
TEST(PaletteFile, TheShippedFileIsTheBuiltInPalette) {
  const std::string text =
      render::read_data_file(std::string(FLUIDBED_SOURCE_DIR) + "/assets/palettes/palettes.toml");
  EXPECT_EQ(text, std::string(render::default_palette_toml()));
  const render::Palette p = render::parse_palette(text, "palettes.toml");
  EXPECT_EQ(p.groups.size(), 8u);
  EXPECT_EQ(p.groups[0], (render::Rgb{0.902f, 0.624f, 0.000f}));
  EXPECT_EQ(render::group_colour(0), p.groups[0]);
  EXPECT_EQ(render::sequential_colour(1.0), p.void_fraction.back());
}

TEST(PaletteFile, AnEditedPaletteIsDrawn) {
  const render::Palette shipped = render::palette();
  render::Palette two = shipped;
  two.groups = {{1.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}};
  two.speed = {{0.0f, 0.0f, 0.0f}, {1.0f, 1.0f, 1.0f}};
  render::use_palette(two);
  EXPECT_EQ(render::group_colour(2), (render::Rgb{1.0f, 0.0f, 0.0f}));  // wraps after two
  EXPECT_EQ(render::speed_colour(0.5), (render::Rgb{0.5f, 0.5f, 0.5f}));
  render::use_palette(shipped);
  EXPECT_EQ(render::group_colour(2), shipped.groups[2]);
}

TEST(PaletteFile, BadFilesAreRefusedWithTheKey) {
  const std::string good(render::default_palette_toml());
  const auto refused = [](const std::string& text) {
    try {
      render::parse_palette(text, "my.toml");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  std::string bright = good;
  bright.replace(bright.find("[0.902, 0.624, 0.000]"), 21, "[1.902, 0.624, 0.000]");
  EXPECT_EQ(refused(bright),
            "my.toml: groups.colours[0]: each of red, green, blue must be a number in [0, 1]");
  std::string no_speed = good;
  no_speed.replace(no_speed.find("[speed]"), 7, "[speeds]");
  EXPECT_EQ(refused(no_speed),
            "my.toml: speed.stops: missing: a list of [red, green, blue] colours");
  EXPECT_EQ(refused("[groups]\ncolours = [[0, 0]]\n"),
            "my.toml: groups.colours[0]: must be [red, green, blue]");
  EXPECT_NE(refused("[groups\n").find("my.toml: line 1"), std::string::npos);
}

}  // namespace
