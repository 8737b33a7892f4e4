// The paper rig's own default gains (engine/model/paper_rig_gains.h): taken
// by `exoskeleton = paper_rig` on the bench, per plane and controller kind;
// the default exoskeleton's gains unchanged; a gain written wins.
#include <gtest/gtest.h>

#include "engine/model/paper_rig_gains.h"
#include "tests/realism/one_run.h"

namespace rehab {
namespace {

using testing::loadOneRun;

void expectSameTunedGains(const ControllerGains& a, const ControllerGains& b) {
  EXPECT_EQ(a.c1, b.c1);
  EXPECT_EQ(a.c2, b.c2);
  EXPECT_EQ(a.k_s, b.k_s);
  EXPECT_EQ(a.input_gain_scale, b.input_gain_scale);
  EXPECT_EQ(a.rho, b.rho);
  EXPECT_EQ(a.alpha, b.alpha);
}

TEST(PaperRigGains, TheRigTakesItsOwnTunedGainsPerPlaneAndKind) {
  for (const char* kind : {"bsmc", "smc"}) {
    for (const char* plane : {"vertical", "horizontal"}) {
      const Scenario s =
          loadOneRun(std::string("rig.plane = ") + plane + "\nexoskeleton = paper_rig\ncontroller = " + kind + "\n");
      const ControllerKind k = s.controller.kind;
      const ControllerGains rig = paperRigGains(k, s.exoskeleton.plane);
      for (Joint j : kJoints) expectSameTunedGains(s.controller.gains[j], rig);
      // The rig's tune differs from the default exoskeleton's bench gains.
      const ControllerGains bench = defaultGains(k, Setup::Bench);
      if (k == ControllerKind::Bsmc) {
        EXPECT_NE(rig.c1, bench.c1) << plane;
      } else {
        EXPECT_NE(rig.k_s, bench.k_s) << plane;
      }
    }
  }
  // The planes were tuned each on its own plant.
  EXPECT_NE(paperRigGains(ControllerKind::Bsmc, RigPlane::Vertical).c1,
            paperRigGains(ControllerKind::Bsmc, RigPlane::Horizontal).c1);
  EXPECT_NE(paperRigGains(ControllerKind::Smc, RigPlane::Vertical).k_s,
            paperRigGains(ControllerKind::Smc, RigPlane::Horizontal).k_s);
}

TEST(PaperRigGains, TheDefaultExoskeletonKeepsItsGains) {
  for (const char* kind : {"bsmc", "smc"}) {
    const Scenario s = loadOneRun(std::string("controller = ") + kind + "\n");
    for (Joint j : kJoints) expectSameTunedGains(s.controller.gains[j], defaultGains(s.controller.kind, Setup::Bench));
    const Scenario back = loadOneRun(std::string("exoskeleton = default\ncontroller = ") + kind + "\n");
    EXPECT_FALSE(s.exoskeleton.paper_rig);
    EXPECT_FALSE(back.exoskeleton.paper_rig);
    for (Joint j : kJoints) expectSameTunedGains(back.controller.gains[j], defaultGains(back.controller.kind, Setup::Bench));
  }
}

TEST(PaperRigGains, WrittenGainsWinAndAWornRigKeepsTheWornDefaults) {
  const Scenario s = loadOneRun("exoskeleton = paper_rig\ncontroller bsmc { c1 = 0.3  c2 = 0.3 }\n");
  EXPECT_EQ(s.controller.gains.hip.c1, 0.3);
  EXPECT_EQ(s.controller.gains.hip.input_gain_scale,
            paperRigGains(ControllerKind::Bsmc, RigPlane::Vertical).input_gain_scale);
  const Scenario worn = loadOneRun("exoskeleton = paper_rig\nexoskeleton { setup = worn }\n");
  for (Joint j : kJoints) expectSameTunedGains(worn.controller.gains[j], defaultGains(ControllerKind::Bsmc, Setup::Worn));
}

}  // namespace
}  // namespace rehab
