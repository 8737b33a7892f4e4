// rehabsim merge OUT... [-o FOLDER]: combine the shard summaries of a batch
// run with --shard K/N into the summary the unsharded batch writes.
#include <iostream>
#include <memory>

#include "app/batch_merge.h"
#include "app/commands.h"

namespace rehab::app {

void addMergeCommand(CLI::App& root, Action& action) {
  auto inputs = std::make_shared<std::vector<std::string>>();
  auto output = std::make_shared<std::string>();
  CLI::App* sub = root.add_subcommand(
      "merge",
      "Combine the shard summaries of `rehabsim batch --shard K/N` (summary.shard-K-of-N.json) into "
      "summary.csv and summary.json; fails on a missing or repeated shard");
  sub->add_option("inputs", *inputs, "Folders holding shard summaries, or shard summary files")->required();
  sub->add_option("-o,--output", *output, "Where to write summary.csv/json (default: the first input folder)");
  sub->callback([&action, inputs, output] {
    action = [inputs, output] { return runMerge(*inputs, *output, std::cout, std::cerr); };
  });
}

}  // namespace rehab::app
