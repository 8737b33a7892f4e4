// `rehabsim render RUN_DIR` on a run folder written the way the pipeline
// writes it.
#include <gtest/gtest.h>

#include "app/commands.h"
#include "render/png_codec.h"
#include "tests/render/run_folder_fixture.h"

namespace rehab::app {
namespace {

namespace fs = std::filesystem;

int runRender(std::vector<std::string> args) {
  CLI::App root{"rehabsim"};
  Action action;
  addRenderCommand(root, action);
  args.insert(args.begin(), "render");
  std::reverse(args.begin(), args.end());  // CLI11 parses a reversed vector
  try {
    root.parse(args);
  } catch (const CLI::ParseError&) {
    return kExitUsage;
  }
  return action ? action() : kExitUsage;
}

TEST(RenderCommand, DrawsPlotsFramesAndReportOfARunFolder) {
  testing::ScratchFolder scratch;
  const RunRecord r = testing::syntheticRun(2.0);
  testing::writeRunFolder(scratch.path(), r, testing::syntheticMetrics(r), "scenario \"cli\" {}\n");
  ASSERT_EQ(runRender({scratch.path().string(), "--fps", "4", "--width", "160", "--height", "120"}), kExitOk);
  EXPECT_TRUE(fs::exists(scratch.path() / "report.html"));
  EXPECT_TRUE(fs::exists(scratch.path() / "plots" / "angles.svg"));
  EXPECT_EQ(render::readPng(scratch.path() / "frames" / "frame_00008.png").width, 160);
  EXPECT_FALSE(fs::exists(scratch.path() / "frames" / "frame_00009.png"));
  EXPECT_FALSE(fs::exists(scratch.path() / "motion.mot"));  // only with --motion
  EXPECT_NE(testing::readText(scratch.path() / "report.html").find("scenario &quot;cli&quot;"), std::string::npos);
}

TEST(RenderCommand, OnlyWhatTheFlagsAsk) {
  testing::ScratchFolder scratch;
  const RunRecord r = testing::syntheticRun(1.0);
  testing::writeRunFolder(scratch.path(), r, testing::syntheticMetrics(r));
  ASSERT_EQ(runRender({scratch.path().string(), "--motion"}), kExitOk);
  EXPECT_TRUE(fs::exists(scratch.path() / "motion.mot"));
  EXPECT_FALSE(fs::exists(scratch.path() / "report.html"));
  EXPECT_FALSE(fs::exists(scratch.path() / "frames"));
}

TEST(RenderCommand, MissingOrBrokenFolderFailsWithoutWriting) {
  testing::ScratchFolder scratch;
  EXPECT_EQ(runRender({(scratch.path() / "absent").string()}), kExitFailure);
  // A folder without metrics.json.
  const RunRecord r = testing::syntheticRun(1.0);
  testing::writeRunFolder(scratch.path(), r, testing::syntheticMetrics(r));
  fs::remove(scratch.path() / "metrics.json");
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(runRender({scratch.path().string()}), kExitFailure);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("metrics.json"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(scratch.path() / "report.html"));
  EXPECT_FALSE(fs::exists(scratch.path() / "plots"));
  EXPECT_EQ(runRender({scratch.path().string(), "--fps", "0"}), kExitUsage);
}

}  // namespace
}  // namespace rehab::app
