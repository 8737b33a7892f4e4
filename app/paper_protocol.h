#pragma once
#include <vector>

#include "engine/model/scenario.h"

namespace rehab::app {

// The paper's experiment (section 4): 2 gait frequencies (0.2, 0.5 Hz) x
// without / with load (ramp 0 -> 75.44 N at the ankle over 15 s) x BSMC and
// SMC with Table 1's gains, bench set-up, 3 gait cycles each. In the order
// frequency, load, controller.
std::vector<Scenario> paperConditions();

}  // namespace rehab::app
