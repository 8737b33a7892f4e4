#include "app/reference_stage.h"

#include <nlohmann/json.hpp>

#include "engine/reference/analytic_reference.h"
#include "engine/reference/fit_reference.h"
#include "engine/reference/sample_reference.h"
#include "io/gait_loader.h"
#include "io/reference_csv.h"

namespace rehab::app {

ReferenceStage buildReference(const Scenario& scenario) {
  ReferenceStage stage;
  if (scenario.reference.source == ReferenceSource::Analytic) {
    stage.reference = std::make_shared<AnalyticReference>(scenario.gait);
    stage.summary_rows.push_back({"reference", "analytic (cosine over each joint's range)"});
    stage.ok = true;
    return stage;
  }
  GaitProfile profile;
  try {
    // The scenario language resolves gait files against the scenario's
    // folder (spec.profile_file is then absolute); built-in names come from
    // gait_data/.
    profile = io::resolveGaitProfile(scenario.gait, ".", io::gaitDataDirectory(REHABSIM_GAIT_DATA_DIR));
  } catch (const std::exception& e) {
    stage.error = std::string("gait profile: ") + e.what();
    return stage;
  }
  const FitResult fit = fitReference(scenario, profile);
  for (const SummaryRow& row : fitSummaryRows(fit.summary)) stage.summary_rows.push_back({row.label, row.value});
  if (!fit.feasible) {
    stage.error = "reference fit infeasible: " + fit.message;
    return stage;
  }
  if (!fit.message.empty()) stage.summary_rows.push_back({"note", fit.message});
  stage.reference = fit.reference;
  stage.ok = true;
  return stage;
}

void writeReferenceFiles(const Scenario& scenario, const ReferenceStage& stage, io::StagedOutput& out) {
  if (!scenario.output.reference) return;
  const ReferenceSamples samples =
      sampleReference(*stage.reference, scenario.duration_s(), scenario.simulation.sample_time_s);
  out.writeText("reference.csv", io::referenceCsv(samples));
  nlohmann::ordered_json summary = nlohmann::ordered_json::object();
  for (const auto& [label, value] : stage.summary_rows) summary[label] = value;
  out.writeText("fit_summary.json", summary.dump(2) + "\n");
}

}  // namespace rehab::app
