#pragma once
// Ipopt's second-order derivative checker on a fit program (no iteration):
// it must have run, and found no entry of the gradient, Jacobian or Hessian
// that disagrees with its finite differences.
#include <string>

#include <gtest/gtest.h>

#include "engine/reference/reference_fit_solver.h"

namespace rehab::testing {

inline void expectDerivativeCheckerFindsNoErrors(const Ipopt::SmartPtr<Ipopt::TNLP>& problem) {
  IpoptSettings settings;
  settings.max_iterations = 0;
  settings.derivative_test = "second-order";
  settings.capture_log = true;
  const IpoptOutcome outcome = solveFitProblem(problem, settings);
  EXPECT_NE(outcome.log.find("derivative checker"), std::string::npos) << outcome.log;
  EXPECT_EQ(outcome.log.find("DERIVATIVE CHECKER detected"), std::string::npos) << outcome.log;
  EXPECT_NE(outcome.log.find("No errors detected by derivative checker"), std::string::npos) << outcome.log;
}

}  // namespace rehab::testing
