#include "app/paper_protocol.h"

#include <cstdio>

namespace rehab::app {

std::vector<Scenario> paperConditions() {
  std::vector<Scenario> runs;
  for (double frequency_Hz : {0.2, 0.5}) {
    for (bool loaded : {false, true}) {
      for (ControllerKind kind : {ControllerKind::Bsmc, ControllerKind::Smc}) {
        Scenario s;
        s.gait.frequency_Hz = frequency_Hz;
        s.gait.cycles = 3.0;
        s.controller.kind = kind;
        s.controller.gains = {defaultGains(kind), defaultGains(kind)};
        if (loaded) {
          s.load.kind = LoadKind::Ramp;
          s.load.ramp_from_N = 0.0;
          s.load.ramp_to_N = 75.44;
          s.load.ramp_duration_s = 15.0;
        }
        char label[64];
        std::snprintf(label, sizeof label, "%s_%.1fhz_%s", name(kind), frequency_Hz, loaded ? "load" : "noload");
        s.name = label;
        runs.push_back(s);
      }
    }
  }
  return runs;
}

}  // namespace rehab::app
