// Batch runner throughput: the paper's 8-run sweep (the built-in
// scenarios/paper.rehab, 3 gait cycles per run as the file has it) at -j 1
// and -j 2, writing every run folder and the summary, as `rehabsim protocol
// paper` does. Target: -j 2 takes at most 0.6x the -j 1 wall
// time on a 2-core machine.
#include <filesystem>
#include <sstream>
#include <string>
#include <unistd.h>

#include <benchmark/benchmark.h>

#include "app/batch_runner.h"
#include "app/paper_protocol.h"

namespace {

namespace fs = std::filesystem;

void BM_PaperSweepEightRuns(benchmark::State& state) {
  const fs::path output = fs::temp_directory_path() / ("rehabsim_batch_bench_" + std::to_string(getpid()));
  rehab::app::BatchOptions options;
  options.output = output.string();
  options.jobs = static_cast<int>(state.range(0));
  for (auto _ : state) {
    fs::remove_all(output);
    std::ostringstream err;
    const rehab::io::BatchSummary summary = rehab::app::executeBatch({rehab::app::paperProtocolSource()}, options, err);
    if (summary.failedCount() != 0) state.SkipWithError(("batch failed: " + err.str()).c_str());
  }
  fs::remove_all(output);
  state.counters["runs"] = 8;
}
BENCHMARK(BM_PaperSweepEightRuns)->ArgName("jobs")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
