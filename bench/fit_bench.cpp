// Reference fits of the paper's four plant conditions (0.2 / 0.5 Hz, no load or
// a load ramped to 75.44 N at the ankle; bench set-up, default exoskeleton),
// taken from the built-in scenarios/paper.rehab (its BSMC runs; the fit does
// not depend on the controller): 2 joints, 8 harmonics, 200 collocation
// points. Target: under 50 ms.
#include <benchmark/benchmark.h>

#include <stdexcept>
#include <string>

#include "dsl/embedded_scenarios.h"
#include "dsl/load_scenario.h"
#include "engine/reference/fit_reference.h"
#include "io/gait_loader.h"

namespace {

// The paper's run at this frequency and load, with BSMC.
rehab::Scenario paperScenario(double frequency_Hz, bool loaded) {
  const rehab::dsl::LoadResult paper =
      rehab::dsl::loadScenarioText(rehab::dsl::embeddedPaperScenario(), rehab::dsl::kEmbeddedPaperName);
  for (const rehab::dsl::ScenarioRun& run : paper.runs) {
    const rehab::Scenario& s = run.scenario;
    if (s.gait.frequency_Hz == frequency_Hz && (s.load.kind != rehab::LoadKind::None) == loaded &&
        s.controller.kind == rehab::ControllerKind::Bsmc) {
      return s;
    }
  }
  throw std::logic_error("the built-in paper.rehab has no such condition");
}

void fitOnce(benchmark::State& state, double frequency_Hz, bool loaded) {
  const rehab::GaitProfile profile =
      rehab::io::loadBuiltinGaitProfile("opensim_subject01", std::string(REHABSIM_SOURCE_DIR) + "/gait_data");
  const rehab::Scenario scenario = paperScenario(frequency_Hz, loaded);
  rehab::FitResult fit;
  for (auto _ : state) {
    fit = rehab::fitReference(scenario, profile);
    benchmark::DoNotOptimize(fit.reference);
  }
  if (!fit.feasible) state.SkipWithError(fit.message.c_str());
  state.counters["ipopt_iterations"] = fit.summary.iterations;
  state.counters["ipopt_solves"] = fit.summary.solves;
  state.counters["hip_rms_deg"] = fit.summary.residual_rms_deg.hip;
  state.counters["knee_rms_deg"] = fit.summary.residual_rms_deg.knee;
  state.counters["knee_torque_fraction"] = fit.summary.torque_fraction.knee;
}

void BM_Fit_02Hz_NoLoad(benchmark::State& s) { fitOnce(s, 0.2, false); }
void BM_Fit_02Hz_Load(benchmark::State& s) { fitOnce(s, 0.2, true); }
void BM_Fit_05Hz_NoLoad(benchmark::State& s) { fitOnce(s, 0.5, false); }
void BM_Fit_05Hz_Load(benchmark::State& s) { fitOnce(s, 0.5, true); }

}  // namespace

BENCHMARK(BM_Fit_02Hz_NoLoad)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Fit_02Hz_Load)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Fit_05Hz_NoLoad)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Fit_05Hz_Load)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
