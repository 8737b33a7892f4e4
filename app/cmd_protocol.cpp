// `rehabsim protocol paper`: the paper's 8 conditions, one table.
#include <iostream>
#include <memory>
#include <unistd.h>

#include <tbb/parallel_for.h>

#include "app/commands.h"
#include "app/metrics_table.h"
#include "app/paper_protocol.h"
#include "app/run_pipeline.h"

namespace rehab::app {

void addProtocolCommand(CLI::App& root, Action& action) {
  auto which = std::make_shared<std::string>("paper");
  auto output = std::make_shared<std::string>("out/protocol");
  CLI::App* sub = root.add_subcommand("protocol", "Run a built-in protocol and print one table (paper: its 8 conditions)");
  sub->add_option("name", *which, "Protocol name")->check(CLI::IsMember({"paper"}))->capture_default_str();
  sub->add_option("-o,--output", *output, "Output folder; one sub-folder per run")->capture_default_str();
  sub->callback([&action, which, output] {
    action = [which, output]() -> int {
      const std::vector<Scenario> runs = paperConditions();
      std::vector<NamedMetrics> table(runs.size());
      // Runs are independent; each writes its own folder, results keep the
      // protocol's order whatever the scheduling.
      tbb::parallel_for(std::size_t{0}, runs.size(), [&](std::size_t i) {
        const PipelineResult r = runPipeline(runs[i], std::filesystem::path(*output) / runs[i].name, {true, {}});
        table[i] = {runs[i].name, r.ok, r.error, r.metrics};
      });
      std::cout << metricsTable(table);
      int failed = 0;
      for (const NamedMetrics& m : table) failed += m.ok ? 0 : 1;
      if (failed > 0) std::cerr << "rehabsim protocol: " << failed << " of " << runs.size() << " runs failed\n";
      return failed == 0 ? kExitOk : kExitFailure;
    };
  });
}

}  // namespace rehab::app
