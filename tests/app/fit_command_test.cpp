// `rehabsim fit` driven in-process.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "app/commands.h"

namespace rehab::app {
namespace {

struct CommandRun {
  int exit_code = -1;
  std::string out;
};

CommandRun runFitCommand(std::vector<std::string> args) {
  CLI::App root;
  Action action;
  addFitCommand(root, action);
  args.insert(args.begin(), "fit");
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  root.parse(reversed);
  CommandRun run;
  ::testing::internal::CaptureStdout();
  run.exit_code = action();
  std::fflush(stdout);
  run.out = ::testing::internal::GetCapturedStdout();
  return run;
}

TEST(FitCommand, PrintsTheSummaryWithTheTorqueMarginAndWritesReferenceCsv) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "rehabsim_fit_command_test";
  std::filesystem::remove_all(folder);
  const CommandRun run = runFitCommand({"--frequency", "0.5", "--load", "ramp", "-o", folder.string()});
  EXPECT_EQ(run.exit_code, kExitOk) << run.out;
  EXPECT_NE(run.out.find("fit: feasible"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("knee torque margin"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("% of available torque"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("load used for torque    75.44 N"), std::string::npos) << run.out;
  std::ifstream csv(folder / "reference.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("time_s,hip_angle_deg,", 0), 0u) << header;
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_GT(rows, 400);  // at least 2 s at 5 ms
  std::filesystem::remove_all(folder);
}

TEST(FitCommand, InfeasibleScenarioFailsWithoutOutput) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "rehabsim_fit_command_infeasible";
  std::filesystem::remove_all(folder);
  const CommandRun run = runFitCommand({"--frequency", "0.5", "--load", "constant:200", "-o", folder.string()});
  EXPECT_EQ(run.exit_code, kExitFailure);
  EXPECT_NE(run.out.find("fit: INFEASIBLE"), std::string::npos) << run.out;
  EXPECT_FALSE(std::filesystem::exists(folder / "reference.csv"));
}

}  // namespace
}  // namespace rehab::app
