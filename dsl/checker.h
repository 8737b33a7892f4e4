#pragma once
#include "dsl/diagnostic.h"
#include "dsl/document.h"
#include "dsl/run_state.h"

namespace rehab::dsl {

// Applies one setting: looks its key up, reports a duplicate within its
// scope, reads and checks the value, and sets the state. A bad value leaves
// the state as it was (and is reported).
void applyAssignment(RunState& state, const Assignment& assignment, Diagnostics& diagnostics);

// Once every setting of a run is applied: fills in `rated` loads, then checks
// what involves several settings (load point on the shank, pressure limits,
// run length, metrics window, PID gains) as errors, and warns about a load
// above the subject's rated load, BSMC gains outside eq. 29's bracket and a
// reference range outside the subject's range of motion. `fallback` places
// diagnostics about settings left at their defaults.
void finishRun(RunState& state, const SourceLocation& fallback, Diagnostics& diagnostics);

}  // namespace rehab::dsl
