#pragma once
#include "engine/model/joint.h"
#include "engine/reference/fourier_series.h"
#include "engine/reference/reference.h"

namespace rehab {

// The fitted reference: one Fourier series per joint, same period.
// Why a Fourier series rather than a periodic spline: periodicity and C2 (in
// fact C-infinity) hold exactly by construction, with no end conditions to
// impose; derivatives are analytic and cheap; a gait cycle is well described
// by 6-10 harmonics (2N + 1 unknowns per joint, a small NLP); and the
// smoothness penalty is diagonal in the coefficients. A spline's local
// control is not needed for a smooth normative cycle.
class FourierReference final : public Reference {
 public:
  explicit FourierReference(PerJoint<FourierSeries> series);
  ReferencePoint at(Joint joint, double time_s) const override { return series_[joint].at(time_s); }
  double period_s() const override { return series_.hip.period_s(); }
  const FourierSeries& series(Joint joint) const { return series_[joint]; }

 private:
  PerJoint<FourierSeries> series_;
};

}  // namespace rehab
