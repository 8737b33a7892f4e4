#pragma once
#include <string>

namespace rehab::io {

// One line of a summary shown as a label and its value, e.g.
// {"knee residual RMS", "0.412 deg"}: the one row type of the fit summary on
// the terminal (rehabsim fit), in fit_summary.json and in the run report.
struct SummaryRow {
  std::string label;
  std::string value;
};

}  // namespace rehab::io
