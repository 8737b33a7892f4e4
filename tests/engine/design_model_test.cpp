// The design model (engine/model/scenario.h): designModelOf takes the
// subject and muscles of the plant the designer believes in, and
// designScenario puts them back into a run whose true plant differs.
#include <gtest/gtest.h>

#include "engine/model/pam_coefficients.h"
#include "engine/model/scenario.h"

namespace rehab {
namespace {

TEST(DesignModel, ThePerturbedRunIsDesignedOnTheNominalPlant) {
  Scenario nominal;
  nominal.subject.mass_kg = 60.0;
  nominal.exoskeleton.actuators.knee.posterior = *pamCoefficientSet("E1");
  Scenario run = nominal;
  run.design = designModelOf(nominal);
  run.subject.mass_kg = 90.0;
  run.subject.height_m = nominal.subject.height_m + 0.1;
  for (Joint j : kJoints) {
    run.exoskeleton.actuators[j].anterior = *pamCoefficientSet("E3");
    run.exoskeleton.actuators[j].posterior = *pamCoefficientSet("E3");
  }
  const Scenario design = designScenario(run);
  EXPECT_FALSE(design.design.has_value());
  EXPECT_EQ(design.subject.mass_kg, 60.0);
  EXPECT_EQ(design.subject.height_m, nominal.subject.height_m);
  for (Joint j : kJoints) {
    const JointActuator& designed = design.exoskeleton.actuators[j];
    const JointActuator& believed = nominal.exoskeleton.actuators[j];
    EXPECT_EQ(designed.anterior.F1_N_per_Pa, believed.anterior.F1_N_per_Pa) << name(j);
    EXPECT_EQ(designed.posterior.K0_N_per_m, believed.posterior.K0_N_per_m) << name(j);
    EXPECT_NE(designed.anterior.F1_N_per_Pa, run.exoskeleton.actuators[j].anterior.F1_N_per_Pa) << name(j);
  }
  // The knee's own posterior set (E1), not a copy of the hip's.
  EXPECT_NE(design.exoskeleton.actuators.knee.posterior.K0_N_per_m,
            design.exoskeleton.actuators.hip.posterior.K0_N_per_m);
}

}  // namespace
}  // namespace rehab
