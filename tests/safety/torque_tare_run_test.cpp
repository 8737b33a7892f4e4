// The torque tare in a whole run (engine/sim/simulation.cpp gives the
// supervisor the design model's own rest pressures): true muscles E2 under
// the nominal design model, on the paper condition 0.5 Hz / ramp / BSMC,
// start at rest with their valves near their limits. Untared, the design
// pair reads the hip cuff above 250 N at t = 0 and the run is stopped at
// handover; tared, the rest is not a detection.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/safety/campaign.h"

namespace rehab {
namespace {

// The paper condition 0.5 Hz / no load / BSMC, one cycle; `muscles`: the
// true muscle set drawn (the design model stays nominal), none: the nominal
// run, on which the condition's reference is fitted (the designer's fit).
Scenario conditionRun(const std::string& muscles, const std::string& tare) {
  return testing::singleRun(testing::nominalDesignPaperCycle("supervisor = on  torque_tare = " + tare, muscles),
                            "tare.rehab",
                            {"gait.frequency=0.5Hz", "load=none", "controller=bsmc", "simulation.engine=fast"});
}

Scenario weakMusclesRun(const std::string& tare) { return conditionRun("E2", tare); }

const Reference& nominalReference() {
  static const Scenario nominal = conditionRun("", "handover");
  return testing::conditionReference(nominal);
}

// The first torque or cuff-force detection's time, -1 without one.
double torqueDetection_s(const SimulationResult& r, std::string* detail) {
  for (const RunEvent& e : r.record.events) {
    if (e.kind != EventKind::Detection) continue;
    if (e.detail.rfind("cuff force", 0) == 0 || e.detail.rfind("device torque", 0) == 0) {
      *detail = e.source + ": " + e.detail;
      return e.time_s;
    }
  }
  return -1.0;
}

TEST(TorqueTareRun, WeakTrueMusclesAreStoppedAtHandoverUntaredAndNotWithTheTare) {
  const Scenario untared = weakMusclesRun("none");
  const SimulationResult a = simulate(untared, nominalReference());
  std::string detail;
  EXPECT_EQ(torqueDetection_s(a, &detail), 0.0) << detail;

  const Scenario tared = weakMusclesRun("handover");
  const SimulationResult b = simulate(tared, nominalReference());
  // Later detections may come (the design muscles' gain error over-reports
  // every torque change of a weaker true set: the safe side), none at rest.
  EXPECT_NE(torqueDetection_s(b, &detail), 0.0) << detail;
  // The one event at t = 0 is the start's own: E2 cannot hold the start pose.
  for (const RunEvent& e : b.record.events) {
    if (e.source != "start") EXPECT_GT(e.time_s, 0.0) << e.source << ": " << e.detail;
  }
}

}  // namespace
}  // namespace rehab
