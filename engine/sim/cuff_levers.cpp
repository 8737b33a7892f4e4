#include "engine/sim/cuff_levers.h"

namespace rehab {

PerJoint<double> cuffLevers_m(const Cuffs& cuffs, const LegParameters& leg) {
  return {cuffs.thigh_fraction * leg.thigh_length_m, cuffs.shank_fraction * leg.shank_length_m};
}

PerJoint<double> supervisorCuffLevers_m(const Scenario& run) {
  return cuffLevers_m(run.exoskeleton.cuffs, legParameters(designScenario(run)));
}

}  // namespace rehab
