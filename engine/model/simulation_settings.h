#pragma once
#include "engine/model/enum_names.h"

namespace rehab {

// Integrators offered for the continuous plant between control samples.
enum class IntegratorKind { RungeKuttaMerson, RungeKutta3, SemiExplicitEuler2, Verlet };
template <>
struct EnumNames<IntegratorKind> {
  static constexpr std::array<EnumName<IntegratorKind>, 4> table{
      {{"rk_merson", IntegratorKind::RungeKuttaMerson}, {"rk3", IntegratorKind::RungeKutta3},
       {"semi_explicit_euler2", IntegratorKind::SemiExplicitEuler2}, {"verlet", IntegratorKind::Verlet}}};
};

struct SimulationSettings {
  double sample_time_s = 0.005;  // Ts: paper section 4 (MyRIO, 5 ms)
  double duration_s = 0.0;       // 0: gait cycles / frequency
  // Integration between samples: with fixed_steps_per_sample > 0 the
  // integrator takes that many equal steps per sample (cost independent of the
  // motion); with 0 it controls its error to `accuracy`. The default and its
  // measured accuracy: engine/sim/README.md and bench/RESULTS.md.
  IntegratorKind integrator = IntegratorKind::RungeKutta3;
  int fixed_steps_per_sample = 1;
  double accuracy = 1.0e-5;      // relative accuracy when error-controlled
  // Evaluation window for the metrics; [0, 0] means the whole run.
  double metrics_start_s = 0.0;
  double metrics_end_s = 0.0;
  double divergence_limit_rad = 3.0;  // a joint beyond +-this is a diverged run
};

}  // namespace rehab
