#pragma once
#include <string>

#include "engine/model/metrics.h"

namespace rehab::render {

// One run of a batch, as the batch figures and report show it.
struct BatchRunSummary {
  std::string run_name;
  std::string controller;   // e.g. "bsmc", "smc", "pid"
  std::string condition;    // e.g. "0.2 Hz, 75 N"
  RunMetrics metrics;
  std::string report_link;  // relative path of the run's report.html; empty: no link
};

}  // namespace rehab::render
