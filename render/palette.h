// Colours for drawing: the categorical palette of tracer groups and sequential colour maps.
// Plain functions of sim data; the VTK scene (render::Scene) builds its lookup tables from them.
#pragma once

#include <array>
#include <cstdint>

namespace render {

using Rgb = std::array<float, 3>;  // 0..1

// Tracer group colour (Okabe-Ito, colour-blind safe); groups beyond 8 wrap around.
Rgb group_colour(std::int32_t group);

// Viridis-like sequential map of t in [0, 1] (clamped), for the void fraction.
Rgb sequential_colour(double t);

// Inferno-like sequential map of t in [0, 1] (clamped), for particle speed: another hue family
// than the void fraction's beside it, so that the two panels are not read on one scale.
Rgb speed_colour(double t);

// Diverging map of t in [-1, 1] (clamped): blue (negative), near-white (0), red (positive).
Rgb diverging_colour(double t);

}  // namespace render
