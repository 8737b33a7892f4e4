// `rehabsim run`: writes the report and its plots by default and prints the
// report's path last; output.directory chooses the folder unless -o is given.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/batch_runner.h"
#include "app/commands.h"
#include "io/run_folder.h"
#include "tests/app/command_runner.h"
#include "tests/support/scratch_folder.h"

namespace rehab::app {
namespace {

namespace fs = std::filesystem;

using testing::CommandRun;

CommandRun runRun(std::vector<std::string> args) {
  return testing::runCommand(addRunCommand, "run", std::move(args));
}

std::string lastLine(const std::string& text) {
  std::istringstream lines(text);
  std::string line, last;
  while (std::getline(lines, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

// A short scenario file in `folder`, with `extra` inside its block.
fs::path writeScenario(const fs::path& folder, const std::string& extra) {
  const fs::path file = folder / "short.rehab";
  std::ofstream(file) << "scenario \"short\" {\n  reference { source = analytic }\n  simulation { duration = 0.5 s }\n"
                      << extra << "}\n";
  return file;
}

TEST(RunCommand, WritesTheReportAndPlotsByDefaultAndPrintsItsPathLast) {
  rehab::testing::ScratchFolder scratch;
  const fs::path folder = scratch.path() / "out";
  const CommandRun r = runRun({"--duration", "0.5", "-o", folder.string()});
  ASSERT_EQ(r.exit_code, kExitOk) << r.err;
  EXPECT_TRUE(fs::is_regular_file(folder / io::run_folder::kReport));
  EXPECT_TRUE(fs::is_regular_file(folder / "plots" / "angles.svg"));
  EXPECT_FALSE(fs::exists(folder / io::run_folder::kFrames));  // opt-in
  EXPECT_FALSE(fs::exists(folder / io::run_folder::kMotion));  // opt-in
  EXPECT_EQ(lastLine(r.out), "report: " + (folder / io::run_folder::kReport).string()) << r.out;
  EXPECT_NE(r.out.find("knee"), std::string::npos) << r.out;  // the metrics table before it

  // -q: no scenario line, the table and still the report's path, last.
  const CommandRun quiet = runRun({"--duration", "0.5", "-q", "-o", folder.string()});
  ASSERT_EQ(quiet.exit_code, kExitOk) << quiet.err;
  EXPECT_EQ(quiet.out.find("scenario:"), std::string::npos) << quiet.out;
  EXPECT_EQ(lastLine(quiet.out), "report: " + (folder / io::run_folder::kReport).string()) << quiet.out;
}

TEST(RunCommand, TheScenarioCanTurnTheReportOff) {
  rehab::testing::ScratchFolder scratch;
  const fs::path file = writeScenario(scratch.path(), "  output { report = no  plots = no }\n");
  const fs::path folder = scratch.path() / "out";
  const CommandRun r = runRun({file.string(), "-o", folder.string()});
  ASSERT_EQ(r.exit_code, kExitOk) << r.err;
  EXPECT_TRUE(fs::is_regular_file(folder / io::run_folder::kMetrics));
  EXPECT_FALSE(fs::exists(folder / io::run_folder::kReport));
  EXPECT_FALSE(fs::exists(folder / "plots"));
  EXPECT_EQ(r.out.find("report:"), std::string::npos) << r.out;

  // The same from the command line.
  const fs::path other = scratch.path() / "other";
  const CommandRun s = runRun({"--duration", "0.5", "--set", "output.report=no", "-o", other.string()});
  ASSERT_EQ(s.exit_code, kExitOk) << s.err;
  EXPECT_FALSE(fs::exists(other / io::run_folder::kReport));
  EXPECT_TRUE(fs::exists(other / "plots"));
}

TEST(RunCommand, WritesToTheScenariosOutputDirectoryRelativeToItsFile) {
  rehab::testing::ScratchFolder scratch;
  const fs::path file = writeScenario(scratch.path(), "  output { directory = \"results/short\" }\n");
  // From another working folder: the directory is the file's, not the cwd's.
  const fs::path cwd = fs::current_path();
  fs::create_directories(scratch.path() / "elsewhere");
  fs::current_path(scratch.path() / "elsewhere");
  const CommandRun r = runRun({file.string()});
  fs::current_path(cwd);
  ASSERT_EQ(r.exit_code, kExitOk) << r.err;
  const fs::path folder = scratch.path() / "results" / "short";
  EXPECT_TRUE(fs::is_regular_file(folder / io::run_folder::kMetrics));
  EXPECT_TRUE(fs::is_regular_file(folder / io::run_folder::kReport));
  EXPECT_FALSE(fs::exists(scratch.path() / "elsewhere" / "out"));
  EXPECT_NE(r.out.find("(output: " + folder.string()), std::string::npos) << r.out;
  EXPECT_EQ(lastLine(r.out), "report: " + (folder / io::run_folder::kReport).string()) << r.out;
}

TEST(RunCommand, TheOutputOptionWinsOverOutputDirectory) {
  rehab::testing::ScratchFolder scratch;
  const fs::path file = writeScenario(scratch.path(), "  output { directory = \"from_file\" }\n");
  const fs::path folder = scratch.path() / "from_option";
  const CommandRun r = runRun({file.string(), "-o", folder.string()});
  ASSERT_EQ(r.exit_code, kExitOk) << r.err;
  EXPECT_TRUE(fs::is_regular_file(folder / io::run_folder::kMetrics));
  EXPECT_FALSE(fs::exists(scratch.path() / "from_file"));
}

TEST(RunCommand, AnEmptyOutputDirectoryIsAnErrorAtItsPlace) {
  rehab::testing::ScratchFolder scratch;
  const fs::path file = writeScenario(scratch.path(), "  output { directory = \"\" }\n");
  const CommandRun r = runRun({file.string(), "-o", (scratch.path() / "out").string()});
  EXPECT_EQ(r.exit_code, kExitFailure);
  EXPECT_NE(r.err.find("short.rehab:4:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("needs a folder name"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(scratch.path() / "out"));
}

// A batch writes each run under its own -o folder: output.directory would
// send a sweep's runs to one folder, so the batch ignores it and says so.
TEST(BatchOutputDirectory, IsIgnoredWithAWarningNamingTheFile) {
  rehab::testing::ScratchFolder scratch;
  const fs::path file = writeScenario(scratch.path(), "  output { directory = \"results\" }\n");
  BatchOptions options;
  options.inputs = {file.string()};
  options.output = (scratch.path() / "batch").string();
  options.jobs = 1;
  std::ostringstream out, err;
  ASSERT_EQ(runBatch(options, out, err), 0) << err.str();
  EXPECT_NE(err.str().find(file.string() + ": warning: output.directory is ignored by `rehabsim batch`"),
            std::string::npos)
      << err.str();
  EXPECT_FALSE(fs::exists(scratch.path() / "results"));
  EXPECT_TRUE(fs::is_regular_file(scratch.path() / "batch" / "short" / "short" / io::run_folder::kMetrics));
  // Batch runs keep the engine's output defaults: no report per run.
  EXPECT_FALSE(fs::exists(scratch.path() / "batch" / "short" / "short" / io::run_folder::kReport));
}

}  // namespace
}  // namespace rehab::app
