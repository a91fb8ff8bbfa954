// Layout arithmetic of a frame, free of VTK: colour-bar ticks at round values, and panel titles
// placed so that they never overlap (render::Scene uses both; tests/render/test_layout.cpp).
#pragma once

#include <array>
#include <string>
#include <vector>

namespace render {

// A colour bar's range and labels: `count` labels from `low` to `high` in equal, round steps.
struct BarTicks {
  double low = 0, high = 1;
  int count = 2;
  std::string format = "%g";  // printf format of a label
};

// The smallest of 1, 2, 2.5, 5 x 10^k that is >= x (x > 0; 1 otherwise).
double nice_step(double x);

// [0, top] in about 5 round steps (speed), or [-top, top] in about 3 each side (vertical velocity),
// the end rounded up to the next step: at most 1.4 top.
BarTicks velocity_ticks(double top, bool diverging);

// [low, high] labelled every `step` (the void fraction: 0.3, 0.4, ... 1.0).
BarTicks fixed_ticks(double low, double high, double step);

// A title to place under its panel: its wanted centre and width along the frame's x, pixels.
struct TitleBox {
  double centre = 0, width = 0;
};

// The titles' centres, left to right in the order given, each as near its wanted centre as the
// one before it (and `gap` pixels between them) allows.
std::vector<double> spread_titles(const std::vector<TitleBox>& titles, double gap);

// A round scale-bar length up to 0.6 of the column width: 10, 20, 50, 100 mm ...
double scale_bar_length(double width);

// Where the front view's camera looks: what is drawn spans [y_lo, y_hi] x [z_lo, z_hi] in the lab
// frame (m); the picture is width x height pixels, its text text_px high. The drawing gets the
// left kDrawnShare of the width at most (the side block of kSideShare holds the colour bars, the
// arrow and the legend), kCaptionLines text heights above it (the caption) and kBelowLines below
// (the titles, the scale bar and its label). A picture limited by its width spreads its spare
// height evenly; one limited by its height puts the side block kSideGap text heights right of the
// drawing and centres the two together across the width.
struct FrameFit {
  double scale = 1;                   // the camera's parallel scale: half the view's height, m
  double centre_y = 0, centre_z = 0;  // the view's centre, m
  double per_px = 1;                  // m per pixel (before any zoom)
  double side_x = 0.78;               // where the side block starts, a fraction of the width
};
inline constexpr double kDrawnShare = 0.78, kSideShare = 1 - kDrawnShare, kCaptionLines = 1.8,
                        kBelowLines = 4.4, kSideGap = 1.0;
FrameFit fit_frame(double y_lo, double y_hi, double z_lo, double z_hi, int width, int height,
                   int text_px);

// A chart legend's corner: the one whose box (w x h, as fractions of the plot area) covers the
// fewest of `points` (fractions of the plot area, (0, 0) bottom left: the data and the lines
// between them, sampled); ties go to the corner first in `preference`.
enum class Corner { bottom_right, top_right, top_left, bottom_left };
Corner emptiest_corner(const std::vector<std::array<double, 2>>& points, double w, double h,
                       const std::vector<Corner>& preference);

// Names of the tracer groups for the legend: names[g] where given and not empty, else "group g".
std::string group_label(const std::vector<std::string>& names, int group);

}  // namespace render
