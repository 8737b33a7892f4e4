#include "engine/sim/integrator_factory.h"

namespace rehab {

using namespace SimTK;

std::unique_ptr<Integrator> makeIntegrator(const System& system, const SimulationSettings& settings) {
  std::unique_ptr<Integrator> integrator;
  switch (settings.integrator) {
    case IntegratorKind::RungeKuttaMerson: integrator = std::make_unique<RungeKuttaMersonIntegrator>(system); break;
    case IntegratorKind::RungeKutta3: integrator = std::make_unique<RungeKutta3Integrator>(system); break;
    case IntegratorKind::SemiExplicitEuler2: integrator = std::make_unique<SemiExplicitEuler2Integrator>(system); break;
    case IntegratorKind::Verlet: integrator = std::make_unique<VerletIntegrator>(system); break;
  }
  integrator->setAllowInterpolation(false);
  integrator->setProjectEveryStep(false);
  if (settings.fixed_steps_per_sample > 0) {
    integrator->setFixedStepSize(settings.sample_time_s / settings.fixed_steps_per_sample);
  } else {
    integrator->setAccuracy(settings.accuracy);
    integrator->setMaximumStepSize(settings.sample_time_s);
  }
  return integrator;
}

}  // namespace rehab
