// `rehabsim run [SCENARIO]`: one scenario end to end, prints the metrics table.
#include <cstdio>
#include <iostream>
#include <memory>
#include <unistd.h>

#include "app/commands.h"
#include "app/metrics_table.h"
#include "app/progress_line.h"
#include "app/run_pipeline.h"
#include "app/scenario_options.h"
#include "io/gait_loader.h"
#include "io/tracked_range.h"

namespace rehab::app {

void addRunCommand(CLI::App& root, Action& action) {
  auto options = std::make_shared<ScenarioOptions>();
  auto output = std::make_shared<std::string>("out/run");
  auto quiet = std::make_shared<bool>(false);
  CLI::App* sub = root.add_subcommand(
      "run", "Run one scenario (default: the built-in 0.2 Hz, no load, BSMC, 3 cycles) and print its metrics");
  addScenarioOptions(*sub, *options);
  sub->add_option("-o,--output", *output, "Output folder (timeseries.csv, metrics.json, ...)")->capture_default_str();
  sub->add_flag("-q,--quiet", *quiet, "Print only the metrics table");

  sub->callback([&action, options, output, quiet] {
    action = [options, output, quiet]() -> int {
      ScenarioLoad load = loadScenario(*options);
      std::cerr << load.error;
      if (!load.ok) return kExitFailure;
      const Scenario& scenario = load.scenario;
      PipelineOptions pipeline;
      ProgressLine progress(std::cerr, scenario.name, isatty(STDERR_FILENO));
      if (!*quiet) pipeline.progress = [&progress](double fraction) { progress.update(fraction); };
      const PipelineResult result = runPipeline(scenario, *output, pipeline);
      progress.finish();
      if (!result.ok) {
        std::cerr << "rehabsim run: " << scenario.name << ": " << result.error << "\n";
        return kExitFailure;
      }
      if (!*quiet) std::cout << "scenario: " << scenario.name << "  (output: " << *output << ")\n";
      if (!*quiet) std::cout << io::trackedRangeLine(scenario, io::gaitDataDirectory(REHABSIM_GAIT_DATA_DIR)) << "\n";
      std::cout << metricsTable(result.metrics);
      return kExitOk;
    };
  });
}

}  // namespace rehab::app
