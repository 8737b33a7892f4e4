#pragma once
#include "engine/control/joint_controller.h"

namespace rehab {

// Checks what every controller relies on (Ts > 0, command_min <= command_max,
// finite measurements) and returns lambda_hat = lambda_nominal *
// input_gain_scale [rad/s^2 per Pa], which must be positive and finite.
// Violations are programming errors of the caller: std::invalid_argument.
double checkedLambdaHat(const ControlInput& input, double input_gain_scale);

// Checks gains shared by the laws: phi >= 0, input_gain_scale > 0, all finite.
void checkGains(const ControllerGains& gains);

}  // namespace rehab
