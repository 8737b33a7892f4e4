#pragma once
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/model/scenario.h"
#include "engine/reference/reference.h"
#include "io/staged_output.h"

namespace rehab::app {

// The reference a run tracks: fitted to the scenario's gait profile (Ipopt
// stage) or the analytic curve, per scenario.reference.source.
struct ReferenceStage {
  bool ok = false;
  std::string error;
  std::shared_ptr<const Reference> reference;
  std::vector<std::pair<std::string, std::string>> summary_rows;  // for tables and reports
};

ReferenceStage buildReference(const Scenario& scenario);

// reference.csv and the fit summary, when the scenario asks for them.
void writeReferenceFiles(const Scenario& scenario, const ReferenceStage& stage, io::StagedOutput& out);

}  // namespace rehab::app
