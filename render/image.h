// An RGBA picture, top row first: what a Scene or a Chart renders, what the image writers take.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace render {

// Pixels with the top row first, 4 bytes (RGBA) each.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
  std::uint8_t* pixel(int x, int y) {
    return rgba.data() + 4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                              static_cast<std::size_t>(x));
  }
  const std::uint8_t* pixel(int x, int y) const { return const_cast<Image*>(this)->pixel(x, y); }
};

}  // namespace render
