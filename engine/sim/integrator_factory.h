#pragma once
#include <memory>

#include <Simbody.h>

#include "engine/model/simulation_settings.h"

namespace rehab {

// The Simbody integrator a run uses, configured from the settings: it stops
// exactly at every sample time (no interpolation), either with
// fixed_steps_per_sample equal steps or error-controlled at `accuracy`.
std::unique_ptr<SimTK::Integrator> makeIntegrator(const SimTK::System& system, const SimulationSettings& settings);

}  // namespace rehab
