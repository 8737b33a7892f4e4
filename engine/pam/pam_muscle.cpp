#include "engine/pam/pam_muscle.h"

#include <algorithm>

namespace rehab {

double muscleDamping_Ns_per_m(const PamCoefficients& c, double P, double ydot) {
  return ydot > 0.0 ? c.B0i_Ns_per_m + c.B1i_Ns_per_m_Pa * P
                    : c.B0d_Ns_per_m + c.B1d_Ns_per_m_Pa * P;
}

double muscleTension_N(const PamCoefficients& c, const MuscleState& s) {
  const double P = s.pressure_Pa;
  const double contractile_N = c.F0_N + c.F1_N_per_Pa * P;
  const double spring_N = (c.K0_N_per_m + c.K1_N_per_m_Pa * P) * s.contraction_m;
  const double damper_N = muscleDamping_Ns_per_m(c, P, s.contraction_rate_m_s) * s.contraction_rate_m_s;
  return std::max(0.0, contractile_N - spring_N - damper_N);
}

double musclePotentialEnergy_J(const PamCoefficients& c, double P, double y) {
  const double K = c.K0_N_per_m + c.K1_N_per_m_Pa * P;
  const double F = c.F0_N + c.F1_N_per_Pa * P;
  return 0.5 * K * y * y - F * y;
}

double clampContraction_m(double y, double L0) {
  return std::clamp(y, 0.0, kPamMaxContractionFraction * L0);
}

}  // namespace rehab
