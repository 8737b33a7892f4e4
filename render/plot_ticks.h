#pragma once
#include <string>
#include <vector>

namespace rehab::render {

// Axis ticks at "nice" values (1, 2, 2.5 or 5 times a power of ten), about
// `target_count` of them inside [low, high].
struct Ticks {
  std::vector<double> values;
  double step = 1.0;
};
Ticks niceTicks(double low, double high, int target_count = 5);

// A tick label with as many decimals as the step needs ("0.25", "10", "-5").
std::string tickLabel(double value, double step);

// [low, high] padded by `fraction` of the span on both sides; a flat or
// empty range is widened so that it can still be drawn.
void paddedRange(double& low, double& high, double fraction = 0.05);

}  // namespace rehab::render
