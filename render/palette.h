// Colours for drawing: the categorical palette of tracer groups and the sequential and diverging
// colour maps. Their values are data: assets/palettes/palettes.toml, carried by the build as the
// default and read again at start where an edited copy is installed (app/assets). Plain functions
// of sim data; the VTK scene (render::Scene) builds its lookup tables from them.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace render {

using Rgb = std::array<float, 3>;  // 0..1

struct Palette {
  std::vector<Rgb> groups;             // tracer groups 0, 1, ...; wraps past the last
  std::vector<Rgb> void_fraction;      // equally spaced stops, low to high
  std::vector<Rgb> speed;              // 0 to the top of the bar
  std::vector<Rgb> vertical_velocity;  // -top (down) through 0 to +top (up)
};

// A palette file's text as a Palette. Throws std::invalid_argument naming `source`, the key and
// what is wrong (a missing table, a colour that is not three numbers in [0, 1], fewer than two
// stops).
Palette parse_palette(std::string_view toml_text, const std::string& source);

// The shipped assets/palettes/palettes.toml as built.
std::string_view default_palette_toml();

// The palette every picture uses: the default until use_palette() replaces it. Call use_palette
// before any thread draws.
const Palette& palette();
void use_palette(Palette p);

// Tracer group colour (Okabe-Ito by default, colour-blind safe); groups past the last wrap.
Rgb group_colour(std::int32_t group);

// Sequential map of t in [0, 1] (clamped), for the void fraction (viridis by default).
Rgb sequential_colour(double t);

// Sequential map of t in [0, 1] (clamped), for particle speed (inferno by default): another hue
// family than the void fraction's beside it, so that the two panels are not read on one scale.
Rgb speed_colour(double t);

// Diverging map of t in [-1, 1] (clamped): blue (negative), near-white (0), red (positive).
Rgb diverging_colour(double t);

}  // namespace render
