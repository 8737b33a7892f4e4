#include "app/scenario_options.h"

#include <sstream>

#include "engine/model/units.h"

namespace rehab::app {

void addScenarioOptions(CLI::App& command, ScenarioOptions& o) {
  command.add_option("scenario", o.file, "Scenario file (.rehab); none: the built-in default");
  command.add_option("--set", o.sets, "Override a scenario value, e.g. --set gait.frequency=0.5Hz");
  command.add_option("--controller", o.controller, "Controller: bsmc, smc or pid")
      ->check(CLI::IsMember({"bsmc", "smc", "pid"}));
  command.add_option("--frequency", o.frequency_Hz, "Gait frequency [Hz]")->check(CLI::Range(0.05, 2.0));
  command.add_option("--load", o.load, "External load: none, ramp (0 -> 75.44 N over 15 s) or constant:<N>");
  command.add_option("--duration", o.duration_s, "Simulated duration [s]")->check(CLI::Range(0.01, 36000.0));
  command.add_option("--cycles", o.cycles, "Gait cycles to run")->check(CLI::Range(0.1, 10000.0));
}

namespace {

bool applyLoadOption(const std::string& text, LoadProfile& load, std::string& error) {
  if (text.empty()) return true;
  if (text == "none") {
    load.kind = LoadKind::None;
    return true;
  }
  if (text == "ramp") {  // the paper's experiment: 0 -> 75.44 N (SPEC section 6)
    load.kind = LoadKind::Ramp;
    load.ramp_from_N = 0.0;
    load.ramp_to_N = 75.44;
    load.ramp_duration_s = 15.0;
    return true;
  }
  const std::string prefix = "constant:";
  if (text.rfind(prefix, 0) == 0) {
    try {
      std::size_t used = 0;
      const double value = std::stod(text.substr(prefix.size()), &used);
      if (used == text.size() - prefix.size() && value >= 0.0 && value <= 500.0) {
        load.kind = LoadKind::Constant;
        load.constant_N = value;
        return true;
      }
    } catch (const std::exception&) {
    }
  }
  error = "--load: expected none, ramp or constant:<0..500 N>, got '" + text + "'\n";
  return false;
}

}  // namespace

ScenarioLoad loadScenario(const ScenarioOptions& o) {
  ScenarioLoad result;
  Scenario& s = result.scenario;
  if (!o.file.empty() || !o.sets.empty()) {
    result.error = "scenario files and --set need the scenario language, not in this build\n";
    return result;
  }
  s.name = "default";
  if (!o.controller.empty()) {
    s.controller.kind = o.controller == "smc" ? ControllerKind::Smc
                        : o.controller == "pid" ? ControllerKind::Pid
                                                : ControllerKind::Bsmc;
    s.controller.gains = {defaultGains(s.controller.kind), defaultGains(s.controller.kind)};
  }
  if (o.frequency_Hz > 0.0) s.gait.frequency_Hz = o.frequency_Hz;
  if (o.cycles > 0.0) s.gait.cycles = o.cycles;
  if (o.duration_s > 0.0) s.simulation.duration_s = o.duration_s;
  if (!applyLoadOption(o.load, s.load, result.error)) return result;
  result.ok = true;
  return result;
}

}  // namespace rehab::app
