// fit_summary.json: the label/value rows in order, read back as written.
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <gtest/gtest.h>

#include "io/fit_summary_json.h"

namespace rehab::io {
namespace {

namespace fs = std::filesystem;

fs::path scratchFile(const std::string& name) {
  return fs::temp_directory_path() / ("rehabsim_fit_summary_json_" + std::to_string(::getpid()) + "_" + name);
}

TEST(FitSummaryJson, RowsRoundTripInOrder) {
  const std::vector<SummaryRow> rows = {{"knee residual RMS", "0.412 deg"},
                                        {"amplitude scale", "1.000"},
                                        {"note", "quoted \"text\", and \\ too"}};
  const std::string text = fitSummaryJson(rows);
  EXPECT_EQ(text.rfind("{\n  \"knee residual RMS\": \"0.412 deg\",", 0), 0u) << text;
  const fs::path file = scratchFile("ok.json");
  std::ofstream(file, std::ios::binary) << text;
  const std::vector<SummaryRow> back = readFitSummaryJson(file);
  ASSERT_EQ(back.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(back[i].label, rows[i].label);
    EXPECT_EQ(back[i].value, rows[i].value);
  }
  fs::remove(file);
}

TEST(FitSummaryJson, BadFilesAreReportedByName) {
  const fs::path file = scratchFile("bad.json");
  std::ofstream(file, std::ios::binary) << "{\"a\": 3}";
  try {
    readFitSummaryJson(file);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string() + ": the value of 'a' is not a string"), std::string::npos)
        << e.what();
  }
  std::ofstream(file, std::ios::binary) << "[1, 2";
  EXPECT_THROW(readFitSummaryJson(file), std::runtime_error);
  fs::remove(file);
  EXPECT_THROW(readFitSummaryJson(file), std::runtime_error);
}

}  // namespace
}  // namespace rehab::io
