#pragma once
#include <array>

#include "engine/model/metrics.h"

namespace rehab::io {

// The per-joint metrics as they are named in every file (metrics.json,
// summary.csv, summary.json), in column order.
struct JointMetricField {
  const char* name;
  double JointMetrics::*field;
};

inline constexpr std::array<JointMetricField, 7> kJointMetricFields{{
    {"rmse_deg", &JointMetrics::rmse_deg},
    {"ise_deg2_s", &JointMetrics::ise_deg2_s},
    {"iae_deg_s", &JointMetrics::iae_deg_s},
    {"max_abs_error_deg", &JointMetrics::max_abs_error_deg},
    {"settling_time_s", &JointMetrics::settling_time_s},
    {"chattering_kPa_per_s", &JointMetrics::chattering_kPa_per_s},
    {"worst_torque_fraction", &JointMetrics::worst_torque_fraction},
}};

}  // namespace rehab::io
