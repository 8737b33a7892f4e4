#pragma once
// A scratch folder holding a synthetic run folder (as the run pipeline
// writes it), removed at the end of the test.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "io/run_files.h"
#include "io/staged_output.h"
#include "tests/render/synthetic_run.h"

namespace rehab::testing {

class ScratchFolder {
 public:
  ScratchFolder() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("rehabsim_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline void writeRunFolder(const std::filesystem::path& folder, const RunRecord& record, const RunMetrics& metrics,
                           const std::string& scenario_text = "") {
  io::StagedOutput out(folder);
  out.writeText("timeseries.csv", io::timeseriesCsv(record));
  out.writeText("run.json", io::runJson(record));
  out.writeText("metrics.json", io::metricsJson(metrics, record.scenario_name));
  if (!scenario_text.empty()) out.writeText("scenario.rehab", scenario_text);
  out.commit();
}

inline std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace rehab::testing
