#pragma once
#include "engine/model/joint.h"

namespace rehab {

// Desired motion of one joint at one instant.
struct ReferencePoint {
  double angle_rad = 0.0;
  double velocity_rad_s = 0.0;
  double acceleration_rad_s2 = 0.0;
};

// The reference the controllers track: y*, y*' and y*'' at any time (SPEC
// section 8). Implementations are periodic and C2; they are immutable and
// safe to share between threads.
class Reference {
 public:
  virtual ~Reference() = default;
  virtual ReferencePoint at(Joint joint, double time_s) const = 0;
  virtual double period_s() const = 0;
};

}  // namespace rehab
