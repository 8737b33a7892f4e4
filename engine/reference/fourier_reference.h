#pragma once
#include "engine/model/joint.h"
#include "engine/reference/fourier_series.h"
#include "engine/reference/reference.h"

namespace rehab {

// The fitted reference: one Fourier series per joint, same period.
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
