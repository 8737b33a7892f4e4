// Placeholder until this command is implemented (see its issue).
#include <iostream>

#include "app/commands.h"

namespace rehab::app {

void addCheckCommand(CLI::App& root, Action& action) {
  CLI::App* sub = root.add_subcommand("check", "(not yet available)");
  sub->callback([&action] {
    action = [] {
      std::cerr << "rehabsim check: not yet available in this build\n";
      return kExitFailure;
    };
  });
}

}  // namespace rehab::app
