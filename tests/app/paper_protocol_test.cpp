// `rehabsim protocol paper`: the paper's 8 conditions, defined once in
// scenarios/paper.rehab and built into the program, run through the batch
// path. Its metrics are pinned bit for bit (tests/app/data/
// paper_protocol_metrics.json), every run completes with bounded errors, the
// reference needs at most 80 % of the available torque (engine core issue),
// and every run folder holds the scenario text it ran.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/batch_plan.h"
#include "app/paper_protocol.h"
#include "dsl/embedded_scenarios.h"
#include "io/batch_summary.h"
#include "io/run_files.h"
#include "tests/support/read_text.h"

namespace rehab::app {
namespace {

namespace fs = std::filesystem;

using rehab::testing::readText;

const fs::path kGoldenFile = fs::path(REHABSIM_SOURCE_DIR) / "tests/app/data/paper_protocol_metrics.json";

// The protocol's table order: frequency, load, controller (the file's sweeps).
const char* const kRunNames[] = {"bsmc_0.2hz_noload", "smc_0.2hz_noload", "bsmc_0.2hz_load", "smc_0.2hz_load",
                                 "bsmc_0.5hz_noload", "smc_0.5hz_noload", "bsmc_0.5hz_load", "smc_0.5hz_load"};

TEST(PaperProtocol, TheBuiltInTextIsScenariosPaperRehab) {
  EXPECT_EQ(std::string(dsl::embeddedPaperScenario()),
            readText(fs::path(REHABSIM_SOURCE_DIR) / "scenarios/paper.rehab"));
}

TEST(PaperProtocol, HasTheEightConditionsWithTableOneGains) {
  const BatchPlan plan = planBatch({paperProtocolSource()}, {});
  ASSERT_EQ(plan.runs.size(), 8u) << plan.diagnostics;
  int loaded = 0, bsmc = 0, fast = 0;
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    const PlannedRun& run = plan.runs[i];
    ASSERT_TRUE(run.scenario) << run.invalid_reason;
    const Scenario& s = *run.scenario;
    io::BatchRow row;
    row.run_id = run.run_id;
    row.settings = run.settings;
    EXPECT_EQ(paperRunName(row), kRunNames[i]);
    loaded += s.load.kind == LoadKind::Ramp && s.load.ramp_to_N == 75.44 && s.load.ramp_duration_s == 15.0 ? 1 : 0;
    bsmc += s.controller.kind == ControllerKind::Bsmc ? 1 : 0;
    fast += s.gait.frequency_Hz == 0.5 ? 1 : 0;
    for (Joint j : kJoints) {
      EXPECT_EQ(s.controller.gains[j].rho, 0.025);  // Table 1
      EXPECT_EQ(s.controller.gains[j].alpha, 0.1);
    }
    EXPECT_EQ(s.gait.cycles, 3.0);
    EXPECT_EQ(s.exoskeleton.setup, Setup::Bench);
  }
  EXPECT_EQ(loaded, 4);
  EXPECT_EQ(bsmc, 4);
  EXPECT_EQ(fast, 4);
}

TEST(PaperProtocol, ItsRunsGoToOutPaper) {
  EXPECT_EQ(sourceStem(paperProtocolSource().name), "paper");
  EXPECT_EQ(sourceStem("scenarios/examples/load_sweep.rehab"), "load_sweep");
  EXPECT_EQ(sourceStem("<built-in>"), "<built-in>");
}

TEST(PaperProtocol, RunNamesFallBackToTheRunId) {
  io::BatchRow row;
  row.run_id = "paper_frequency-0.2hz";
  row.settings = {{"gait.frequency", "0.2 Hz"}};
  EXPECT_EQ(paperRunName(row), "paper_frequency-0.2hz");
  row.settings = {{"gait.frequency", "0.5 Hz"}, {"load", "ramp"}, {"controller", "smc"}};
  EXPECT_EQ(paperRunName(row), "smc_0.5hz_load");
}

// The golden file holds each run's metrics.json (without its "scenario"
// name and its "engine", always simbody here), keyed by the run's name in the table. It was first written by the
// C++ definition of the protocol that scenarios/paper.rehab replaced (commit
// 5aaf6ee: the move changed no number), and regenerated once on purpose when
// the zeta estimate learnt the acting command and the joint coupling
// (engine/control/zeta_estimator.h). JSON numbers are written in their shortest exact form, so
// the comparison is bit for bit. When the physics changes on purpose,
// regenerate it and review the diff:
//   REHABSIM_WRITE_GOLDEN=1 build/tests/rehabsim_app_tests --gtest_filter='PaperProtocol.Metrics*'
// (metric keys follow io/joint_metric_fields.h: a renamed key is renamed here too).
TEST(PaperProtocol, MetricsAreBitIdenticalToTheGoldenFileAndFoldersHoldTheScenario) {
  const fs::path out = fs::temp_directory_path() / ("rehabsim_paper_protocol_test_" + std::to_string(::getpid()));
  fs::remove_all(out);
  std::ostringstream table, err;
  ASSERT_EQ(runPaperProtocol(out.string(), 0, table, err), 0) << err.str();

  // The table: one row per run and joint, in the protocol's order.
  std::size_t at = 0;
  for (const char* name : kRunNames) {
    const std::size_t found = table.str().find(std::string("\n") + name + " ", at);
    ASSERT_NE(found, std::string::npos) << name << " missing or out of order in\n" << table.str();
    at = found + 1;
  }

  const io::BatchSummary summary = io::readBatchSummaryJson(out / "summary.json");
  ASSERT_EQ(summary.rows.size(), 8u);
  nlohmann::ordered_json produced = nlohmann::ordered_json::object();
  for (const io::BatchRow& row : summary.rows) {
    const fs::path folder = out / "paper" / row.run_id;
    SCOPED_TRACE(folder.string());
    EXPECT_EQ(readText(folder / "scenario.rehab"), dsl::embeddedPaperScenario());
    for (const char* file : {"timeseries.csv", "run.json", "reference.csv", "fit_summary.json"}) {
      EXPECT_TRUE(fs::exists(folder / file)) << file;
    }
    nlohmann::ordered_json metrics = nlohmann::ordered_json::parse(readText(folder / "metrics.json"));
    metrics.erase("scenario");
    EXPECT_EQ(metrics.at("engine"), "simbody");  // the protocol runs on the reference plant
    metrics.erase("engine");
    produced[paperRunName(row)] = metrics;

    const RunMetrics m = io::readMetricsJson(folder / "metrics.json");
    for (Joint j : kJoints) {
      EXPECT_TRUE(std::isfinite(m.joint[j].rmse_deg)) << name(j);
      EXPECT_LT(m.joint[j].max_abs_error_deg, 20.0) << name(j);
      EXPECT_LE(m.joint[j].worst_torque_used_fraction, 0.8) << name(j);
      EXPECT_GT(m.joint[j].worst_torque_used_fraction, 0.0) << name(j);
    }
  }

  if (std::getenv("REHABSIM_WRITE_GOLDEN") != nullptr) {
    std::ofstream(kGoldenFile, std::ios::binary) << produced.dump(2) << "\n";
    std::printf("wrote %s\n", kGoldenFile.string().c_str());
  }
  const nlohmann::json golden = nlohmann::json::parse(readText(kGoldenFile));
  ASSERT_EQ(golden.size(), 8u);
  for (const auto& [run, expected] : golden.items()) {
    ASSERT_TRUE(produced.contains(run)) << run;
    const nlohmann::json actual = produced[run];
    EXPECT_EQ(actual.size(), expected.size()) << run;
    for (const auto& [key, value] : expected.items()) {
      if (key != "joints") {
        EXPECT_EQ(actual.at(key), value) << run << " " << key;
        continue;
      }
      for (const auto& [joint, fields] : value.items()) {
        EXPECT_EQ(actual.at(key).at(joint).size(), fields.size()) << run << " " << joint;
        for (const auto& [field, number] : fields.items()) {
          // Exact: doubles compared with ==; printed with all 17 digits.
          const double want = number.get<double>();
          const double got = actual.at(key).at(joint).at(field).get<double>();
          EXPECT_EQ(got, want) << run << " " << joint << "." << field << ": "
                               << nlohmann::json(got).dump() << " != golden " << nlohmann::json(want).dump();
        }
      }
    }
  }
  fs::remove_all(out);
}

}  // namespace
}  // namespace rehab::app
