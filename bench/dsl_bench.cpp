// Speed of the scenario language: parse, check and expand scenario files.
// Target (issue 3): 1000 scenario files in under 1 s.
//   build/bench/dsl_bench --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "dsl/embedded_scenarios.h"
#include "dsl/load_scenario.h"

namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void replace(std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at != std::string::npos) text.replace(at, from.size(), to);
}

// The sweep lines of a text, "sweep KEY = [v1, v2, ...]", each replaced by
// "KEY = v" for one value; `pick` chooses the values (bit k: sweep k's
// second value; the sweeps here have two). Labels ("ramp": ...) are dropped.
std::string fixSweeps(const std::string& text, unsigned pick) {
  std::istringstream lines(text);
  std::string out;
  int k = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("sweep ", 0) != 0) {
      out += line + "\n";
      continue;
    }
    const std::string key = line.substr(6, line.find('=') - 6);
    const std::string list = line.substr(line.find('[') + 1, line.rfind(']') - line.find('[') - 1);
    const std::size_t comma = list.find(',');
    std::string value = (pick >> k++) & 1u ? list.substr(comma + 1) : list.substr(0, comma);
    if (value.find("\":") != std::string::npos) value = value.substr(value.find("\":") + 2);
    out += key + "= " + value + "\n";
  }
  return out;
}

// The paper's 8 conditions as single scenarios, derived from its one
// definition (the built-in scenarios/paper.rehab).
std::vector<std::string> paperConditionTexts() {
  std::vector<std::string> texts;
  for (unsigned pick = 0; pick < 8; ++pick) texts.push_back(fixSweeps(rehab::dsl::embeddedPaperScenario(), pick));
  return texts;
}

// 1000 distinct files on disk: the 8 paper conditions, each written 125
// times with a different subject mass and gait frequency, plus an include of
// a shared exoskeleton file (so includes are read from disk too).
std::vector<fs::path> makeFiles() {
  const fs::path dir = fs::temp_directory_path() / "rehabsim_dsl_bench";
  fs::create_directories(dir);
  const fs::path exo = fs::path(REHABSIM_SOURCE_DIR) / "scenarios/examples/common/bench_exoskeleton.rehab";
  std::ofstream(dir / "exo.rehab") << readText(exo);
  const std::vector<std::string> paper = paperConditionTexts();
  std::vector<fs::path> files;
  for (int i = 0; i < 1000; ++i) {
    const fs::path file = dir / ("scenario_" + std::to_string(i) + ".rehab");
    std::string text = paper[static_cast<std::size_t>(i) % paper.size()];
    replace(text, "mass = 70 kg", "mass = " + std::to_string(50 + i % 40) + " kg");
    replace(text, "cycles     = 3", "cycles     = " + std::to_string(1 + i % 5));
    std::ofstream(file) << "include \"exo.rehab\"\n" << text;
    files.push_back(file);
  }
  return files;
}

void BM_CheckThousandFiles(benchmark::State& state) {
  static const std::vector<fs::path> files = makeFiles();
  std::size_t runs = 0;
  for (auto _ : state) {
    runs = 0;
    for (const fs::path& f : files) {
      const rehab::dsl::LoadResult r = rehab::dsl::loadScenarioFile(f);
      if (r.diagnostics.hasErrors()) state.SkipWithError("a generated file has errors");
      runs += r.runs.size();
    }
    benchmark::DoNotOptimize(runs);
  }
  state.counters["files"] = static_cast<double>(files.size());
  state.counters["runs"] = static_cast<double>(runs);
}
BENCHMARK(BM_CheckThousandFiles)->Unit(benchmark::kMillisecond);

// One file that expands to many runs: 10 x 10 x 10 = 1000 swept runs.
void BM_ExpandThousandRunSweep(benchmark::State& state) {
  const std::string text = paperConditionTexts()[2] +  // 0.2 Hz, load ramp, BSMC
                           "sweep gait.frequency = [0.1 Hz, 0.2 Hz, 0.3 Hz, 0.4 Hz, 0.5 Hz, 0.6 Hz, 0.7 Hz, 0.8 Hz, "
                           "0.9 Hz, 1 Hz]\n"
                           "sweep subject.mass = [50 kg, 55 kg, 60 kg, 65 kg, 70 kg, 75 kg, 80 kg, 85 kg, 90 kg, 95 kg]\n"
                           "sweep controller.rho = [0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.07, 0.08, 0.09, 0.1]\n";
  for (auto _ : state) {
    const rehab::dsl::LoadResult r = rehab::dsl::loadScenarioText(text, "sweep.rehab");
    if (r.runs.size() != 1000) state.SkipWithError("expected 1000 runs");
    benchmark::DoNotOptimize(r.runs.data());
  }
}
BENCHMARK(BM_ExpandThousandRunSweep)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
