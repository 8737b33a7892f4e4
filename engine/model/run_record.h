#pragma once
#include <string>
#include <vector>

#include "engine/model/joint.h"

namespace rehab {

// One control sample of one joint.
struct JointSampleRecord {
  double reference_rad = 0.0;
  double angle_rad = 0.0;            // true angle of the plant
  double measured_angle_rad = 0.0;   // what the sensor gave the controller
  double velocity_estimate_rad_s = 0.0;
  double command_Pa = 0.0;           // u = dP after saturation
  double anterior_pressure_Pa = 0.0;
  double posterior_pressure_Pa = 0.0;
  double muscle_torque_Nm = 0.0;     // net torque of the PAM pair
  double torque_max_Nm = 0.0;        // what the pair could deliver now (pressure limits)
  double torque_min_Nm = 0.0;
  double anterior_contraction_m = 0.0;
  double posterior_contraction_m = 0.0;
};

// One row of the recorded time series, taken at each control sample.
struct RunSample {
  double time_s = 0.0;
  double load_N = 0.0;
  PerJoint<JointSampleRecord> joint;
};

// A recorded run: what render/ and io/ need, without any physics.
struct RunRecord {
  std::string scenario_name;
  double sample_time_s = 0.0;
  // Geometry needed to draw the leg.
  double thigh_length_m = 0.0;
  double shank_length_m = 0.0;
  double foot_length_m = 0.0;
  double ankle_height_m = 0.0;
  double load_distance_from_knee_m = 0.0;
  PerJoint<double> pulley_radius_m;
  PerJoint<double> muscle_rest_length_m;
  double max_pressure_Pa = 0.0;
  std::vector<RunSample> samples;
};

}  // namespace rehab
