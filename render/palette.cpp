#include "render/palette.h"

#include <algorithm>
#include <cmath>

namespace render {

Rgb group_colour(std::int32_t group) {
  static constexpr std::array<Rgb, 8> kOkabeIto = {{{0.902f, 0.624f, 0.000f},
                                                    {0.337f, 0.706f, 0.914f},
                                                    {0.000f, 0.620f, 0.451f},
                                                    {0.941f, 0.894f, 0.259f},
                                                    {0.000f, 0.447f, 0.698f},
                                                    {0.835f, 0.369f, 0.000f},
                                                    {0.800f, 0.475f, 0.655f},
                                                    {0.000f, 0.000f, 0.000f}}};
  const auto k = static_cast<std::size_t>(((group % 8) + 8) % 8);
  return kOkabeIto[k];
}

namespace {

// Piecewise-linear through equally spaced stops, s in [0, 1].
template <std::size_t N>
Rgb through(const std::array<Rgb, N>& stops, double s) {
  const double x = s * (N - 1);
  const auto i = std::min(static_cast<std::size_t>(x), N - 2);
  const auto w = static_cast<float>(x - static_cast<double>(i));
  Rgb c;
  for (int k = 0; k < 3; ++k) c[k] = stops[i][k] * (1 - w) + stops[i + 1][k] * w;
  return c;
}

}  // namespace

Rgb sequential_colour(double t) {
  // Piecewise-linear through viridis control points.
  static constexpr std::array<Rgb, 5> kStops = {{{0.267f, 0.005f, 0.329f},
                                                 {0.229f, 0.322f, 0.545f},
                                                 {0.128f, 0.567f, 0.551f},
                                                 {0.369f, 0.789f, 0.383f},
                                                 {0.993f, 0.906f, 0.144f}}};
  return through(kStops, std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0));
}

Rgb speed_colour(double t) {
  // Piecewise-linear through inferno at 0, 1/4, 1/2, 3/4, 1.
  static constexpr std::array<Rgb, 5> kStops = {{{0.001f, 0.000f, 0.014f},
                                                 {0.341f, 0.062f, 0.429f},
                                                 {0.735f, 0.216f, 0.330f},
                                                 {0.978f, 0.557f, 0.035f},
                                                 {0.988f, 0.998f, 0.645f}}};
  return through(kStops, std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0));
}

Rgb diverging_colour(double t) {
  // Piecewise-linear through the end and middle points of ColorBrewer's RdBu (reversed).
  static constexpr std::array<Rgb, 5> kStops = {{{0.129f, 0.400f, 0.675f},
                                                 {0.573f, 0.773f, 0.871f},
                                                 {0.969f, 0.969f, 0.969f},
                                                 {0.957f, 0.647f, 0.510f},
                                                 {0.698f, 0.094f, 0.169f}}};
  return through(kStops, (std::clamp(std::isfinite(t) ? t : 0.0, -1.0, 1.0) + 1.0) * 0.5);
}

}  // namespace render
