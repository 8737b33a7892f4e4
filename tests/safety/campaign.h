#pragma once
// The fault campaign of scenarios/safety/ on one paper condition (0.5 Hz,
// load ramp, BSMC): the runs the files expand to, filtered to that
// condition, each simulated on the condition's fitted reference.
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "dsl/load_scenario.h"
#include "engine/reference/fit_reference.h"
#include "engine/sim/simulation.h"
#include "io/gait_loader.h"

namespace rehab::testing {

inline std::string settingOf(const dsl::ScenarioRun& run, const std::string& key) {
  for (const auto& [k, v] : run.settings) {
    if (k == key) return v;
  }
  return "";
}

// The runs of scenarios/safety/FILE, every paper condition.
inline std::vector<dsl::ScenarioRun> campaignRuns(const std::string& file) {
  const dsl::LoadResult r =
      dsl::loadScenarioFile(std::filesystem::path(REHABSIM_SOURCE_DIR) / "scenarios/safety" / file);
  EXPECT_TRUE(r.ok()) << r.formattedDiagnostics();
  return r.runs;
}

// The runs of scenarios/safety/FILE for the paper condition given by its
// sweep values as written (e.g. "0.5 Hz", "ramp", "bsmc").
inline std::vector<dsl::ScenarioRun> campaignRuns(const std::string& file, const std::string& frequency,
                                                  const std::string& load, const std::string& controller) {
  const dsl::LoadResult r =
      dsl::loadScenarioFile(std::filesystem::path(REHABSIM_SOURCE_DIR) / "scenarios/safety" / file);
  EXPECT_TRUE(r.ok()) << r.formattedDiagnostics();
  std::vector<dsl::ScenarioRun> runs;
  for (const dsl::ScenarioRun& run : r.runs) {
    if (settingOf(run, "gait.frequency") == frequency && settingOf(run, "load") == load &&
        settingOf(run, "controller") == controller) {
      runs.push_back(run);
    }
  }
  return runs;
}

// The fitted reference of a run's condition, fitted once per condition.
inline const Reference& conditionReference(const Scenario& scenario) {
  static std::map<std::string, std::shared_ptr<const Reference>> fits;
  const std::string key = std::to_string(scenario.gait.frequency_Hz) + "/" + std::to_string(scenario.load.peak_N()) +
                          "/" + std::to_string(scenario.duration_s());
  auto it = fits.find(key);
  if (it == fits.end()) {
    const GaitProfile profile =
        io::loadBuiltinGaitProfile("opensim_subject01", std::string(REHABSIM_SOURCE_DIR) + "/gait_data");
    const FitResult fit = fitReference(scenario, profile);
    EXPECT_TRUE(fit.feasible) << fit.message;
    it = fits.emplace(key, fit.reference).first;
  }
  return *it->second;
}

// The one run a scenario text expands to (`file_name` names it in the
// diagnostics), with `overrides` as --set gives them; a failure when the
// text has errors or expands to another number of runs.
inline Scenario singleRun(const std::string& text, const std::string& file_name,
                          const std::vector<std::string>& overrides = {}) {
  dsl::LoadOptions options;
  options.overrides = overrides;
  const dsl::LoadResult r = dsl::loadScenarioText(text, file_name, ".", options);
  EXPECT_TRUE(r.ok()) << r.formattedDiagnostics();
  if (r.runs.size() != 1u) {
    ADD_FAILURE() << r.runs.size() << " runs";
    return {};
  }
  return r.runs[0].scenario;
}

// scenarios/paper.rehab for one gait cycle, the reference and controllers
// designed on the nominal plant, with `safety_body` in its safety block and
// `extra` text; `true_muscles`: the set the true plant draws (empty: the
// nominal plant, on which the designer fits the reference).
inline std::string nominalDesignPaperCycle(const std::string& safety_body, const std::string& true_muscles,
                                           const std::string& extra = "") {
  return "include \"" + std::string(REHABSIM_SOURCE_DIR) +
         "/scenarios/paper.rehab\"\n"
         "gait { cycles = 1 }\ndesign { model = nominal }\n"
         "safety { " + safety_body + " }\n" + extra +
         (true_muscles.empty() ? "" : "sample 1 seed 1 { exoskeleton.muscles = choice[" + true_muscles + "] }\n");
}

}  // namespace rehab::testing
