#pragma once
#include <vector>

#include "engine/reference/fit_reference.h"
#include "io/summary_row.h"

namespace rehab::app {

// The fit's summary as printable rows, e.g. {"hip residual RMS", "0.412 deg"}:
// what `rehabsim fit` prints, fit_summary.json holds and the report shows.
std::vector<io::SummaryRow> fitSummaryRows(const FitSummary& summary);

}  // namespace rehab::app
