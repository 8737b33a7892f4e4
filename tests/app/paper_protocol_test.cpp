// The paper's 8 conditions on the default exoskeleton (engine core issue,
// "done when"): every run completes, errors stay bounded, and the reference
// needs at most 80 % of the available torque.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "app/paper_protocol.h"
#include "app/run_pipeline.h"

namespace rehab::app {
namespace {

TEST(PaperProtocol, HasTheEightConditions) {
  const std::vector<Scenario> runs = paperConditions();
  ASSERT_EQ(runs.size(), 8u);
  int loaded = 0, bsmc = 0, fast = 0;
  for (const Scenario& s : runs) {
    loaded += s.load.kind == LoadKind::Ramp && s.load.ramp_to_N == 75.44 ? 1 : 0;
    bsmc += s.controller.kind == ControllerKind::Bsmc ? 1 : 0;
    fast += s.gait.frequency_Hz == 0.5 ? 1 : 0;
    EXPECT_EQ(s.controller.gains.hip.rho, 0.025);  // Table 1
    EXPECT_EQ(s.controller.gains.hip.alpha, 0.1);
  }
  EXPECT_EQ(loaded, 4);
  EXPECT_EQ(bsmc, 4);
  EXPECT_EQ(fast, 4);
}

TEST(PaperProtocol, EveryConditionTracksWithBoundedErrorWithinTheTorqueBudget) {
  const auto root = std::filesystem::temp_directory_path() / "rehabsim_paper_protocol_test";
  std::filesystem::remove_all(root);
  for (const Scenario& s : paperConditions()) {
    const PipelineResult r = runPipeline(s, root / s.name, {true, {}});
    ASSERT_TRUE(r.ok) << s.name << ": " << r.error;
    for (Joint j : kJoints) {
      const JointMetrics& m = r.metrics.joint[j];
      EXPECT_TRUE(std::isfinite(m.rmse_deg)) << s.name;
      EXPECT_LT(m.max_abs_error_deg, 20.0) << s.name << " " << name(j);
      EXPECT_LE(m.worst_torque_used_fraction, 0.8) << s.name << " " << name(j);
      EXPECT_GT(m.worst_torque_used_fraction, 0.0) << s.name << " " << name(j);
    }
    EXPECT_TRUE(std::filesystem::exists(root / s.name / "timeseries.csv"));
    EXPECT_TRUE(std::filesystem::exists(root / s.name / "metrics.json"));
  }
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace rehab::app
