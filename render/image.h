#pragma once
#include <cstdint>
#include <vector>

namespace rehab::render {

// An 8-bit image, rows top to bottom, 4 bytes per pixel in memory order
// B, G, R, A. That is both OSMesa's OSMESA_BGRA layout and cairo's
// CAIRO_FORMAT_ARGB32 on a little-endian machine, so GL and cairo draw into
// the same buffer without conversion.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> bgra;

  Image() = default;
  Image(int width_px, int height_px)
      : width(width_px), height(height_px), bgra(static_cast<std::size_t>(width_px) * height_px * 4, 0) {}

  int stride() const { return width * 4; }
  std::uint8_t* row(int y) { return bgra.data() + static_cast<std::size_t>(y) * stride(); }
  const std::uint8_t* row(int y) const { return bgra.data() + static_cast<std::size_t>(y) * stride(); }
};

struct Rgb {
  double r = 0.0, g = 0.0, b = 0.0;  // 0..1
};

}  // namespace rehab::render
