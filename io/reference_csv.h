#pragma once
#include <string>

#include "engine/reference/reference.h"

namespace rehab::io {

// reference.csv: the reference a run tracks, sampled at the control period
// over the run, one row per sample from t = 0 to the duration:
//   time_s, hip_angle_deg, hip_velocity_deg_s, hip_acceleration_deg_s2,
//   knee_angle_deg, knee_velocity_deg_s, knee_acceleration_deg_s2
std::string referenceCsv(const Reference& reference, double duration_s, double sample_time_s);

}  // namespace rehab::io
