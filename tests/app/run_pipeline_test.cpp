// The run pipeline writes complete output folders or nothing.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "app/run_pipeline.h"
#include "io/run_files.h"

namespace rehab::app {
namespace {

namespace fs = std::filesystem;

fs::path freshFolder(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("rehabsim_pipeline_test_" + name);
  fs::remove_all(folder);
  return folder;
}

TEST(RunPipeline, WritesTheRunFolderThatReadsBack) {
  Scenario s;
  s.simulation.duration_s = 1.0;
  const fs::path folder = freshFolder("ok");
  const PipelineResult r = runPipeline(s, folder, {true, {}});
  ASSERT_TRUE(r.ok) << r.error;
  const RunRecord back = io::readRunFolder(folder);
  EXPECT_EQ(back.samples.size(), 201u);
  const RunMetrics m = io::readMetricsJson(folder / "metrics.json");
  EXPECT_DOUBLE_EQ(m.joint.knee.rmse_deg, r.metrics.joint.knee.rmse_deg);
  std::ifstream csv(folder / "timeseries.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("time_s,load_N,hip_reference_deg,hip_angle_deg,", 0), 0u) << header;
  for (const auto& entry : fs::directory_iterator(folder)) {
    EXPECT_NE(entry.path().extension(), ".partial") << "left a partial file: " << entry.path();
  }
  fs::remove_all(folder);
}

TEST(RunPipeline, ADivergingRunLeavesNoFiles) {
  Scenario s;
  s.simulation.sample_time_s = 0.04;  // unstable integration: diverges within a second
  s.simulation.duration_s = 5.0;
  const fs::path folder = freshFolder("diverging");
  const PipelineResult r = runPipeline(s, folder, {true, {}});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("diverged at t = "), std::string::npos) << r.error;
  EXPECT_FALSE(fs::exists(folder / "timeseries.csv"));
  EXPECT_FALSE(fs::exists(folder / "metrics.json"));
  if (fs::exists(folder)) EXPECT_TRUE(fs::is_empty(folder));
}

TEST(RunPipeline, AnImpossibleStartPoseIsAClearError) {
  Scenario s;
  s.reference.source = ReferenceSource::Analytic;  // no fit to refuse the load first
  s.load.kind = LoadKind::Constant;
  s.load.constant_N = 1500.0;
  const PipelineResult r = runPipeline(s, freshFolder("impossible"), {true, {}});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("cannot hold the start pose"), std::string::npos) << r.error;
}

TEST(RunPipeline, AnInfeasibleReferenceSaysWhichConstraintWhereAndByHowMuch) {
  Scenario s;
  s.load.kind = LoadKind::Constant;
  s.load.constant_N = 1500.0;
  const fs::path folder = freshFolder("infeasible");
  const PipelineResult r = runPipeline(s, folder, {true, {}});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error.rfind("reference fit infeasible: ", 0), 0u) << r.error;
  EXPECT_NE(r.error.find("torque"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("% of the cycle"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("over by"), std::string::npos) << r.error;
  EXPECT_FALSE(fs::exists(folder / "metrics.json"));
}

}  // namespace
}  // namespace rehab::app
