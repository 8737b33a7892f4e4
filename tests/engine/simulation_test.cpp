// The sampled closed loop on the Simbody plant.
#include <cmath>

#include <gtest/gtest.h>

#include "engine/model/units.h"
#include "engine/reference/analytic_reference.h"
#include "engine/sim/simulation.h"

namespace rehab {
namespace {

// PID with all gains zero commands u = 0 at every sample.
Scenario zeroCommandScenario() {
  Scenario s;
  s.controller.kind = ControllerKind::Pid;
  for (Joint j : kJoints) s.controller.gains[j] = ControllerGains{};
  for (Joint j : kJoints) {
    s.controller.gains[j].kp_Pa_per_rad = 0.0;
    s.controller.gains[j].ki_Pa_per_rad_s = 0.0;
    s.controller.gains[j].kd_Pa_s_per_rad = 0.0;
  }
  return s;
}

TEST(Simulation, StartPoseHoldsWithZeroCommand) {
  for (bool loaded : {false, true}) {
    Scenario s = zeroCommandScenario();
    s.simulation.duration_s = 1.0;
    if (loaded) {
      s.load.kind = LoadKind::Constant;
      s.load.constant_N = 75.44;
    }
    const AnalyticReference reference(s.gait);
    const SimulationResult r = simulate(s, reference);
    ASSERT_EQ(r.record.samples.size(), 201u);
    for (Joint j : kJoints) {
      const double start = r.record.samples.front().joint[j].angle_rad;
      double drift_deg = 0.0;
      for (const RunSample& sample : r.record.samples) {
        drift_deg = std::max(drift_deg, std::abs(sample.joint[j].angle_rad - start) * units::kRadToDeg);
        EXPECT_EQ(sample.joint[j].command_Pa, 0.0);
      }
      EXPECT_LT(drift_deg, 0.01) << name(j) << (loaded ? " loaded" : "");
    }
    // The hip must push against the load to hold the extended leg forward.
    if (loaded) EXPECT_GT(r.setup_anterior_offset_Pa_hip, 0.0);
  }
}

TEST(Simulation, IdenticalRunsGiveBitIdenticalMetrics) {
  Scenario s;
  s.simulation.duration_s = 2.0;
  s.sensor.noise_std_rad = units::deg(0.05);
  const AnalyticReference reference(s.gait);
  const SimulationResult a = simulate(s, reference);
  const SimulationResult b = simulate(s, reference);
  for (Joint j : kJoints) {
    EXPECT_EQ(a.metrics.joint[j].rmse_deg, b.metrics.joint[j].rmse_deg);
    EXPECT_EQ(a.metrics.joint[j].ise_deg2_s, b.metrics.joint[j].ise_deg2_s);
    EXPECT_EQ(a.metrics.joint[j].iae_deg_s, b.metrics.joint[j].iae_deg_s);
    EXPECT_EQ(a.metrics.joint[j].chattering_kPa_per_s, b.metrics.joint[j].chattering_kPa_per_s);
  }
  ASSERT_EQ(a.record.samples.size(), b.record.samples.size());
  EXPECT_EQ(a.record.samples.back().joint.knee.angle_rad, b.record.samples.back().joint.knee.angle_rad);
}

TEST(Simulation, DivergenceIsReportedWithTimeAndQuantity) {
  // One explicit Runge-Kutta step per 40 ms sample is outside the stability
  // region of the muscles' damping (about 140 1/s at the knee): the
  // integration blows up, and the run must stop at once and say so.
  Scenario s;
  s.simulation.sample_time_s = 0.04;
  s.simulation.duration_s = 10.0;
  const AnalyticReference reference(s.gait);
  try {
    simulate(s, reference);
    FAIL() << "expected the run to diverge";
  } catch (const SimulationDiverged& e) {
    EXPECT_GT(e.time_s(), 0.0);
    EXPECT_LT(e.time_s(), 10.0);
    EXPECT_EQ(e.quantity().rfind("hip velocity [deg/s]", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("diverged at t = "), std::string::npos);
  }
}

TEST(Simulation, JointBeyondTheDivergenceLimitStopsTheRun) {
  Scenario s;
  s.simulation.divergence_limit_rad = units::deg(10.0);  // the hip reference itself reaches 16.5 deg
  const AnalyticReference reference(s.gait);
  try {
    simulate(s, reference);
    FAIL() << "expected the run to stop";
  } catch (const SimulationDiverged& e) {
    EXPECT_EQ(e.quantity(), "hip angle [deg]");
    EXPECT_EQ(e.time_s(), 0.0);  // the start pose is already beyond 10 deg
  }
}

// The default integration (one fixed third-order Runge-Kutta step per 5 ms
// sample) against an error-controlled Runge-Kutta-Merson run at 1e-8: the
// recorded angles of the closed loop agree to within 0.01 deg over two
// cycles of the fast, loaded paper condition.
TEST(Simulation, FixedStepIntegrationIsAccurate) {
  Scenario fast;
  fast.gait.frequency_Hz = 0.5;
  fast.simulation.duration_s = 4.0;
  fast.load.kind = LoadKind::Ramp;
  fast.load.ramp_to_N = 75.44;
  fast.load.ramp_duration_s = 4.0;
  Scenario exact = fast;
  exact.simulation.integrator = IntegratorKind::RungeKuttaMerson;
  exact.simulation.fixed_steps_per_sample = 0;
  exact.simulation.accuracy = 1e-8;
  const AnalyticReference reference(fast.gait);
  const SimulationResult a = simulate(fast, reference);
  const SimulationResult b = simulate(exact, reference);
  ASSERT_EQ(a.record.samples.size(), b.record.samples.size());
  double worst_deg = 0.0;
  for (std::size_t k = 0; k < a.record.samples.size(); ++k) {
    for (Joint j : kJoints) {
      worst_deg = std::max(worst_deg, std::abs(a.record.samples[k].joint[j].angle_rad -
                                               b.record.samples[k].joint[j].angle_rad) * units::kRadToDeg);
    }
  }
  EXPECT_LT(worst_deg, 0.01);
  RecordProperty("worst_angle_difference_deg", std::to_string(worst_deg));
}

}  // namespace
}  // namespace rehab
