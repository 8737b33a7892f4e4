#pragma once
#include "engine/model/controller_config.h"
#include "engine/model/exoskeleton.h"

namespace rehab {

// The default gains of the paper's rig (`exoskeleton = paper_rig`, bench
// set-up), per plane: Table 1's rho, alpha, beta, gamma and the rig's own
// `rehabsim tune` result for the gains Table 1 does not give (values and the
// commands that produced them in paper_rig_gains.cpp and dsl/KEYS.md).
ControllerGains paperRigGains(ControllerKind kind, RigPlane plane);

// The default gains of a controller kind on an exoskeleton: the rig's own on
// the bench paper rig, else defaultGains(kind, setup) (the default
// exoskeleton's, unchanged). A worn paper rig keeps the worn defaults: the
// rig was not tuned worn (`rehabsim tune` on the scenario gives its gains).
// compensation: the joint's valve compensation (defaultGains; the rig's
// gains are the same with and without it).
ControllerGains defaultGainsFor(ControllerKind kind, const Exoskeleton& exoskeleton,
                                ValveCompensation compensation = ValveCompensation::None);

}  // namespace rehab
