// A frame's layout arithmetic (render/layout.h): round colour-bar labels, titles that never
// overlap, the legend's group names.
#include "render/layout.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace {

// The labels a colour bar with these ticks prints.
std::vector<std::string> labels(const render::BarTicks& t) {
  std::vector<std::string> out;
  for (int k = 0; k < t.count; ++k) {
    char text[32];
    std::snprintf(text, sizeof text, t.format.c_str(),
                  t.low + (t.high - t.low) * k / (t.count - 1));
    out.push_back(text);
  }
  return out;
}

TEST(Layout, TheVoidFractionBarIsLabelledEveryTenth) {
  EXPECT_EQ(labels(render::fixed_ticks(0.3, 1.0, 0.1)),
            (std::vector<std::string>{"0.3", "0.4", "0.5", "0.6", "0.7", "0.8", "0.9", "1.0"}));
}

TEST(Layout, VelocityBarsEndOnRoundValuesAtOrAboveTheirTop) {
  EXPECT_EQ(labels(render::velocity_ticks(0.47, false)),
            (std::vector<std::string>{"0.0", "0.1", "0.2", "0.3", "0.4", "0.5"}));
  EXPECT_EQ(labels(render::velocity_ticks(1.7, false)),
            (std::vector<std::string>{"0.0", "0.5", "1.0", "1.5", "2.0"}));
  EXPECT_EQ(labels(render::velocity_ticks(0.3, true)),
            (std::vector<std::string>{"-0.3", "-0.2", "-0.1", "0.0", "0.1", "0.2", "0.3"}));
  for (double top : {0.05, 0.13, 0.9, 3.3, 12.0}) {
    const render::BarTicks t = render::velocity_ticks(top, false);
    EXPECT_GE(t.high, top);
    EXPECT_LE(t.high, 1.4 * top + 1e-12) << "a bar far taller than its data wastes its colours";
  }
}

TEST(Layout, NiceStepsAreOneTwoTwoAndAHalfOrFiveTimesAPowerOfTen) {
  EXPECT_EQ(render::nice_step(0.11), 0.2);
  EXPECT_EQ(render::nice_step(0.2), 0.2);
  EXPECT_EQ(render::nice_step(2.1), 2.5);
  EXPECT_EQ(render::nice_step(3.0), 5.0);
  EXPECT_EQ(render::nice_step(7.0), 10.0);
  EXPECT_EQ(render::nice_step(0.0), 1.0);
}

TEST(Layout, TitlesUnderATiltedPairOfPanelsDoNotOverlap) {
  // The 30-degree frame at 1280x720: the panels' bottoms are 100 px apart, the titles 90 and
  // 180 px wide.
  const std::vector<double> c = render::spread_titles({{335, 90}, {435, 180}}, 12);
  EXPECT_EQ(c[0], 335);
  EXPECT_GE(c[1] - 90, c[0] + 45 + 12 - 1e-9);  // left edge of the second past the first
  // Apart already (0 degrees): each stays under its panel.
  const std::vector<double> upright = render::spread_titles({{330, 90}, {715, 180}}, 12);
  EXPECT_EQ(upright, (std::vector<double>{330, 715}));
}

TEST(Layout, TheLegendNamesGroupsByTheirMeaningWhereKnown) {
  const std::vector<std::string> names = {"lower half at start", "upper half at start"};
  EXPECT_EQ(render::group_label(names, 1), "upper half at start");
  EXPECT_EQ(render::group_label(names, 3), "group 3");
  EXPECT_EQ(render::group_label({}, 0), "group 0");
}

// The drawing fits the picture with the caption's lines above and the titles, scale bar and label
// below, in pixels, whether its height or its width limits it; spare height is shared evenly.
TEST(Layout, TheDrawingFillsThePictureAndLeavesRoomForItsText) {
  const int w = 1280, h = 720, text = 22;
  const auto check = [&](double y_lo, double y_hi, double z_lo, double z_hi) {
    const render::FrameFit f = render::fit_frame(y_lo, y_hi, z_lo, z_hi, w, h, text);
    const double top = f.centre_z + f.scale, bottom = f.centre_z - f.scale;
    const double left = f.centre_y - f.scale * w / h, right = f.centre_y + f.scale * w / h;
    EXPECT_NEAR(f.per_px, 2 * f.scale / h, 1e-15);
    EXPECT_GE((top - z_hi) / f.per_px, render::kCaptionLines * text - 1e-6);
    EXPECT_GE((z_lo - bottom) / f.per_px, render::kBelowLines * text - 1e-6);
    EXPECT_GE(y_lo, left);
    EXPECT_LE(y_hi, left + render::kDrawnShare * (right - left) + 1e-12);  // bars to the right
    return f;
  };
  // A tall column (1 m by 0.345 m): its height fills the picture but for the text's lines.
  const render::FrameFit tall = check(0, 0.345, 0, 1.0);
  // (the 2% slack of the fit: the spare pixels are the text's lines plus 2% of the height)
  EXPECT_NEAR(2 * tall.scale / tall.per_px - (1.0 / tall.per_px),
              ((render::kCaptionLines + render::kBelowLines) * text + 0.02 * h) / 1.02, 1e-9);
  // A wide, cropped pair of panels (0.69 m by 0.35 m): its width limits it; the spare height is
  // split evenly around the drawing and its text.
  const render::FrameFit wide = check(0, 0.69, 0, 0.35);
  const double above =
      wide.centre_z + wide.scale - 0.35 - render::kCaptionLines * text * wide.per_px;
  const double below = -render::kBelowLines * text * wide.per_px - (wide.centre_z - wide.scale);
  EXPECT_NEAR(above, below, 1e-12);
  EXPECT_GT(above / wide.per_px, 30);  // pixels to spare, above and below
}

// A drawing its height limits (the default frame: a 1 m column tilted 30 degrees beside its map,
// 0.66 m across, in 1280 x 720) is not left at 41% of the width with the bars and the legend in
// the far corner: the side block starts kSideGap text heights right of it, and the two are centred
// together. One its width limits keeps the side block at kDrawnShare.
TEST(Layout, TheSideBlockFollowsTheDrawingAndBothAreCentred) {
  const int w = 1280, h = 720, text = 22;
  const double y_lo = 0, y_hi = 0.66;
  const render::FrameFit f = render::fit_frame(y_lo, y_hi, 0, 1.0, w, h, text);
  const double view_w = 2 * f.scale * w / h, left_edge = f.centre_y - 0.5 * view_w;
  const double drawn_left = (y_lo - left_edge) / view_w, drawn_right = (y_hi - left_edge) / view_w;
  EXPECT_NEAR(f.side_x - drawn_right, render::kSideGap * text / w, 1e-12);
  EXPECT_NEAR(drawn_left, 1 - (f.side_x + render::kSideShare), 1e-12);  // as much room each side
  EXPECT_GT(drawn_left, 0.1);
  const render::FrameFit wide = render::fit_frame(0, 0.69, 0, 0.35, w, h, text);
  EXPECT_DOUBLE_EQ(wide.side_x, render::kDrawnShare);
}

// A chart's legend goes where the data are not: rising data leave the bottom right free, a curve
// that falls along the bottom (the gas velocity across a tilted bed) the top right, data rising
// to the top right the top left; ties keep the first preference.
TEST(Layout, TheLegendTakesTheCornerWithTheLeastData) {
  using render::Corner;
  const std::vector<Corner> order = {Corner::bottom_right, Corner::top_left, Corner::top_right,
                                     Corner::bottom_left};
  std::vector<std::array<double, 2>> rising, falling, plateau;
  for (int k = 0; k <= 100; ++k) {
    const double x = k / 100.0;
    rising.push_back({x, x});
    falling.push_back({x, std::max(0.05, 1 - 2 * x)});  // down to a floor along the bottom
    plateau.push_back({x, x < 0.5 ? 2 * x : 0.9});      // up to a plateau at the top right
  }
  EXPECT_EQ(render::emptiest_corner(rising, 0.3, 0.2, order), Corner::bottom_right);
  EXPECT_EQ(render::emptiest_corner(falling, 0.3, 0.2, order), Corner::top_right);
  EXPECT_EQ(render::emptiest_corner(plateau, 0.3, 0.2, order), Corner::bottom_right);
  plateau.push_back({0.9, 0.05});  // a point in the bottom right: the top left is emptier
  EXPECT_EQ(render::emptiest_corner(plateau, 0.3, 0.2, order), Corner::top_left);
  EXPECT_EQ(render::emptiest_corner({}, 0.3, 0.2, order), Corner::bottom_right);
}

}  // namespace
