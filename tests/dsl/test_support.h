#pragma once
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "dsl/load_scenario.h"

namespace rehab::dsl::testing {

inline std::filesystem::path sourceDir() { return REHABSIM_SOURCE_DIR; }

inline std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Loads a scenario text that includes nothing.
inline LoadResult loadText(const std::string& text, const LoadOptions& options = {}) {
  return loadScenarioText(text, "test.rehab", ".", options);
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
