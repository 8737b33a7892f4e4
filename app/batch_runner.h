#pragma once
#include <ostream>
#include <string>
#include <vector>

#include "app/batch_plan.h"
#include "io/batch_summary.h"

namespace rehab::app {

struct BatchOptions {
  std::vector<std::string> inputs;     // scenario files and folders of them
  std::vector<std::string> overrides;  // --set key=value, on top of every run
  std::string output = "out/batch";
  int jobs = 0;                        // worker threads; 0: all cores
  bool resume = false;                 // skip runs whose folder holds metrics.json
  int shard_index = 0;                 // 1-based K of --shard K/N; 0: the whole batch
  int shard_count = 0;
  bool interactive = false;            // progress bar (a terminal) or plain lines
};

// Parses "K/N" (1 <= K <= N). False with a message otherwise.
bool parseShard(const std::string& text, int& shard_index, int& shard_count, std::string& error);

// `rehabsim batch`: plans every run (files in order, then each file's runs),
// runs this shard's runs on a pool of `jobs` threads, writes
// OUT/<file stem>/<run id>/ per run and OUT/summary.{csv,json} (a shard:
// OUT/summary.shard-K-of-N.{csv,json}) in batch order whatever the
// scheduling, and prints a table to `out` whose last line counts the failed
// runs; diagnostics and progress go to `err`. Returns the exit code, as for
// every command: 0 all runs ok, 1 some failed, 2 a usage error (bad options,
// no scenario file in a folder, colliding names).
int runBatch(const BatchOptions& options, std::ostream& out, std::ostream& err);

// The batch itself, for sources already found (options.inputs is not used):
// plans, runs and writes the run folders and the summary files as runBatch
// does, prints diagnostics and progress to `err`, and returns the summary.
io::BatchSummary executeBatch(const std::vector<BatchSource>& sources, const BatchOptions& options,
                              std::ostream& err);

// File names of the summaries.
std::string summaryFileStem(int shard_index, int shard_count);  // "summary" or "summary.shard-K-of-N"

// The exit code for a summary with `failed` failed runs: 0 or 1 (kExitFailure).
int failedRunsExitCode(int failed);

// The table printed at the end of a batch or merge, and its count line
// ("8 runs, 7 ok, 1 failed"; a shard's says so first).
std::string summaryTable(const io::BatchSummary& summary);
std::string summaryCountLine(const io::BatchSummary& summary);

// Writes OUT/<stem>.csv and OUT/<stem>.json together (all or nothing).
void writeSummaryFiles(const io::BatchSummary& summary, const std::string& output_folder, const std::string& stem);

}  // namespace rehab::app
