#include "io/reference_csv.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "engine/model/units.h"

namespace rehab::io {

std::string referenceCsv(const Reference& reference, double duration_s, double sample_time_s) {
  if (!(sample_time_s > 0.0) || !(duration_s >= 0.0)) {
    throw std::invalid_argument("referenceCsv: needs a positive sample time and a duration >= 0");
  }
  std::string out =
      "time_s,hip_angle_deg,hip_velocity_deg_s,hip_acceleration_deg_s2,"
      "knee_angle_deg,knee_velocity_deg_s,knee_acceleration_deg_s2\n";
  const long samples = static_cast<long>(std::floor(duration_s / sample_time_s + 1e-9));
  constexpr double c = units::kRadToDeg;
  char line[256];
  for (long k = 0; k <= samples; ++k) {
    const double t = k * sample_time_s;  // from the index, so no drift accumulates
    const ReferencePoint h = reference.at(Joint::Hip, t);
    const ReferencePoint n = reference.at(Joint::Knee, t);
    std::snprintf(line, sizeof line, "%.6f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", t, c * h.angle_rad, c * h.velocity_rad_s,
                  c * h.acceleration_rad_s2, c * n.angle_rad, c * n.velocity_rad_s, c * n.acceleration_rad_s2);
    out += line;
  }
  return out;
}

}  // namespace rehab::io
