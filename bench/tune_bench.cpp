// `rehabsim tune` on one scenario: the default scenario (0.2 Hz, no load,
// fitted reference), bench and worn, BSMC, SMC and PID. The issue asks for under
// 60 s on 2 cores; the tuner is serial (one closed-loop run at a time).
#include <benchmark/benchmark.h>

#include "app/reference_stage.h"
#include "engine/tuning/gain_tuner.h"

namespace rehab {
namespace {

void BM_Tune(benchmark::State& state) {
  Scenario scenario;
  const ControllerKind kinds[] = {ControllerKind::Bsmc, ControllerKind::Smc, ControllerKind::Pid};
  scenario.controller.kind = kinds[state.range(0)];
  scenario.exoskeleton.setup = state.range(1) == 0 ? Setup::Bench : Setup::Worn;
  const ControllerGains g = defaultGains(scenario.controller.kind, scenario.exoskeleton.setup);
  scenario.controller.gains = {g, g};
  const app::ReferenceStage reference = app::buildReference(scenario);
  if (!reference.ok) {
    state.SkipWithError(reference.error.c_str());
    return;
  }
  std::size_t runs = 0;
  for (auto _ : state) {
    const TuneResult result = tuneGains(scenario, *reference.reference);
    runs = result.evaluations.size();
    benchmark::DoNotOptimize(result.objective);
  }
  state.counters["closed_loop_runs"] = static_cast<double>(runs);
}
BENCHMARK(BM_Tune)
    ->ArgsProduct({{0, 1, 2}, {0, 1}})
    ->ArgNames({"kind", "worn"})  // kind 0 bsmc, 1 smc, 2 pid
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace
}  // namespace rehab

BENCHMARK_MAIN();
