// The valve compensation `predictor` (controller.valve_compensation,
// engine/control/dead_time_predictor.h) on the default scenario (70 kg,
// 0.2 Hz, the fitted default gait), worn and bench, BSMC and SMC: the knee's
// lag behind its reference and the RMSE are smaller with it than without,
// and `none` is the run without the key.
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "engine/reference/fit_reference.h"
#include "engine/sim/simulation.h"
#include "io/gait_loader.h"

namespace rehab {
namespace {

Scenario defaultOn(Setup setup, ControllerKind kind, ValveCompensation compensation) {
  Scenario s;
  s.subject.mass_kg = 70.0;
  s.exoskeleton.setup = setup;
  s.gait.frequency_Hz = 0.2;
  s.gait.cycles = 2.0;
  s.simulation.engine = PlantEngine::Fast;  // equals Simbody (tests/fastplant)
  s.controller.kind = kind;
  s.controller.gains = {defaultGains(kind, setup), defaultGains(kind, setup)};
  s.controller.valve_compensation = {compensation, compensation};
  return s;
}

Scenario wornDefault(ControllerKind kind, ValveCompensation compensation) {
  return defaultOn(Setup::Worn, kind, compensation);
}

SimulationResult run(const Scenario& s) {
  const GaitProfile profile =
      io::loadBuiltinGaitProfile("opensim_subject01", std::string(REHABSIM_SOURCE_DIR) + "/gait_data");
  const FitResult fit = fitReference(s, profile);
  if (!fit.feasible) throw std::runtime_error(fit.message);
  return simulate(s, *fit.reference);
}

// The lag [s] of the angle behind the reference: the peak of their
// cross-correlation (means removed) over shifts of 0 .. 100 ms, refined to a
// fraction of a sample by the parabola through the peak and its neighbours.
double lag_s(const RunRecord& record, Joint j) {
  const std::size_t n = record.samples.size();
  double mean_ref = 0.0, mean_angle = 0.0;
  for (const RunSample& s : record.samples) {
    mean_ref += s.joint[j].reference_rad / n;
    mean_angle += s.joint[j].angle_rad / n;
  }
  const int max_shift = static_cast<int>(std::lround(0.1 / record.sample_time_s));
  std::vector<double> c(max_shift + 1, 0.0);
  for (int m = 0; m <= max_shift; ++m) {
    for (std::size_t k = 0; k + m < n; ++k) {
      c[m] += (record.samples[k].joint[j].reference_rad - mean_ref) *
              (record.samples[k + m].joint[j].angle_rad - mean_angle);
    }
    c[m] /= static_cast<double>(n - m);
  }
  int peak = 0;
  for (int m = 1; m <= max_shift; ++m) if (c[m] > c[peak]) peak = m;
  double fraction = 0.0;
  if (peak > 0 && peak < max_shift) {
    const double curvature = c[peak - 1] - 2.0 * c[peak] + c[peak + 1];
    if (curvature < 0.0) fraction = 0.5 * (c[peak - 1] - c[peak + 1]) / curvature;
  }
  return (peak + fraction) * record.sample_time_s;
}

struct LagAndError {
  double knee_lag_ms;
  double knee_rmse_deg;
  double hip_rmse_deg;
};

LagAndError measure(const Scenario& s, const char* what) {
  const SimulationResult r = run(s);
  const LagAndError m{1e3 * lag_s(r.record, Joint::Knee), r.metrics.joint.knee.rmse_deg, r.metrics.joint.hip.rmse_deg};
  std::printf("%s: knee lag %.2f ms, RMSE hip / knee %.3f / %.3f deg\n", what, m.knee_lag_ms, m.hip_rmse_deg,
              m.knee_rmse_deg);
  return m;
}

// Measured over 2 cycles: BSMC knee lag 11.78 -> 3.04 ms, RMSE 0.459 -> 0.270
// deg (the predictor before the design-gain prediction: 6.60 ms, 0.351 deg).
TEST(ValvePredictor, ShortensTheWornBsmcKneeLag) {
  const LagAndError off = measure(wornDefault(ControllerKind::Bsmc, ValveCompensation::None), "worn BSMC, none");
  const LagAndError on = measure(wornDefault(ControllerKind::Bsmc, ValveCompensation::Predictor), "worn BSMC, predictor");
  EXPECT_LT(on.knee_lag_ms, off.knee_lag_ms - 5.0);
  EXPECT_LT(on.knee_rmse_deg, 0.7 * off.knee_rmse_deg);
}

// SMC. On the bench at its default gains the predictor shortens the knee's
// lag and lowers both joints' RMSE (measured over 2 cycles: knee lag 13.76 ->
// 11.23 ms, RMSE hip / knee 0.140 / 0.821 -> 0.047 / 0.444 deg). Worn, SMC's default gains were tuned in the delayed
// loop and are worse in the loop without the dead time (a valve without
// dead time: 0.122 / 1.003 deg against 0.091 / 0.720 with it), so the worn
// run uses the gains `rehabsim tune --controller smc --set
// exoskeleton.setup=worn --set controller.valve_compensation=predictor
// --engine fast` chose (k_s = 38.12, input_gain_scale = 0.6516), against
// the worn default run without the predictor (knee lag 19.68 -> 10.97 ms,
// RMSE 0.082 / 0.710 -> 0.063 / 0.481 deg). Undo the design-gain
// prediction and the drift over the horizon and the bench knee RMSE is 2.19
// deg, undo the drift alone and it is 1.05, move it in the prediction only
// and it is 0.84, against 0.79 without the predictor (3 cycles, drift step
// unfiltered; engine/control/README.md).
TEST(ValvePredictor, ShortensTheSmcKneeLagAndLowersItsError) {
  const LagAndError off = measure(defaultOn(Setup::Bench, ControllerKind::Smc, ValveCompensation::None), "bench SMC, none");
  const LagAndError on =
      measure(defaultOn(Setup::Bench, ControllerKind::Smc, ValveCompensation::Predictor), "bench SMC, predictor");
  EXPECT_LT(on.knee_lag_ms, off.knee_lag_ms - 1.5);
  EXPECT_LT(on.knee_rmse_deg, 0.7 * off.knee_rmse_deg);
  EXPECT_LT(on.hip_rmse_deg, 0.7 * off.hip_rmse_deg);

  const LagAndError worn_off = measure(wornDefault(ControllerKind::Smc, ValveCompensation::None), "worn SMC, none");
  Scenario tuned = wornDefault(ControllerKind::Smc, ValveCompensation::Predictor);
  for (Joint j : kJoints) {
    tuned.controller.gains[j].k_s = 38.12;
    tuned.controller.gains[j].input_gain_scale = 0.6516;
  }
  const LagAndError worn_on = measure(tuned, "worn SMC, predictor, tuned with it");
  EXPECT_LT(worn_on.knee_lag_ms, worn_off.knee_lag_ms - 4.0);
  EXPECT_LT(worn_on.knee_rmse_deg, 0.8 * worn_off.knee_rmse_deg);
  EXPECT_LT(worn_on.hip_rmse_deg, 0.9 * worn_off.hip_rmse_deg);
}

// `none` on both joints is the run without the key, sample for sample (that
// it is also the code before the predictor existed was checked against the
// previous build's output: engine/control/README.md).
TEST(ValvePredictor, NoneIsTheDefaultRun) {
  Scenario plain = wornDefault(ControllerKind::Bsmc, ValveCompensation::None);
  plain.controller.valve_compensation = Scenario{}.controller.valve_compensation;
  const SimulationResult a = run(plain);
  const SimulationResult b = run(wornDefault(ControllerKind::Bsmc, ValveCompensation::None));
  ASSERT_EQ(a.record.samples.size(), b.record.samples.size());
  for (std::size_t k = 0; k < a.record.samples.size(); ++k) {
    for (Joint j : kJoints) ASSERT_EQ(a.record.samples[k].joint[j].command_Pa, b.record.samples[k].joint[j].command_Pa);
  }
  // And the predictor does change the run (the test above would not fail otherwise).
  const SimulationResult on = run(wornDefault(ControllerKind::Bsmc, ValveCompensation::Predictor));
  EXPECT_NE(on.metrics.joint.knee.rmse_deg, a.metrics.joint.knee.rmse_deg);
}

}  // namespace
}  // namespace rehab
