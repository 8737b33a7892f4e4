#pragma once
#include <string>
#include <vector>

#include "engine/model/metrics.h"

namespace rehab::app {

// Plain-text tables of SPEC section 10 metrics for the terminal.
// One run: a row per joint. Several runs: a row per run and joint.
std::string metricsTable(const RunMetrics& metrics);

struct NamedMetrics {
  std::string name;
  bool ok = true;
  std::string error;
  RunMetrics metrics;
};
std::string metricsTable(const std::vector<NamedMetrics>& runs);

}  // namespace rehab::app
