// Placeholder until this command is implemented (see its issue).
#include <iostream>

#include "app/commands.h"

namespace rehab::app {

void addRenderCommand(CLI::App& root, Action& action) {
  CLI::App* sub = root.add_subcommand("render", "(not yet available)");
  sub->callback([&action] {
    action = [] {
      std::cerr << "rehabsim render: not yet available in this build\n";
      return kExitFailure;
    };
  });
}

}  // namespace rehab::app
