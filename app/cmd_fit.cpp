// Placeholder until this command is implemented (see its issue).
#include <iostream>

#include "app/commands.h"

namespace rehab::app {

void addFitCommand(CLI::App& root, Action& action) {
  CLI::App* sub = root.add_subcommand("fit", "(not yet available)");
  sub->callback([&action] {
    action = [] {
      std::cerr << "rehabsim fit: not yet available in this build\n";
      return kExitFailure;
    };
  });
}

}  // namespace rehab::app
