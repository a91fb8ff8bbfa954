#include "render/layout.h"

#include <algorithm>
#include <cmath>

namespace render {

double nice_step(double x) {
  if (!(x > 0) || !std::isfinite(x)) return 1;
  const double decade = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * decade >= x * (1 - 1e-12)) return m * decade;
  return 10 * decade;
}

namespace {
// Enough decimals for labels that are multiples of step.
std::string format_for(double step) {
  int decimals = 0;
  for (double s = step; decimals < 6 && std::fabs(s - std::round(s)) > 1e-9 * std::max(1.0, s);
       s *= 10)
    ++decimals;
  return "%." + std::to_string(decimals) + "f";
}
}  // namespace

BarTicks velocity_ticks(double top, bool diverging) {
  BarTicks t;
  const double step = nice_step(top / (diverging ? 3 : 5));
  const int n = std::max(diverging ? 1 : 2, static_cast<int>(std::ceil(top / step - 1e-9)));
  t.low = diverging ? -n * step : 0;
  t.high = n * step;
  t.count = diverging ? 2 * n + 1 : n + 1;
  t.format = format_for(step);
  return t;
}

BarTicks fixed_ticks(double low, double high, double step) {
  BarTicks t;
  t.low = low;
  t.high = high;
  t.count = static_cast<int>(std::lround((high - low) / step)) + 1;
  t.format = format_for(step);
  return t;
}

std::vector<double> spread_titles(const std::vector<TitleBox>& titles, double gap) {
  std::vector<double> centres;
  double right = -1e300;  // right edge of the title before
  for (const TitleBox& t : titles) {
    const double c = std::max(t.centre, right + gap + 0.5 * t.width);
    centres.push_back(c);
    right = c + 0.5 * t.width;
  }
  return centres;
}

double scale_bar_length(double width) {
  const double target = 0.6 * width;
  const double decade = std::pow(10.0, std::floor(std::log10(target)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * decade <= target) return m * decade;
  return decade;
}

std::string group_label(const std::vector<std::string>& names, int group) {
  if (group >= 0 && static_cast<std::size_t>(group) < names.size() &&
      !names[static_cast<std::size_t>(group)].empty())
    return names[static_cast<std::size_t>(group)];
  return "group " + std::to_string(group);
}

FrameFit fit_frame(double y_lo, double y_hi, double z_lo, double z_hi, int width, int height,
                   int text_px) {
  const double aspect = static_cast<double>(width) / height;
  const double margins = (kCaptionLines + kBelowLines) * text_px / height;  // share of the height
  const double by_height = 0.5 * (z_hi - z_lo) / std::max(0.2, 1.0 - margins);
  const double by_width = 0.5 * (y_hi - y_lo) / (kDrawnShare * aspect);
  FrameFit f;
  f.scale = std::max(by_height, by_width) * 1.02;
  f.per_px = 2 * f.scale / height;
  // The drawing and the side block together, centred: from the left edge when the drawing's
  // width limits it (then the side block starts at kDrawnShare).
  const double view_w = 2 * f.scale * aspect;
  const double drawn = (y_hi - y_lo) / view_w;  // the drawing's share of the width
  const double gap = kSideGap * text_px / width;
  const double left = std::max(0.0, 0.5 * (1 - (drawn + gap + kSideShare)));
  f.side_x = std::min(kDrawnShare, left + drawn + gap);
  f.centre_y = y_lo - left * view_w + 0.5 * view_w;
  f.centre_z = 0.5 * ((z_lo - kBelowLines * text_px * f.per_px) +
                      (z_hi + kCaptionLines * text_px * f.per_px));
  return f;
}

Corner emptiest_corner(const std::vector<std::array<double, 2>>& points, double w, double h,
                       const std::vector<Corner>& preference) {
  Corner best = preference.empty() ? Corner::bottom_right : preference.front();
  std::size_t fewest = static_cast<std::size_t>(-1);
  for (const Corner c : preference) {
    const bool right = c == Corner::bottom_right || c == Corner::top_right;
    const bool top = c == Corner::top_right || c == Corner::top_left;
    const double x0 = right ? 1 - w : 0, y0 = top ? 1 - h : 0;
    std::size_t covered = 0;
    for (const auto& p : points)
      covered += p[0] >= x0 && p[0] <= x0 + w && p[1] >= y0 && p[1] <= y0 + h ? 1 : 0;
    if (covered < fewest) {
      fewest = covered;
      best = c;
    }
  }
  return best;
}

}  // namespace render
