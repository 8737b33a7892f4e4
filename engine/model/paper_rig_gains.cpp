#include "engine/model/paper_rig_gains.h"

namespace rehab {

// The rig's gains come from the procedure of controller_config.cpp
// (`rehabsim tune`, engine/tuning/gain_tuner.h: objective mean RMSE + 0.002
// deg per kPa/s of chattering, robust to 1.25 x the primary gain) run on the
// rig's own plant: the default scenario (70 kg, 1.72 m, 0.2 Hz, no load,
// fitted reference) with `exoskeleton = paper_rig`, one pair of E1 muscles
// per joint on 30 mm pulleys, in each plane, on the ideal plant as the
// default exoskeleton's gains were (the `lab` realism is what the gains are
// then tested against, bench/RESULTS.md "The paper's rig"). Produced by, at
// the commit that set them (--engine fast: the same plant as Simbody to
// 1e-13 deg, bench/RESULTS.md "Fast plant"):
//   vertical BSMC    `rehabsim tune --controller bsmc --set exoskeleton=paper_rig
//                     --set rig.plane=vertical --set plant.realism=ideal --engine fast`
//                    c = 0.1088, scale 0.6936 (0.030 / 0.360 deg, 129 / 132 kPa/s)
//   vertical SMC     `... --controller smc ... rig.plane=vertical ...`
//                    k_s = 40.81, scale 0.5686 (0.036 / 0.499 deg, 128 / 131 kPa/s)
//   horizontal BSMC  `... --controller bsmc ... rig.plane=horizontal ...`
//                    c = 0.1081, scale 0.7    (0.023 / 0.340 deg, 101 / 125 kPa/s)
//   horizontal SMC   `... --controller smc ... rig.plane=horizontal ...`
//                    k_s = 43.38, scale 0.5835 (0.035 / 0.617 deg, 103 / 125 kPa/s)
// (the tuner's 1-cycle runs, hip / knee RMSE and chattering). The same
// procedure on the `lab` plant (drop `--set plant.realism=ideal`) ends on the
// bounds of its search (BSMC c = 0.5 / scale 0.7 vertical, scale 2 for the
// others; hip RMSE 5.5..9.0 deg): the 0.05 deg sensor noise through the
// time-delay estimate and the one pair's small input gain make 2000..24000
// kPa/s of command chattering, which the objective's chattering weight
// (chosen on the ideal plant) then outweighs any tracking; those gains track
// worse than these on every vertical `lab` protocol run (bench/RESULTS.md).
ControllerGains paperRigGains(ControllerKind kind, RigPlane plane) {
  ControllerGains g = defaultGains(kind, Setup::Bench);  // Table 1's rho, alpha, beta, gamma
  const bool vertical = plane == RigPlane::Vertical;
  switch (kind) {
    case ControllerKind::Bsmc:
      g.c1 = vertical ? 0.1088 : 0.1081;
      g.c2 = g.c1;
      g.input_gain_scale = vertical ? 0.6936 : 0.7;
      break;
    case ControllerKind::Smc:
      g.k_s = vertical ? 40.81 : 43.38;
      g.input_gain_scale = vertical ? 0.5686 : 0.5835;
      break;
    case ControllerKind::Pid:
      break;  // not tuned on the rig: the default exoskeleton's bench gains
  }
  return g;
}

ControllerGains defaultGainsFor(ControllerKind kind, const Exoskeleton& exo, ValveCompensation compensation) {
  if (exo.paper_rig && exo.setup == Setup::Bench) return paperRigGains(kind, exo.plane);
  return defaultGains(kind, exo.setup, compensation);
}

}  // namespace rehab
