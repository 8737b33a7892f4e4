#pragma once
// A scratch folder holding a synthetic run folder (as the run pipeline
// writes it), removed at the end of the test.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/run_files.h"
#include "io/run_folder.h"
#include "io/staged_output.h"
#include "tests/render/synthetic_run.h"
#include "tests/support/read_text.h"
#include "tests/support/scratch_folder.h"

namespace rehab::testing {

inline void writeRunFolder(const std::filesystem::path& folder, const RunRecord& record, const RunMetrics& metrics,
                           const std::string& scenario_text = "") {
  namespace file = io::run_folder;
  io::StagedOutput out(folder);
  out.writeText(file::kTimeseries, io::timeseriesCsv(record));
  out.writeText(file::kRun, io::runJson(record));
  out.writeText(file::kMetrics, io::metricsJson(metrics, record.scenario_name));
  if (!scenario_text.empty()) out.writeText(file::kScenario, scenario_text);
  out.commit();
}

// The top-level entries of a folder as the run folder names them ("plots/"
// for a sub-folder), sorted, without hidden files.
inline std::vector<std::string> folderEntries(const std::filesystem::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (name[0] == '.') continue;
    names.push_back(entry.is_directory() ? name + "/" : name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace rehab::testing
