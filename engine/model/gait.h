#pragma once
#include <string>
#include <vector>

#include "engine/model/joint.h"
#include "engine/model/units.h"

namespace rehab {

// One gait cycle of a normative profile, sagittal plane, flexion positive for
// both joints (as published), sampled over 0..100 % of the cycle.
struct GaitProfile {
  std::string name;
  std::vector<double> cycle_percent;
  std::vector<double> hip_flexion_deg;
  std::vector<double> knee_flexion_deg;  // flexion positive here; the mapping makes it negative
};

// What the scenario asks of the gait (SPEC section 8).
struct GaitSpec {
  std::string profile = "opensim_subject01";  // a built-in name or a file path
  std::string profile_file;                   // resolved path when a file is used
  std::string hip_column;                     // column names for user files (empty: defaults)
  std::string knee_column;
  double frequency_Hz = 0.2;  // paper section 4: 0.2 or 0.5 Hz
  double cycles = 3.0;
  PerJoint<AngleRange> range{{units::deg(-13.5), units::deg(16.5)},   // paper section 4
                             {units::deg(-40.0), units::deg(0.0)}};
  double period_s() const { return 1.0 / frequency_Hz; }
};

}  // namespace rehab
