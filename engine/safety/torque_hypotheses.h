#pragma once
#include <string>
#include <vector>

#include "engine/model/exoskeleton.h"
#include "engine/model/safety.h"

namespace rehab {

// The muscle sets the supervisor's device torque estimate allows for
// (SafetySettings::muscle_uncertainty). Each is the design pairs (their
// geometry, muscles per side and valves) with one set of muscle
// coefficients:
//   design   the design model alone (name "design");
//   table_i  the design model, then every set of Lilly & Quesada 2004
//            (IEEE TNSRE 12(3):349-359) Table I, "ideal" (Reynolds et al.
//            2003) and S1, E1, S2, E2, S3, E3 (engine/model/pam_coefficients),
//            the same set in both muscles of every pair, as the source
//            applies its perturbed sets to the whole device.
struct MuscleHypothesis {
  std::string name;
  PerJoint<JointActuator> actuators;
};
std::vector<MuscleHypothesis> muscleHypotheses(MuscleUncertainty uncertainty, const PerJoint<JointActuator>& design);

// A value estimated under every hypothesis, against a symmetric limit L > 0:
//   certainly over  every estimate beyond L on the same side
//                   (min_X v_X > L, or max_X v_X < -L);
//   possibly over   some estimate beyond L (max_X |v_X| > L), not certainly;
//   within          none.
enum class LimitVerdict { Within, PossiblyOver, CertainlyOver };
struct EstimateSpread {
  double lowest = 0.0;
  double highest = 0.0;
  std::size_t lowest_index = 0;
  std::size_t highest_index = 0;
};
EstimateSpread spreadOf(const std::vector<double>& estimates);
LimitVerdict judgeAgainstLimit(const EstimateSpread& spread, double limit);

}  // namespace rehab
