#include "engine/control/pid_controller.h"

#include <stdexcept>

#include "engine/control/control_input_checks.h"
#include "engine/control/switching.h"

namespace rehab {

PidController::PidController(const ControllerGains& gains) : gains_(gains) { checkGains(gains_); }

double PidController::command_Pa(const ControlInput& in) {
  if (!(in.sample_time_s > 0.0)) {
    throw std::invalid_argument("controller: sample time must be positive");
  }
  if (!(in.command_min_Pa <= in.command_max_Pa)) {
    throw std::invalid_argument("controller: command_min_Pa > command_max_Pa");
  }
  const ControllerGains& g = gains_;
  const double e = in.angle_rad - in.reference_now.angle_rad;
  const double velocity_error = in.velocity_rad_s - in.reference_now.velocity_rad_s;
  const double proportional_derivative =
      g.kp_Pa_per_rad * e + g.kd_Pa_s_per_rad * velocity_error;

  // Integrate, unless the command saturates and this sample's integration
  // step (-ki Ts e on the command) would push it further out.
  const double integral_candidate = integral_rad_s_ + in.sample_time_s * e;
  const double unsaturated = -(proportional_derivative + g.ki_Pa_per_rad_s * integral_candidate);
  const double integration_step_Pa = -g.ki_Pa_per_rad_s * in.sample_time_s * e;
  const bool winds_up = (unsaturated > in.command_max_Pa && integration_step_Pa > 0.0) ||
                        (unsaturated < in.command_min_Pa && integration_step_Pa < 0.0);
  if (!winds_up) integral_rad_s_ = integral_candidate;
  const double command =
      saturate(-(proportional_derivative + g.ki_Pa_per_rad_s * integral_rad_s_),
               in.command_min_Pa, in.command_max_Pa);
  return command;
}

}  // namespace rehab
