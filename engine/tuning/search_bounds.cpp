#include "engine/tuning/search_bounds.h"

#include <cmath>
#include <sstream>

namespace rehab {
namespace {

constexpr double kEndFractionOfLogRange = 0.01;

void checkEnds(Joint j, const std::string& gain, double value, double low, double high,
               std::vector<std::string>& lines) {
  if (!(value > 0.0) || !(low > 0.0) || !(high > low)) return;
  const double tolerance = kEndFractionOfLogRange * std::log(high / low);
  const bool at_low = std::abs(std::log(value / low)) <= tolerance;
  const bool at_high = std::abs(std::log(value / high)) <= tolerance;
  if (!at_low && !at_high) return;
  std::ostringstream line;
  line.precision(4);
  line << name(j) << " " << gain << " = " << value << " is at the " << (at_high ? "upper" : "lower")
       << " end of its search range " << low << " .. " << high;
  lines.push_back(line.str());
}

}  // namespace

std::vector<std::string> choicesAtSearchBounds(const TuneResult& r) {
  std::vector<std::string> lines;
  const PrimaryGain primary = primaryGain(r.kind);
  const std::vector<ShapeGain> shapes = shapeGains(r.kind);
  for (Joint j : kJoints) {
    checkEnds(j, primary.name, r.primary[j], primary.min, primary.max, lines);
    const std::vector<double> values = shapeValues(r, j);
    for (std::size_t i = 0; i < shapes.size() && i < values.size(); ++i) {
      checkEnds(j, shapes[i].name, values[i], shapes[i].grid.front(), shapes[i].grid.back(), lines);
    }
  }
  return lines;
}

}  // namespace rehab
