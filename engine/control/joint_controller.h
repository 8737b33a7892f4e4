#pragma once
#include <memory>

#include "engine/model/controller_config.h"
#include "engine/reference/reference.h"

namespace rehab {

// What one joint's controller sees at sample k (SPEC sections 7 and 9). The
// simulation fills it; controllers are plain objects, testable without
// Simbody.
struct ControlInput {
  double time_s = 0.0;                 // k Ts
  double sample_time_s = 0.005;        // Ts
  double angle_rad = 0.0;              // y(k), as measured
  double velocity_rad_s = 0.0;         // v(k) = (y(k) - y(k-1)) / Ts (filtered if set)
  double previous_acceleration_rad_s2 = 0.0;  // a(k-1) = (v(k) - v(k-1)) / Ts
  ReferencePoint reference_now;        // y*(k) and its derivatives
  ReferencePoint reference_next;       // y*(k+1)
  ReferencePoint reference_after_next; // y*(k+2)
  // Nominal input gain of the discrete plant y2 = zeta + lambda u:
  // dT/d(dP) / M_jj [rad/s^2 per Pa], evaluated by the caller.
  double lambda_nominal = 0.0;
  // Nominal-model zeta with dP = 0 [rad/s^2] (used by ZetaEstimator::Model).
  double zeta_model_rad_s2 = 0.0;
  // Saturation of u = dP so both muscle pressures stay within the valve limits.
  double command_min_Pa = 0.0;
  double command_max_Pa = 0.0;
};

// A sampled controller of one joint: called once per sample, returns the
// saturated command u(k) = dP [Pa], held (zero-order hold) until the next.
class JointController {
 public:
  virtual ~JointController() = default;
  virtual double command_Pa(const ControlInput& input) = 0;
  virtual void reset() = 0;
};

std::unique_ptr<JointController> makeJointController(ControllerKind kind, ZetaEstimator zeta,
                                                     const ControllerGains& gains);

}  // namespace rehab
