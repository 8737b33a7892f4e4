#pragma once
#include <cstdint>

namespace rehab {

// Angle sensor and the estimates derived from it (SPEC section 7).
struct SensorSettings {
  double noise_std_rad = 0.0;        // Gaussian noise on the sampled angle; off by default
  double quantisation_rad = 0.0;     // resolution; 0 = none
  double filter_cutoff_Hz = 0.0;     // first-order low-pass on v and a; 0 = off
  std::uint64_t noise_seed = 1;      // runs are reproducible
};

}  // namespace rehab
