#pragma once
#include <ostream>
#include <string>

#include "app/batch_plan.h"
#include "io/batch_summary.h"

namespace rehab::app {

// The paper's experiment (section 4): 2 gait frequencies (0.2, 0.5 Hz) x
// without / with load (ramp 0 -> 75.44 N at the ankle over 15 s) x BSMC and
// SMC with Table 1's gains, bench set-up, 3 gait cycles each. Its one
// definition is scenarios/paper.rehab, built into the program
// (dsl/embedded_scenarios.h); this is that text as a batch source, whose
// runs go to OUT/paper/<run id>/.
BatchSource paperProtocolSource();

// The name a run of it has in the protocol's table:
// "<controller>_<frequency>_<load|noload>", e.g. "bsmc_0.2hz_noload", from
// the run's swept settings (its run id when one of them is missing).
std::string paperRunName(const io::BatchRow& row);

// `rehabsim protocol paper`: the 8 runs through the batch path (every run
// folder holds scenario.rehab, OUT/summary.csv / summary.json / report.html
// list them), `jobs` at once (0: all cores). Prints the metrics table, in
// the file's run order (frequency, load, controller), to `out`; progress and
// the count of failed runs to `err`. Returns 0 when every run succeeded, 1
// otherwise.
int runPaperProtocol(const std::string& output_folder, int jobs, std::ostream& out, std::ostream& err,
                     bool interactive = false);

}  // namespace rehab::app
