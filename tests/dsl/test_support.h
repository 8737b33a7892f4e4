#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "dsl/load_scenario.h"
#include "tests/support/read_text.h"

namespace rehab::dsl::testing {

inline std::filesystem::path sourceDir() { return REHABSIM_SOURCE_DIR; }

using rehab::testing::readText;

// The invalid scenario files (tests/dsl/invalid/NAME.rehab, each with its
// NAME.expected diagnostics), by name, sorted.
inline std::filesystem::path invalidDir() { return sourceDir() / "tests/dsl/invalid"; }
inline std::vector<std::string> invalidNames() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(invalidDir())) {
    if (entry.path().extension() == ".rehab") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

// Loads a scenario text that includes nothing.
inline LoadResult loadText(const std::string& text, const LoadOptions& options = {}) {
  return loadScenarioText(text, "test.rehab", ".", options);
}

// The one scenario a text expands to; a failure of the test (and an empty
// scenario) when it does not load or expands to several runs.
inline Scenario onlyScenario(const std::string& text) {
  const LoadResult r = loadText(text);
  EXPECT_TRUE(r.ok()) << r.formattedDiagnostics();
  if (r.runs.size() != 1) {
    ADD_FAILURE() << "expected one run, got " << r.runs.size();
    return {};
  }
  return r.runs[0].scenario;
}

// Changes the working directory for one scope (diagnostics name files as given).
class WorkingDirectory {
 public:
  explicit WorkingDirectory(const std::filesystem::path& dir) : previous_(std::filesystem::current_path()) {
    std::filesystem::current_path(dir);
  }
  ~WorkingDirectory() { std::filesystem::current_path(previous_); }

 private:
  std::filesystem::path previous_;
};

}  // namespace rehab::dsl::testing
