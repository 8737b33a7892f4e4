#include "engine/reference/fourier_series.h"

#include <cmath>
#include <stdexcept>

#include "engine/model/units.h"

namespace rehab {

FourierSeries::FourierSeries(double period_s, std::vector<double> coefficients)
    : period_s_(period_s), harmonics_(static_cast<int>(coefficients.size() / 2)),
      coefficients_(std::move(coefficients)) {
  if (!(period_s_ > 0.0)) throw std::invalid_argument("FourierSeries: the period must be positive");
  if (coefficients_.size() % 2 != 1) throw std::invalid_argument("FourierSeries: needs 2N + 1 coefficients");
}

void FourierSeries::basis(int N, double T, double t, double* value, double* first, double* second) {
  const double w = 2.0 * units::kPi / T;
  const double tau = t - T * std::floor(t / T);  // t reduced to one period
  value[0] = 1.0;
  first[0] = 0.0;
  second[0] = 0.0;
  for (int k = 1; k <= N; ++k) {
    const double kw = k * w;
    const double c = std::cos(kw * tau);
    const double s = std::sin(kw * tau);
    value[k] = c;
    value[N + k] = s;
    first[k] = -kw * s;
    first[N + k] = kw * c;
    second[k] = -kw * kw * c;
    second[N + k] = -kw * kw * s;
  }
}

ReferencePoint FourierSeries::at(double t) const {
  const int n = coefficientCount(harmonics_);
  std::vector<double> b0(n), b1(n), b2(n);
  basis(harmonics_, period_s_, t, b0.data(), b1.data(), b2.data());
  ReferencePoint p;
  for (int i = 0; i < n; ++i) {
    p.angle_rad += coefficients_[i] * b0[i];
    p.velocity_rad_s += coefficients_[i] * b1[i];
    p.acceleration_rad_s2 += coefficients_[i] * b2[i];
  }
  return p;
}

}  // namespace rehab
