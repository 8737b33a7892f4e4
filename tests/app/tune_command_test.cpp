// `rehabsim tune --controller pid`: PID is tuned by the same procedure as the
// sliding-mode controllers (it was refused before), and its gains are written
// as a scenario fragment that loads back as a PID controller.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/commands.h"
#include "dsl/load_scenario.h"
#include "engine/tuning/gain_tuner.h"
#include "tests/app/command_runner.h"
#include "tests/support/scratch_folder.h"

namespace rehab::app {
namespace {

namespace fs = std::filesystem;

TEST(TuneCommand, TunesPidAndWritesAFragmentThatLoads) {
  rehab::testing::ScratchFolder scratch;
  // One 1 s gait cycle on the analytic reference: a short search.
  const fs::path file = scratch.path() / "fast_gait.rehab";
  std::ofstream(file) << "scenario \"fast gait\" {\n  reference { source = analytic }\n  gait { frequency = 1 Hz }\n}\n";
  const fs::path folder = scratch.path() / "tuned";
  const testing::CommandRun r = testing::runCommand(
      addTuneCommand, "tune", {file.string(), "--controller", "pid", "--engine", "fast", "-o", folder.string()});
  ASSERT_EQ(r.exit_code, kExitOk) << r.err;
  EXPECT_EQ(r.err.find("only the sliding-mode"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("controller pid {"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("kp = "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ki = "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("kd = "), std::string::npos) << r.out;

  const dsl::LoadResult loaded = dsl::loadScenarioFile(folder / "tuned_gains.rehab");
  ASSERT_TRUE(loaded.ok()) << loaded.formattedDiagnostics();
  ASSERT_EQ(loaded.runs.size(), 1u);
  const ControllerConfig& c = loaded.runs[0].scenario.controller;
  EXPECT_EQ(c.kind, ControllerKind::Pid);
  const PrimaryGain kp = primaryGain(ControllerKind::Pid);
  const std::vector<ShapeGain> shape = shapeGains(ControllerKind::Pid);
  for (Joint j : kJoints) {
    const ControllerGains& g = c.gains[j];
    EXPECT_GE(g.kp_Pa_per_rad, kp.min * 0.999) << name(j);
    EXPECT_LE(g.kp_Pa_per_rad, kp.max * 1.001) << name(j);
    // Printed to 4 digits: the ratios within the shape grids to 1e-3.
    EXPECT_GE(g.kd_Pa_s_per_rad / g.kp_Pa_per_rad, shape[0].grid.front() * 0.999) << name(j);
    EXPECT_LE(g.kd_Pa_s_per_rad / g.kp_Pa_per_rad, shape[0].grid.back() * 1.001) << name(j);
    EXPECT_GE(g.ki_Pa_per_rad_s / g.kp_Pa_per_rad, shape[1].grid.front() * 0.999) << name(j);
    EXPECT_LE(g.ki_Pa_per_rad_s / g.kp_Pa_per_rad, shape[1].grid.back() * 1.001) << name(j);
  }
  // The fragment's own kp was read, not the default of a pid controller.
  EXPECT_NE(c.gains.hip.kp_Pa_per_rad, defaultGains(ControllerKind::Pid).kp_Pa_per_rad);
}

}  // namespace
}  // namespace rehab::app
