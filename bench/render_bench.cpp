// Speed of the off-screen renderer and the report (issue 5 targets): frames
// per second at 640x480 with software rendering (>= 30), and plots + report
// of a 15 s run, 3000 samples at 5 ms (< 2 s).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "render/frame_renderer.h"
#include "render/png_codec.h"
#include "render/run_visuals.h"
#include "tests/render/synthetic_run.h"

namespace {

using namespace rehab;

const RunRecord& fifteenSecondRun() {
  static const RunRecord record = testing::syntheticRun(15.0, 0.005);
  return record;
}

// GL scene + cairo overlay into memory.
void BM_RenderFrame640x480(benchmark::State& state) {
  const RunRecord& r = fifteenSecondRun();
  render::FrameRenderer renderer(r, 640, 480);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(renderer.render(r.samples[k]).bgra.data());
    k = (k + 8) % r.samples.size();
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderFrame640x480)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same plus PNG encoding: what writing frames/ costs per frame.
void BM_RenderAndEncodeFrame640x480(benchmark::State& state) {
  const RunRecord& r = fifteenSecondRun();
  render::FrameRenderer renderer(r, 640, 480);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(render::encodePng(renderer.render(r.samples[k])).size());
    k = (k + 8) % r.samples.size();
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderAndEncodeFrame640x480)->Unit(benchmark::kMillisecond)->UseRealTime();

// Six plots (PNG + SVG) and report.html with its strip of six frames, staged
// and committed to a scratch folder.
void BM_Report15sRun(benchmark::State& state) {
  render::RunVisualsInput in;
  in.record = fifteenSecondRun();
  in.metrics = testing::syntheticMetrics(in.record);
  in.scenario_text = "scenario \"bench\" {}\n";
  in.output.plots = true;
  in.output.report = true;
  const auto folder = std::filesystem::temp_directory_path() / ("rehabsim_render_bench_" + std::to_string(::getpid()));
  for (auto _ : state) {
    io::StagedOutput out(folder);
    render::writeRunVisuals(in, out);
    out.commit();
  }
  std::filesystem::remove_all(folder);
}
BENCHMARK(BM_Report15sRun)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

}  // namespace

BENCHMARK_MAIN();
