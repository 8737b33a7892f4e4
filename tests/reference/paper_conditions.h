#pragma once
// The paper's four plant conditions (section 4): 0.2 / 0.5 Hz, without load
// or with the load ramped to 75.44 N at the ankle; bench set-up, default
// exoskeleton and subject.
#include <string>

#include "engine/model/gait.h"
#include "engine/model/scenario.h"
#include "io/gait_loader.h"

namespace rehab::testing {

inline Scenario paperScenario(double frequency_Hz, bool loaded) {
  Scenario s;
  s.gait.frequency_Hz = frequency_Hz;
  if (loaded) {
    s.load.kind = LoadKind::Ramp;
    s.load.ramp_from_N = 0.0;
    s.load.ramp_to_N = 75.44;
    s.load.ramp_duration_s = s.duration_s();
  }
  return s;
}

inline GaitProfile defaultProfile() {
  return io::loadBuiltinGaitProfile("opensim_subject01", std::string(REHABSIM_SOURCE_DIR) + "/gait_data");
}

struct PaperCondition {
  double frequency_Hz;
  bool loaded;
  std::string label() const {
    return std::string(frequency_Hz < 0.3 ? "f02" : "f05") + (loaded ? "_load" : "_noload");
  }
};

inline const PaperCondition kPaperConditions[] = {{0.2, false}, {0.2, true}, {0.5, false}, {0.5, true}};

}  // namespace rehab::testing
