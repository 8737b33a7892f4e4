#include "engine/model/controller_config.h"

namespace rehab {

const char* name(ControllerKind kind) {
  switch (kind) {
    case ControllerKind::Bsmc: return "bsmc";
    case ControllerKind::Smc: return "smc";
    case ControllerKind::Pid: return "pid";
  }
  return "?";
}

const char* name(ZetaEstimator estimator) {
  switch (estimator) {
    case ZetaEstimator::TimeDelay: return "tde";
    case ZetaEstimator::Model: return "model";
    case ZetaEstimator::None: return "none";
  }
  return "?";
}

double bsmcStabilityBracket(const ControllerGains& g, double Ts) {
  const double Ts2 = Ts * Ts;
  return g.gamma - g.gamma * g.gamma * g.beta * g.beta / 4.0 -
         g.alpha * g.alpha * g.gamma * g.gamma / (4.0 * (1.0 - Ts2)) - Ts2;
}

}  // namespace rehab
