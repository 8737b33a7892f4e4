#include "app/reference_stage.h"

#include "engine/reference/analytic_reference.h"

namespace rehab::app {

ReferenceStage buildReference(const Scenario& scenario) {
  ReferenceStage stage;
  stage.reference = std::make_shared<AnalyticReference>(scenario.gait);
  stage.summary_rows.push_back({"reference", "analytic (cosine over each joint's range)"});
  stage.ok = true;
  return stage;
}

void writeReferenceFiles(const Scenario&, const ReferenceStage&, io::StagedOutput&) {}

}  // namespace rehab::app
