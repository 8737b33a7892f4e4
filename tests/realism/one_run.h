#pragma once
// The one run a scenario text of the realism tests expands to: a failure of
// the test when the text does not load, expands to another number of runs,
// or its run is not valid (and then an empty scenario).
#include <string>

#include <gtest/gtest.h>

#include "dsl/load_scenario.h"

namespace rehab::testing {

inline Scenario loadOneRun(const std::string& text) {
  const dsl::LoadResult r = dsl::loadScenarioText(text, "test.rehab", ".", {});
  EXPECT_TRUE(r.ok()) << r.formattedDiagnostics();
  EXPECT_EQ(r.runs.size(), 1u);
  if (r.runs.empty()) return {};
  EXPECT_TRUE(r.runs.front().valid) << r.sources.format(r.runs.front().diagnostics);
  return r.runs.front().scenario;
}

}  // namespace rehab::testing
