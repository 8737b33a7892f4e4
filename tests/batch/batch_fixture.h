#pragma once
// Helpers of the batch tests: fresh output folders, in-process batch runs.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "app/batch_runner.h"
#include "io/batch_summary.h"
#include "tests/support/read_text.h"

namespace rehab::app::testing {

namespace fs = std::filesystem;

inline std::string dataFile(const std::string& name) {
  return (fs::path(REHABSIM_SOURCE_DIR) / "tests" / "batch" / "data" / name).generic_string();
}

// An empty folder under the system temp folder, unique to the test and the
// process (several builds may run the suite at once).
inline fs::path freshFolder(const std::string& name) {
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path folder =
      fs::temp_directory_path() /
      ("rehabsim_batch_" + std::to_string(getpid()) + "_" + test->name() + "_" + name);
  fs::remove_all(folder);
  return folder;
}

using rehab::testing::readText;

struct BatchRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline BatchRun runBatchOf(BatchOptions options) {
  std::ostringstream out, err;
  BatchRun run;
  run.exit_code = runBatch(options, out, err);
  run.out = out.str();
  run.err = err.str();
  return run;
}

inline BatchOptions optionsFor(std::vector<std::string> inputs, const fs::path& output, int jobs) {
  BatchOptions options;
  options.inputs = std::move(inputs);
  options.output = output.string();
  options.jobs = jobs;
  return options;
}

}  // namespace rehab::app::testing
