#include "engine/control/zeta_estimator.h"

namespace rehab {

double ZetaHat::estimate_rad_s2(const ControlInput& input, double lambda_hat) const {
  switch (kind_) {
    case ZetaEstimator::TimeDelay:
      // Time-delay estimation: the plant's last acceleration minus what the
      // last command contributed to it, i.e. zeta(k-1) taken for zeta(k).
      return input.previous_acceleration_rad_s2 - lambda_hat * previous_command_Pa_;
    case ZetaEstimator::Model:
      return input.zeta_model_rad_s2;
    case ZetaEstimator::None:
      return 0.0;
  }
  return 0.0;
}

}  // namespace rehab
