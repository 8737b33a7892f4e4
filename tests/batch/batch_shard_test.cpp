// --shard K/N splits a batch; rehabsim merge puts it back together, equal to
// the unsharded summary, and refuses incomplete or overlapping shard sets.
#include <set>

#include "app/batch_merge.h"
#include "batch_fixture.h"

namespace rehab::app {
namespace {

using namespace rehab::app::testing;

int mergeInto(const std::vector<std::string>& inputs, const fs::path& output, std::string& err) {
  std::ostringstream out, errors;
  const int code = runMerge(inputs, output.string(), out, errors);
  err = errors.str();
  return code;
}

TEST(BatchShards, MergedShardsEqualTheUnshardedSummary) {
  const std::vector<std::string> files = {dataFile("frequency_sweep.rehab"), dataFile("load_sweep.rehab")};
  const fs::path whole = freshFolder("whole");
  const fs::path sharded = freshFolder("sharded");
  ASSERT_EQ(runBatchOf(optionsFor(files, whole, 2)).exit_code, 1);

  std::set<std::size_t> seen;
  for (int k = 1; k <= 3; ++k) {
    BatchOptions options = optionsFor(files, sharded, 1);
    options.shard_index = k;
    options.shard_count = 3;
    runBatchOf(options);
    const fs::path shard_file = sharded / ("summary.shard-" + std::to_string(k) + "-of-3.json");
    const io::BatchSummary shard = io::readBatchSummaryJson(shard_file);
    EXPECT_EQ(shard.shard_index, k);
    EXPECT_EQ(shard.total_runs, 7u);
    for (const io::BatchRow& row : shard.rows) {
      EXPECT_EQ(row.index % 3, static_cast<std::size_t>(k - 1));
      EXPECT_TRUE(seen.insert(row.index).second) << "run " << row.index << " in two shards";
    }
  }
  EXPECT_EQ(seen.size(), 7u);
  EXPECT_FALSE(fs::exists(sharded / "summary.csv"));

  std::string err;
  ASSERT_EQ(mergeInto({sharded.string()}, sharded, err), 0) << err;
  EXPECT_EQ(readText(sharded / "summary.csv"), readText(whole / "summary.csv"));
  EXPECT_EQ(readText(sharded / "summary.json"), readText(whole / "summary.json"));
  fs::remove_all(whole);
  fs::remove_all(sharded);
}

// Shard summaries of a batch of `total` runs split `count` ways, without running anything.
std::vector<ShardFile> syntheticShards(std::size_t total, int count) {
  std::vector<ShardFile> shards;
  for (int k = 1; k <= count; ++k) {
    ShardFile shard{"shard" + std::to_string(k) + ".json", {}};
    shard.summary.total_runs = total;
    shard.summary.shard_index = k;
    shard.summary.shard_count = count;
    for (std::size_t i = static_cast<std::size_t>(k - 1); i < total; i += static_cast<std::size_t>(count)) {
      io::BatchRow row;
      row.index = i;
      row.file = "f.rehab";
      row.run_id = "run-" + std::to_string(i);
      row.ok = true;
      shard.summary.rows.push_back(row);
    }
    shards.push_back(shard);
  }
  return shards;
}

TEST(BatchShards, MergeRestoresBatchOrderFromShardsInAnyOrder) {
  std::vector<ShardFile> shards = syntheticShards(10, 3);
  std::swap(shards[0], shards[2]);
  const MergeResult merged = mergeShards(shards);
  ASSERT_TRUE(merged.ok) << merged.error;
  ASSERT_EQ(merged.summary.rows.size(), 10u);
  for (std::size_t i = 0; i < 10; ++i) EXPECT_EQ(merged.summary.rows[i].run_id, "run-" + std::to_string(i));
  EXPECT_EQ(merged.summary.shard_count, 0);  // a whole batch again
}

TEST(BatchShards, MergeRefusesMissingRepeatedOrOverlappingShards) {
  std::vector<ShardFile> shards = syntheticShards(10, 3);
  shards.erase(shards.begin() + 1);
  MergeResult merged = mergeShards(shards);
  EXPECT_FALSE(merged.ok);
  EXPECT_NE(merged.error.find("missing shard(s) 2/3"), std::string::npos) << merged.error;

  shards = syntheticShards(10, 3);
  shards.push_back(shards[0]);
  shards.back().path = "again.json";
  merged = mergeShards(shards);
  EXPECT_FALSE(merged.ok);
  EXPECT_NE(merged.error.find("shard 1/3 is given twice: shard1.json and again.json"), std::string::npos)
      << merged.error;

  shards = syntheticShards(10, 3);
  shards[1].summary.rows.push_back(shards[0].summary.rows.front());
  merged = mergeShards(shards);
  EXPECT_FALSE(merged.ok);
  EXPECT_NE(merged.error.find("run 0 (f.rehab run-0) is in two shards: 1/3 and 2/3 overlap"), std::string::npos)
      << merged.error;

  shards = syntheticShards(10, 3);
  shards[2].summary.rows.pop_back();
  merged = mergeShards(shards);
  EXPECT_FALSE(merged.ok);
  EXPECT_NE(merged.error.find("run 8 of 10 is in no shard"), std::string::npos) << merged.error;

  shards = syntheticShards(10, 3);
  std::vector<ShardFile> other = syntheticShards(12, 2);
  shards[1] = other[1];
  merged = mergeShards(shards);
  EXPECT_FALSE(merged.ok);
  EXPECT_NE(merged.error.find("belong to different batches"), std::string::npos) << merged.error;
}

TEST(BatchShards, MergeOfAFolderWithAMissingShardFailsAndWritesNothing) {
  const fs::path sharded = freshFolder("sharded");
  for (int k : {1, 3}) {
    BatchOptions options = optionsFor({dataFile("load_sweep.rehab")}, sharded, 1);
    options.shard_index = k;
    options.shard_count = 3;
    runBatchOf(options);
  }
  std::string err;
  EXPECT_EQ(mergeInto({sharded.string()}, sharded, err), 1);
  EXPECT_NE(err.find("missing shard(s) 2/3"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(sharded / "summary.csv"));
  const fs::path nothing = freshFolder("nothing");
  fs::create_directories(nothing);
  EXPECT_EQ(mergeInto({nothing.string()}, nothing, err), 1);
  EXPECT_NE(err.find("no shard summary"), std::string::npos) << err;
  fs::remove_all(sharded);
  fs::remove_all(nothing);
}

}  // namespace
}  // namespace rehab::app
