#include "engine/model/load.h"

#include <algorithm>

namespace rehab {

double LoadProfile::magnitude_N(double t) const {
  switch (kind) {
    case LoadKind::None:
      return 0.0;
    case LoadKind::Constant:
      return constant_N;
    case LoadKind::Ramp: {
      if (ramp_duration_s <= 0.0 || t >= ramp_duration_s) return ramp_to_N;
      const double s = std::max(0.0, t) / ramp_duration_s;
      return ramp_from_N + s * (ramp_to_N - ramp_from_N);
    }
    case LoadKind::Steps: {
      double value = 0.0;
      for (const LoadStep& step : steps) {
        if (t >= step.start_time_s) value = step.force_N;
      }
      return value;
    }
  }
  return 0.0;
}

double LoadProfile::peak_N() const {
  switch (kind) {
    case LoadKind::None:
      return 0.0;
    case LoadKind::Constant:
      return constant_N;
    case LoadKind::Ramp:
      return std::max(ramp_from_N, ramp_to_N);
    case LoadKind::Steps: {
      double peak = 0.0;
      for (const LoadStep& step : steps) peak = std::max(peak, step.force_N);
      return peak;
    }
  }
  return 0.0;
}

}  // namespace rehab
