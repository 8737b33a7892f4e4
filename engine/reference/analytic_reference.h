#pragma once
#include "engine/model/gait.h"
#include "engine/reference/reference.h"

namespace rehab {

// A smooth periodic reference without fitting: each joint follows
//   y*(t) = mid + (span / 2) cos(2 pi f t + phase)
// over its range at the gait frequency. Both joints start at the top of their
// range (hip flexed, knee straight), as at heel strike. Phases are settable.
class AnalyticReference final : public Reference {
 public:
  AnalyticReference(const GaitSpec& gait, PerJoint<double> phase_rad = {0.0, 0.0});
  ReferencePoint at(Joint joint, double time_s) const override;
  double period_s() const override { return 1.0 / frequency_Hz_; }

 private:
  double frequency_Hz_;
  PerJoint<AngleRange> range_;
  PerJoint<double> phase_rad_;
};

}  // namespace rehab
