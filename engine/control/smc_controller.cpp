#include "engine/control/smc_controller.h"

#include "engine/control/control_input_checks.h"
#include "engine/control/dead_time_predictor.h"
#include "engine/control/switching.h"

namespace rehab {

SmcController::SmcController(ZetaEstimator zeta, const ControllerGains& gains,
                             ValveCompensation compensation)
    : gains_(gains), compensator_(compensation, zeta, gains.zeta_cutoff_Hz), zeta_hat_(zeta, gains.zeta_cutoff_Hz) {
  checkGains(gains_);
}

void SmcController::reset() {
  zeta_hat_.reset();
  compensator_.reset();
}

double SmcController::command_Pa(const ControlInput& measured) {
  const double lambda_hat = checkedLambdaHat(measured, gains_.input_gain_scale);
  // zeta_hat from the measured signals; the law sees the measured state and
  // it, or with the predictor both one dead time ahead (ValveCompensator).
  const double zeta_hat_measured = zeta_hat_.estimate_rad_s2(measured, lambda_hat);
  const LawView view = compensator_.view(measured, zeta_hat_measured, zeta_hat_.valve());
  const ControlInput& in = view.input;
  const double zeta_hat = view.zeta_hat_rad_s2;
  const ControllerGains& g = gains_;
  const ReferencePoint& ref = in.reference_now;

  const double e = in.angle_rad - ref.angle_rad;
  const double velocity_error = in.velocity_rad_s - ref.velocity_rad_s;
  const double s = velocity_error + g.alpha * e;
  // Desired acceleration: follow y*'' while pulling s to zero.
  const double desired_acceleration = ref.acceleration_rad_s2 - g.alpha * velocity_error -
                                      g.rho * switching(s, g.phi) - g.k_s * s;
  const double command = saturate((desired_acceleration - zeta_hat) / lambda_hat,
                                  in.command_min_Pa, in.command_max_Pa);
  zeta_hat_.applied(command);
  compensator_.applied(command);
  return command;
}

}  // namespace rehab
