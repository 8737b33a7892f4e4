#include "engine/reference/analytic_reference.h"

#include <cmath>

#include "engine/model/units.h"

namespace rehab {

AnalyticReference::AnalyticReference(const GaitSpec& gait, PerJoint<double> phase_rad)
    : frequency_Hz_(gait.frequency_Hz), range_(gait.range), phase_rad_(phase_rad) {}

ReferencePoint AnalyticReference::at(Joint joint, double t) const {
  const double w = 2.0 * units::kPi * frequency_Hz_;
  const double amplitude = 0.5 * range_[joint].span_rad();
  const double phase = w * t + phase_rad_[joint];
  return {range_[joint].mid_rad() + amplitude * std::cos(phase), -amplitude * w * std::sin(phase),
          -amplitude * w * w * std::cos(phase)};
}

}  // namespace rehab
