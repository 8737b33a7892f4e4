#pragma once
#include "engine/control/joint_controller.h"
#include "engine/model/controller_config.h"

namespace rehab {

// zeta_hat(k), the estimate of the unknown part of the discrete plant
// y2(k) = zeta(k) + lambda u(k) (SPEC section 9):
//   tde    zeta_hat(k) = a(k-1) - lambda_hat u(k-1), with u(k-1) the saturated
//          command that was applied (0 before the first sample);
//   model  zeta_hat(k) = ControlInput::zeta_model_rad_s2 (nominal model, dP = 0);
//   none   zeta_hat(k) = 0.
// Holds u(k-1); call applied() with each sample's final command.
class ZetaHat {
 public:
  explicit ZetaHat(ZetaEstimator kind) : kind_(kind) {}

  // zeta_hat(k) [rad/s^2] for the sample described by input.
  double estimate_rad_s2(const ControlInput& input, double lambda_hat) const;
  // Records u(k) [Pa], the saturated command of this sample.
  void applied(double command_Pa) { previous_command_Pa_ = command_Pa; }
  void reset() { previous_command_Pa_ = 0.0; }

  ZetaEstimator kind() const { return kind_; }

 private:
  ZetaEstimator kind_;
  double previous_command_Pa_ = 0.0;
};

}  // namespace rehab
