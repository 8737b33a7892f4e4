// Which engine ran is recorded (metrics.json, the batch summary, the report)
// and chosen on the command line (--engine on run and batch); the batch's
// reference cache fits once per distinct fit input.
#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <unistd.h>

#include <gtest/gtest.h>

#include "app/batch_runner.h"
#include "app/commands.h"
#include "app/reference_cache.h"
#include "io/batch_summary.h"
#include "io/run_files.h"
#include "render/html_report.h"
#include "tests/app/command_runner.h"
#include "tests/support/read_text.h"

namespace rehab::app {
namespace {

namespace fs = std::filesystem;

using rehab::testing::readText;

fs::path scratch(const std::string& name) {
  const fs::path path = fs::temp_directory_path() / ("rehabsim_fastplant_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(path);
  fs::create_directories(path);
  return path;
}

// `rehabsim args...` in-process (args[0] the subcommand); `out` gets what it
// printed, standard output then standard error.
int runCommand(void (*add)(CLI::App&, Action&), std::vector<std::string> args, std::string& out) {
  const std::string name = args.front();
  args.erase(args.begin());
  const testing::CommandRun r = testing::runCommand(add, name, std::move(args));
  out = r.out + r.err;
  return r.exit_code;
}

TEST(EngineChoice, MetricsJsonSummaryAndReportNameTheEngine) {
  RunMetrics m;
  m.engine = PlantEngine::Fast;
  const std::string json = io::metricsJson(m, "x");
  EXPECT_NE(json.find("\"engine\": \"fast\""), std::string::npos) << json;
  const fs::path dir = scratch("metrics");
  std::ofstream(dir / "metrics.json") << json;
  EXPECT_EQ(io::readMetricsJson(dir / "metrics.json").engine, PlantEngine::Fast);

  io::BatchSummary summary;
  summary.total_runs = 1;
  io::BatchRow row;
  row.ok = true;
  row.metrics = m;
  summary.rows = {row};
  const std::string csv = io::batchSummaryCsv(summary);
  EXPECT_NE(csv.find(",engine,"), std::string::npos);
  EXPECT_NE(csv.find(",fast,"), std::string::npos) << csv;
  const fs::path json_file = dir / "summary.json";
  std::ofstream(json_file) << io::batchSummaryJson(summary);
  EXPECT_EQ(io::readBatchSummaryJson(json_file).rows.front().metrics.engine, PlantEngine::Fast);

  render::RunReport report;
  report.title = "x";
  report.metrics = m;
  EXPECT_NE(render::runReportHtml(report).find("on the fast plant"), std::string::npos);
  fs::remove_all(dir);
}

TEST(EngineChoice, RunTakesEngineFromTheCommandLine) {
  const fs::path dir = scratch("run");
  std::string out;
  const int code = runCommand(addRunCommand,
                              {"run", "--engine", "fast", "--duration", "1", "--set", "reference.source=analytic",
                               "--set", "output.report=no", "--set", "output.plots=no", "-o", dir.string()},
                              out);
  ASSERT_EQ(code, 0) << out;
  EXPECT_NE(out.find("engine: fast"), std::string::npos) << out;
  EXPECT_NE(readText(dir / "metrics.json").find("\"engine\": \"fast\""), std::string::npos);
  EXPECT_EQ(runCommand(addRunCommand, {"run", "--engine", "mujoco", "-o", dir.string()}, out), kExitUsage);
  fs::remove_all(dir);
}

TEST(EngineChoice, TheFastEngineRefusesWhatItCannotRepresentBeforeTheFit) {
  const fs::path dir = scratch("refuse");
  std::string out;
  const int code = runCommand(addRunCommand,
                              {"run", "--engine", "fast", "--duration", "1", "--set", "simulation.integrator=verlet",
                               "-o", dir.string()},
                              out);
  EXPECT_EQ(code, 1);
  EXPECT_NE(out.find("simulation.integrator = verlet"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "metrics.json"));
  fs::remove_all(dir);
}

TEST(EngineChoice, BatchTakesEngineFromTheCommandLine) {
  const fs::path dir = scratch("batch");
  std::ofstream(dir / "two.rehab") << "scenario \"two\" {\n  reference { source = analytic }\n"
                                      "  simulation { duration = 1 s }\n  output { timeseries = no }\n}\n"
                                      "sweep sensor.seed = [1, 2]\n";
  std::string out;
  const int code = runCommand(addBatchCommand,
                              {"batch", (dir / "two.rehab").string(), "--engine", "fast", "-j", "1", "-o",
                               (dir / "out").string()},
                              out);
  ASSERT_EQ(code, 0) << out;
  const io::BatchSummary summary = io::readBatchSummaryJson(dir / "out" / "summary.json");
  ASSERT_EQ(summary.rows.size(), 2u);
  for (const io::BatchRow& row : summary.rows) EXPECT_EQ(row.metrics.engine, PlantEngine::Fast);
  fs::remove_all(dir);
}

TEST(ReferenceCache, TheKeyKeepsWhatTheFitReadsOnly) {
  const std::string a = fitInputKey("f.rehab", {{"gait.frequency", "0.2 Hz"}, {"controller", "bsmc"}});
  EXPECT_EQ(a, fitInputKey("f.rehab", {{"gait.frequency", "0.2 Hz"}, {"controller", "smc"}}));
  EXPECT_EQ(a, fitInputKey("f.rehab", {{"gait.frequency", "0.2 Hz"}, {"sensor.seed", "7"},
                                       {"simulation.engine", "fast"}, {"controller.bsmc.rho", "0.1"}}));
  EXPECT_NE(a, fitInputKey("f.rehab", {{"gait.frequency", "0.5 Hz"}}));
  EXPECT_NE(a, fitInputKey("g.rehab", {{"gait.frequency", "0.2 Hz"}}));
  EXPECT_NE(fitInputKey("f.rehab", {{"session", "week 1"}}), fitInputKey("f.rehab", {{"session", "week 2"}}));
  EXPECT_NE(fitInputKey("f.rehab", {{"load", "none"}}), fitInputKey("f.rehab", {{"load", "ramp"}}));
}

TEST(ReferenceCache, BuildsOncePerKeyAcrossThreads) {
  ReferenceCache cache;
  std::atomic<int> builds{0};
  auto build = [&builds] {
    ++builds;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ReferenceStage stage;
    stage.ok = true;
    return stage;
  };
  std::vector<std::thread> threads;
  for (int i = 0; i < 8; ++i) {
    threads.emplace_back([&cache, &build, i] { EXPECT_TRUE(cache.get(i % 2 ? "odd" : "even", build).ok); });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(builds.load(), 2);
  EXPECT_EQ(cache.builds(), 2);
}

}  // namespace
}  // namespace rehab::app
