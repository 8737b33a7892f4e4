#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/model/controller_config.h"
#include "engine/model/exoskeleton.h"
#include "engine/model/gait.h"
#include "engine/model/load.h"
#include "engine/model/measured_run_settings.h"
#include "engine/model/output_settings.h"
#include "engine/model/patient.h"
#include "engine/model/realism.h"
#include "engine/model/reference_settings.h"
#include "engine/model/safety.h"
#include "engine/model/sensor.h"
#include "engine/model/simulation_settings.h"
#include "engine/model/subject.h"

namespace rehab {

// The design model: the plant as its designer believes it to be, which the
// reference fit and the model-based parts of the controllers (nominal input
// gain, drift, inertia coupling, start offset) use. The scenario's own
// subject and muscles are the true plant, which the simulation integrates.
// They differ when a sweep, session or sample block perturbs the plant
// (dsl/KEYS.md `design`): only these properties can differ; every other
// setting (pressures, pulleys, valves, links) is the device as built and
// known to both.
struct DesignModel {
  Subject subject;
  PerJoint<PamCoefficients> anterior;
  PerJoint<PamCoefficients> posterior;
};

// Everything one run needs, fixed before it starts. Produced by the DSL (or by
// code); read-only to the engine.
struct Scenario {
  std::string name = "default";
  std::string source_text;  // the scenario text it came from, for reports
  Subject subject;
  Exoskeleton exoskeleton = defaultExoskeleton();
  GaitSpec gait;
  LoadProfile load;
  PatientSettings patient;  // the true plant's patient; never read by the controllers
  PlantRealism realism;     // the true plant's realism effects; never read by the controllers
  ControllerConfig controller;
  SensorSettings sensor;
  SimulationSettings simulation;
  ReferenceSettings reference;
  OutputSettings output;
  SafetySettings safety;          // the supervisor (issue 10)
  std::vector<FaultSpec> faults;  // scripted faults, in the order written
  MeasuredRunSettings measured;   // how `rehabsim calibrate` reads a measured run
  // Absent: the designer knows the true plant (what code-built scenarios
  // get). Set by the scenario language unless `design.model = true_plant`.
  std::optional<DesignModel> design;
  // What a sample block drew for this run, (key, value as text), in the
  // block's order: for run.json and the batch summary.
  std::vector<std::pair<std::string, std::string>> sampled_values;

  // Duration of the run: the explicit duration, else cycles / frequency.
  double duration_s() const {
    return simulation.duration_s > 0.0 ? simulation.duration_s : gait.cycles / gait.frequency_Hz;
  }
};

// The design model a designer who believes `nominal` to be the plant holds:
// its subject and muscle coefficients. The scenario language sets it from the
// nominal plant (the common part with the overrides) for every run.
inline DesignModel designModelOf(const Scenario& nominal) {
  DesignModel d;
  d.subject = nominal.subject;
  for (Joint j : kJoints) {
    d.anterior[j] = nominal.exoskeleton.actuators[j].anterior;
    d.posterior[j] = nominal.exoskeleton.actuators[j].posterior;
  }
  return d;
}

// The scenario as the designer models it: `scenario` with its subject and
// muscle coefficients replaced by the design model's (itself when absent).
// What the reference fit and the controllers' models are built from.
inline Scenario designScenario(const Scenario& scenario) {
  Scenario design = scenario;
  if (!scenario.design) return design;
  design.subject = scenario.design->subject;
  for (Joint j : kJoints) {
    design.exoskeleton.actuators[j].anterior = scenario.design->anterior[j];
    design.exoskeleton.actuators[j].posterior = scenario.design->posterior[j];
  }
  design.design.reset();
  return design;
}

}  // namespace rehab
