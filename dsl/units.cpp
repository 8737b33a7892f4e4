#include "dsl/units.h"

#include <map>

#include "engine/model/units.h"

namespace rehab::dsl {

namespace {

const std::map<std::string, UnitInfo>& table() {
  static const std::map<std::string, UnitInfo> units = {
      {"deg", {dim::kAngle, units::kDegToRad}},
      {"rad", {dim::kAngle, 1.0}},
      {"N", {dim::kForce, 1.0}},
      {"kg", {dim::kMass, 1.0}},
      {"g", {dim::kMass, 1.0e-3}},
      {"m", {dim::kLength, 1.0}},
      {"cm", {dim::kLength, 1.0e-2}},
      {"mm", {dim::kLength, units::kMmToM}},
      {"s", {dim::kTime, 1.0}},
      {"ms", {dim::kTime, 1.0e-3}},
      {"Hz", {dim::kFrequency, 1.0}},
      {"Pa", {dim::kPressure, 1.0}},
      {"kPa", {dim::kPressure, units::kKpaToPa}},
      {"bar", {dim::kPressure, 1.0e5}},
      {"%", {dim::kNone, 0.01}},
  };
  return units;
}

}  // namespace

std::optional<UnitInfo> unitSymbol(const std::string& symbol) {
  auto it = table().find(symbol);
  if (it == table().end()) return std::nullopt;
  return it->second;
}

const std::vector<std::string>& unitSymbols() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& [symbol, info] : table()) n.push_back(symbol);
    return n;
  }();
  return names;
}

}  // namespace rehab::dsl
