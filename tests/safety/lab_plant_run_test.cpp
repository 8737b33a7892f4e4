// The supervisor on the lab plant with no fault (plant.realism = lab): the
// worn leg of the default scenario runs its ITV regulators at their limit,
// which with the 600 kPa supply and the regulator's 0.1 MPa margin is
// 500 kPa. The knee's posterior muscle stalls there under set-points above
// it. That is a healthy regulator, so the supervisor must not act: the run
// is the same with it on and off. A supervisor that takes the supply as the
// highest output (valve_supply_margin = 0) stops it as a failed valve.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/safety/campaign.h"

namespace rehab {
namespace {

Scenario wornLabRun(const std::string& safety) {
  const std::string text =
      "scenario \"worn lab\" {\n"
      "  subject { mass = 70 kg  height = 1.72 m }\n"
      "  exoskeleton { setup = worn }\n"
      "  gait { profile = \"opensim_subject01\"  cycles = 1\n"
      "         hip.range = -13.5 deg .. 16.5 deg  knee.range = -40 deg .. 0 deg }\n"
      "  plant { realism = lab }\n"
      "  safety { " + safety + " }\n"
      "}\n";
  return testing::singleRun(text, "worn_lab.rehab");
}

std::vector<std::string> detections(const SimulationResult& r) {
  std::vector<std::string> found;
  for (const RunEvent& e : r.record.events) {
    if (e.kind == EventKind::Detection) found.push_back(e.source + ": " + e.detail);
  }
  return found;
}

TEST(LabPlantRun, TheWornLegOnLabRegulatorsIsNotStoppedWithoutAFault) {
  const Scenario on = wornLabRun("supervisor = on");
  const Scenario off = wornLabRun("supervisor = off");
  const Reference& reference = testing::conditionReference(on);
  const SimulationResult a = simulate(on, reference);
  const SimulationResult b = simulate(off, reference);
  EXPECT_TRUE(detections(a).empty()) << detections(a).front();
  for (Joint j : kJoints) {
    EXPECT_EQ(a.metrics.joint[j].rmse_deg, b.metrics.joint[j].rmse_deg) << name(j);
    EXPECT_EQ(a.metrics.joint[j].chattering_kPa_per_s, b.metrics.joint[j].chattering_kPa_per_s) << name(j);
  }
  // The stall is there: some muscle pressure sits near 500 kPa.
  double highest_Pa = 0.0;
  for (const RunSample& s : a.record.samples) {
    for (Joint j : kJoints) {
      highest_Pa = std::max({highest_Pa, s.joint[j].anterior_pressure_Pa, s.joint[j].posterior_pressure_Pa});
    }
  }
  EXPECT_GT(highest_Pa, 480.0e3);
  EXPECT_LT(highest_Pa, 500.0e3 + 1.0);

  const SimulationResult unaware = simulate(wornLabRun("supervisor = on  valve_supply_margin = 0 kPa"), reference);
  ASSERT_FALSE(detections(unaware).empty());
  EXPECT_NE(detections(unaware).front().find("valve"), std::string::npos) << detections(unaware).front();
}

}  // namespace
}  // namespace rehab
