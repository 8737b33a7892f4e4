// `rehabsim protocol paper`: the paper's 8 conditions, one table.
#include <iostream>
#include <memory>
#include <unistd.h>

#include "app/commands.h"
#include "app/paper_protocol.h"

namespace rehab::app {

void addProtocolCommand(CLI::App& root, Action& action) {
  auto which = std::make_shared<std::string>("paper");
  auto output = std::make_shared<std::string>("out/protocol");
  CLI::App* sub = root.add_subcommand(
      "protocol", "Run a built-in protocol and print one table (paper: its 8 conditions, scenarios/paper.rehab)");
  sub->add_option("name", *which, "Protocol name")->check(CLI::IsMember({"paper"}))->capture_default_str();
  sub->add_option("-o,--output", *output,
                  "Output folder: <name>/<run id>/ per run, summary.csv, summary.json, report.html")
      ->capture_default_str();
  sub->callback([&action, which, output] {
    action = [output]() -> int {
      return runPaperProtocol(*output, 0, std::cout, std::cerr, isatty(STDERR_FILENO) != 0);
    };
  });
}

}  // namespace rehab::app
