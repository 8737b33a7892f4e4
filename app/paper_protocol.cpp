#include "app/paper_protocol.h"

#include <cctype>

#include "app/batch_runner.h"
#include "app/commands.h"
#include "app/metrics_table.h"
#include "dsl/embedded_scenarios.h"

namespace rehab::app {

namespace {

std::string setting(const io::BatchRow& row, const std::string& key) {
  for (const auto& [k, value] : row.settings) {
    if (k == key) return value;
  }
  return {};
}

// "0.2 Hz" -> "0.2hz".
std::string compact(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c != ' ') out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

}  // namespace

BatchSource paperProtocolSource() { return {dsl::kEmbeddedPaperName, std::string(dsl::embeddedPaperScenario())}; }

std::string paperRunName(const io::BatchRow& row) {
  const std::string controller = setting(row, "controller");
  const std::string frequency = setting(row, "gait.frequency");
  const std::string load = setting(row, "load");
  if (controller.empty() || frequency.empty() || load.empty()) return row.run_id;
  return controller + "_" + compact(frequency) + "_" + (load == "none" ? "noload" : "load");
}

int runPaperProtocol(const std::string& output_folder, int jobs, std::ostream& out, std::ostream& err,
                     bool interactive) {
  BatchOptions options;
  options.output = output_folder;
  options.jobs = jobs;
  options.interactive = interactive;
  const io::BatchSummary summary = executeBatch({paperProtocolSource()}, options, err);
  std::vector<NamedMetrics> table;
  for (const io::BatchRow& row : summary.rows) table.push_back({paperRunName(row), row.ok, row.reason, row.metrics});
  out << metricsTable(table);
  const int failed = summary.failedCount();
  if (failed > 0) err << "rehabsim protocol: " << failed << " of " << summary.rows.size() << " runs failed\n";
  return failedRunsExitCode(failed);
}

}  // namespace rehab::app
