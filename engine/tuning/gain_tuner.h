#pragma once
#include <vector>

#include "engine/model/controller_config.h"
#include "engine/model/scenario.h"
#include "engine/reference/reference.h"

namespace rehab {

// One gain-selection procedure for every sliding-mode controller kind (fair
// comparisons), run on the scenario's own plant (subject, set-up, load, gait,
// valves): the gains Table 1 does not give, per joint j,
//   primary p_j = c1 = c2 (BSMC) or k_s [1/s] (SMC),   s_j = input_gain_scale,
// chosen by minimising the stated objective
//   J(p, s) = mean over the joints of RMSE [deg] + w * chattering [kPa/s]
//   J_robust(p, s) = max(J(p, s), J(m p, s))   (m = margin_factor, both p_j)
// so that a point whose slightly more aggressive neighbour limit-cycles is not
// chosen. Each J is a closed-loop run of `cycles` gait cycles; a diverging run
// counts as +infinity. Steps, all bounded and deterministic:
//   1. shared gains (p_hip = p_knee, s_hip = s_knee): a grid of p on
//      `grid_points` log-spaced values over [p_min, p_max] x s in
//      {0.5, 0.7, 1, 1.4, 2};
//   2. golden-section search on log p between the grid neighbours of the best
//      point, at its s (`golden_iterations` steps);
//   3. the same on log s between its grid neighbours, at that p;
//   4. per joint (`joint_rounds` rounds, 0 = shared gains only), coordinate
//      descent: for the hip, then the knee, the other joint's gains held,
//      the same grid in (p_j, s_j), then steps 2 and 3 on p_j and s_j; a
//      joint's gains change only if J_robust falls (so the result is never
//      worse than the shared choice).
// Other gains (rho, alpha, beta, gamma, phi) stay as the scenario gives them.
// Over several conditions (TuneCondition: the same scenario at other gait
// frequencies, subjects, loads, each with its own reference), J(p, s) is the
// mean of the conditions' J, and a run diverging in any condition makes it
// +infinity: one set of gains good across the conditions, not at one.
struct TuneSettings {
  double chattering_weight_deg_per_kPa_s = 0.002;  // w: 100 kPa/s costs 0.2 deg
  double margin_factor = 1.25;                    // m
  double cycles = 1.0;
  int grid_points = 9;
  int golden_iterations = 6;
  int joint_rounds = 0;  // rounds of step 4 (per-joint gains); 0 = one gain pair for both joints
};

struct TuneEvaluation {
  PerJoint<double> primary{0.0, 0.0};
  PerJoint<double> input_gain_scale{0.0, 0.0};
  double objective = 0.0;  // J(p, s), +inf when the run diverged
};

// One condition the gains are tuned on: a scenario and the reference it tracks.
struct TuneCondition {
  const Scenario* scenario = nullptr;
  const Reference* reference = nullptr;
};

struct TuneResult {
  ControllerKind kind = ControllerKind::Bsmc;
  PerJoint<ControllerGains> gains;  // the scenario's gains with p_j and s_j chosen
  PerJoint<double> primary{0.0, 0.0};
  PerJoint<double> input_gain_scale{0.0, 0.0};
  double objective = 0.0;           // J_robust at the choice
  double shared_objective = 0.0;    // J_robust at the shared choice of steps 1-3
  PerJoint<double> rmse_deg{0.0, 0.0};              // at the choice, the first condition
  PerJoint<double> chattering_kPa_per_s{0.0, 0.0};
  std::vector<PerJoint<double>> condition_rmse_deg;  // at the choice, per condition
  std::vector<PerJoint<double>> condition_chattering_kPa_per_s;
  std::vector<TuneEvaluation> evaluations;  // every run, in order
};

// The primary gain's name and search bounds for a kind ("c1 = c2" 0.02..0.5,
// "k_s" 5..400 1/s). Throws std::invalid_argument for PID (its three gains are
// not a sliding-mode controller's).
struct PrimaryGain {
  const char* name;
  double min;
  double max;
};
PrimaryGain primaryGain(ControllerKind kind);

TuneResult tuneGains(const Scenario& scenario, const Reference& reference, const TuneSettings& settings = {});
// The same over several conditions (at least one; the first gives the
// controller kind and the gains the choice starts from; all of one kind).
TuneResult tuneGains(const std::vector<TuneCondition>& conditions, const TuneSettings& settings = {});

}  // namespace rehab
