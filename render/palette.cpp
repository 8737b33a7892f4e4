#include "render/palette.h"

#include <algorithm>
#include <array>

namespace rehab::render {

Rgb pressureColour(double fraction) {
  // Five stops of "plasma", linearly interpolated.
  static constexpr std::array<Rgb, 5> stops{{{0.050, 0.030, 0.528},
                                             {0.494, 0.012, 0.658},
                                             {0.798, 0.280, 0.470},
                                             {0.973, 0.585, 0.254},
                                             {0.940, 0.975, 0.131}}};
  const double f = std::clamp(fraction, 0.0, 1.0) * (stops.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(f), stops.size() - 2);
  const double t = f - i;
  const Rgb& a = stops[i];
  const Rgb& b = stops[i + 1];
  return {a.r + t * (b.r - a.r), a.g + t * (b.g - a.g), a.b + t * (b.b - a.b)};
}

}  // namespace rehab::render
