// Colours: tracer groups are told apart, the sequential map runs dark to light.
#include "render/palette.h"

#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
