#include "engine/control/control_input_checks.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rehab {
namespace {

void requireFinite(double value, const char* what) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(std::string("controller: ") + what + " is not finite");
  }
}

}  // namespace

double checkedLambdaHat(const ControlInput& input, double input_gain_scale) {
  if (!(input.sample_time_s > 0.0)) {
    throw std::invalid_argument("controller: sample time must be positive");
  }
  if (!(input.command_min_Pa <= input.command_max_Pa)) {
    throw std::invalid_argument("controller: command_min_Pa > command_max_Pa");
  }
  requireFinite(input.angle_rad, "angle");
  requireFinite(input.velocity_rad_s, "velocity");
  requireFinite(input.previous_acceleration_rad_s2, "previous acceleration");
  const double lambda_hat = input.lambda_nominal * input_gain_scale;
  if (!(lambda_hat > 0.0) || !std::isfinite(lambda_hat)) {
    throw std::invalid_argument("controller: input gain lambda_hat = " +
                                std::to_string(lambda_hat) + " must be positive and finite");
  }
  return lambda_hat;
}

void checkGains(const ControllerGains& g) {
  for (double value : {g.c1, g.c2, g.rho, g.alpha, g.beta, g.gamma, g.k_s, g.phi,
                       g.kp_Pa_per_rad, g.ki_Pa_per_rad_s, g.kd_Pa_s_per_rad,
                       g.input_gain_scale}) {
    requireFinite(value, "a gain");
  }
  if (g.phi < 0.0) throw std::invalid_argument("controller: boundary layer phi < 0");
  if (!(g.input_gain_scale > 0.0)) {
    throw std::invalid_argument("controller: input_gain_scale must be positive");
  }
  if (g.gamma <= -1.0) throw std::invalid_argument("controller: BSMC needs 1 + gamma > 0");
}

}  // namespace rehab
