#include "render/plot_ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rehab::render {

Ticks niceTicks(double low, double high, int target_count) {
  Ticks t;
  if (!(high > low) || !std::isfinite(low) || !std::isfinite(high)) return t;
  const double raw = (high - low) / std::max(1, target_count);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10.0 * magnitude;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  }
  t.step = step;
  const double first = std::ceil(low / step - 1e-9) * step;
  for (double v = first; v <= high + 1e-9 * step; v += step) {
    t.values.push_back(std::fabs(v) < 1e-12 * step ? 0.0 : v);
    if (t.values.size() > 50) break;
  }
  return t;
}

std::string tickLabel(double value, double step) {
  int decimals = 0;
  while (decimals < 6 && std::fabs(step * std::pow(10.0, decimals) - std::round(step * std::pow(10.0, decimals))) > 1e-6) {
    ++decimals;
  }
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  std::string s = buffer;
  if (s == "-0" || s.rfind("-0.", 0) == 0) {
    if (std::stod(s) == 0.0) s = s.substr(1);
  }
  // A typographic minus sign.
  if (!s.empty() && s[0] == '-') s = "\u2212" + s.substr(1);
  return s;
}

void paddedRange(double& low, double& high, double fraction) {
  if (!std::isfinite(low) || !std::isfinite(high) || low > high) {
    low = 0.0;
    high = 1.0;
    return;
  }
  double span = high - low;
  if (span <= 1e-12 * std::max(1.0, std::fabs(high))) {
    const double half = std::max(1e-3, 0.1 * std::fabs(high));
    low -= half;
    high += half;
    span = high - low;
  }
  low -= fraction * span;
  high += fraction * span;
}

}  // namespace rehab::render
