#pragma once
#include <ostream>
#include <string>
#include <vector>

#include "io/batch_summary.h"

namespace rehab::app {

// A shard summary and the file it came from (for messages).
struct ShardFile {
  std::string path;
  io::BatchSummary summary;
};

struct MergeResult {
  bool ok = false;
  std::string error;
  io::BatchSummary summary;  // the whole batch, in batch order, not a shard
};

// Combines the summaries of shards 1..N of one batch into the summary the
// unsharded batch writes. Refuses shards of different batches (other N or
// run count), a shard given twice, a missing shard, and runs listed by two
// shards or by none.
MergeResult mergeShards(const std::vector<ShardFile>& shards);

// `rehabsim merge`: reads summary.shard-K-of-N.json from each input (a
// folder holding shard summaries, or such a file), merges them and writes
// summary.csv and summary.json into `output_folder` (empty: the first input
// folder, or the folder of the first input file), then prints the table.
// Returns 0, 1 when the shards cannot be merged, 2 for a usage error.
int runMerge(const std::vector<std::string>& inputs, const std::string& output_folder, std::ostream& out,
             std::ostream& err);

}  // namespace rehab::app
