// A frame's layout arithmetic (render/layout.h): round colour-bar labels, titles that never
// overlap, the legend's group names.
#include "render/layout.h"

#include <gtest/gtest.h>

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

}  // namespace
