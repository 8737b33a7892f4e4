#include "engine/tuning/gain_tuner.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>

#include "engine/sim/simulation.h"

namespace rehab {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
const double kScales[] = {0.5, 0.7, 1.0, 1.4, 2.0};

// The primary gain and input_gain_scale of each joint.
struct Choice {
  PerJoint<double> primary{0.0, 0.0};
  PerJoint<double> scale{0.0, 0.0};
  std::array<double, 4> key() const { return {primary.hip, scale.hip, primary.knee, scale.knee}; }
};

ControllerGains withChoice(ControllerGains g, ControllerKind kind, double primary, double scale) {
  if (kind == ControllerKind::Bsmc) {
    g.c1 = primary;
    g.c2 = primary;
  } else {
    g.k_s = primary;
  }
  g.input_gain_scale = scale;
  return g;
}

// Closed-loop runs of the conditions, memoised by (p, s).
class Evaluator {
 public:
  Evaluator(const std::vector<TuneCondition>& conditions, const TuneSettings& settings, TuneResult& out)
      : settings_(settings), out_(out) {
    for (const TuneCondition& c : conditions) {
      Scenario s = *c.scenario;
      s.gait.cycles = settings.cycles;
      s.simulation.duration_s = 0.0;  // the cycles decide
      s.simulation.metrics_start_s = 0.0;
      s.simulation.metrics_end_s = 0.0;
      scenarios_.push_back(std::move(s));
      references_.push_back(c.reference);
    }
  }

  struct Run {
    double objective = kInfinity;
    std::vector<PerJoint<double>> rmse_deg;
    std::vector<PerJoint<double>> chattering;
  };

  const Run& run(const Choice& choice) {
    const auto key = choice.key();
    const auto found = runs_.find(key);
    if (found != runs_.end()) return found->second;
    Run r;
    double sum = 0.0;
    for (std::size_t i = 0; i < scenarios_.size(); ++i) {
      Scenario s = scenarios_[i];
      for (Joint j : kJoints) {
        s.controller.gains[j] = withChoice(s.controller.gains[j], s.controller.kind, choice.primary[j], choice.scale[j]);
      }
      PerJoint<double> rmse{kInfinity, kInfinity}, chattering{kInfinity, kInfinity};
      try {
        const SimulationResult sim = simulate(s, *references_[i]);
        for (Joint j : kJoints) {
          rmse[j] = sim.metrics.joint[j].rmse_deg;
          chattering[j] = sim.metrics.joint[j].chattering_kPa_per_s;
          sum += (rmse[j] + settings_.chattering_weight_deg_per_kPa_s * chattering[j]) / 2.0;
        }
      } catch (const SimulationDiverged&) {
        sum = kInfinity;
      }
      r.rmse_deg.push_back(rmse);
      r.chattering.push_back(chattering);
    }
    r.objective = std::isfinite(sum) ? sum / static_cast<double>(scenarios_.size()) : kInfinity;
    out_.evaluations.push_back({choice.primary, choice.scale, r.objective});
    return runs_.emplace(key, std::move(r)).first->second;
  }

  double robust(const Choice& choice) {
    const double nominal = run(choice).objective;
    Choice margin = choice;
    for (Joint j : kJoints) margin.primary[j] *= settings_.margin_factor;
    return std::max(nominal, run(margin).objective);
  }

 private:
  std::vector<Scenario> scenarios_;
  std::vector<const Reference*> references_;
  TuneSettings settings_;
  TuneResult& out_;
  std::map<std::array<double, 4>, Run> runs_;
};

// Golden-section search of f on [lo, hi] (log coordinates), a fixed number of
// steps; returns the best point evaluated (ties: the first).
template <typename F>
std::pair<double, double> goldenSection(F f, double lo, double hi, int iterations, double best_x, double best_f) {
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = lo, b = hi;
  double x1 = b - ratio * (b - a), x2 = a + ratio * (b - a);
  double f1 = f(x1), f2 = f(x2);
  auto keep = [&](double x, double fx) {
    if (fx < best_f) {
      best_f = fx;
      best_x = x;
    }
  };
  keep(x1, f1);
  keep(x2, f2);
  for (int i = 0; i < iterations; ++i) {
    if (f1 <= f2) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - ratio * (b - a);
      f1 = f(x1);
      keep(x1, f1);
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + ratio * (b - a);
      f2 = f(x2);
      keep(x2, f2);
    }
  }
  return {best_x, best_f};
}

}  // namespace

PrimaryGain primaryGain(ControllerKind kind) {
  switch (kind) {
    case ControllerKind::Bsmc: return {"c1 = c2", 0.02, 0.5};
    case ControllerKind::Smc: return {"k_s", 5.0, 400.0};
    case ControllerKind::Pid: break;
  }
  throw std::invalid_argument("tune: only the sliding-mode controllers (bsmc, smc) are tuned");
}

TuneResult tuneGains(const Scenario& scenario, const Reference& reference, const TuneSettings& settings) {
  return tuneGains(std::vector<TuneCondition>{{&scenario, &reference}}, settings);
}

TuneResult tuneGains(const std::vector<TuneCondition>& conditions, const TuneSettings& settings) {
  if (conditions.empty()) throw std::invalid_argument("tune: no condition to tune on");
  const Scenario& scenario = *conditions.front().scenario;
  const ControllerKind kind = scenario.controller.kind;
  for (const TuneCondition& c : conditions) {
    if (c.scenario->controller.kind != kind) throw std::invalid_argument("tune: the conditions have different controllers");
  }
  const PrimaryGain range = primaryGain(kind);
  if (settings.grid_points < 3 || settings.golden_iterations < 0 || !(settings.cycles > 0.0) ||
      !(settings.margin_factor >= 1.0) || !(settings.chattering_weight_deg_per_kPa_s >= 0.0) ||
      settings.joint_rounds < 0) {
    throw std::invalid_argument("tune: invalid settings");
  }
  TuneResult result;
  result.kind = kind;
  Evaluator evaluator(conditions, settings, result);

  // Steps 1-3 on the gains of `joints` (both: one shared pair), the other
  // joint's held as in `start`; returns the choice and its J_robust.
  const double log_lo = std::log(range.min), log_hi = std::log(range.max);
  const int n = settings.grid_points;
  auto gridP = [&](int i) { return std::exp(log_lo + (log_hi - log_lo) * i / (n - 1)); };
  const int n_scales = static_cast<int>(std::size(kScales));
  auto search = [&](const Choice& start, const std::vector<Joint>& joints) {
    auto at = [&](double p, double s) {
      Choice c = start;
      for (Joint j : joints) {
        c.primary[j] = p;
        c.scale[j] = s;
      }
      return c;
    };
    // 1. Grid, log-spaced in p.
    int best_i = 0, best_s = 0;
    double best = kInfinity;
    for (int i = 0; i < n; ++i) {
      for (int si = 0; si < n_scales; ++si) {
        const double J = evaluator.robust(at(gridP(i), kScales[si]));
        if (J < best) {
          best = J;
          best_i = i;
          best_s = si;
        }
      }
    }
    if (!std::isfinite(best)) return std::make_pair(start, kInfinity);
    // 2. Golden section on log p at the best scale, between the grid neighbours.
    const double grid_scale = kScales[best_s];
    const double p_lo = std::log(gridP(std::max(0, best_i - 1))), p_hi = std::log(gridP(std::min(n - 1, best_i + 1)));
    const auto [log_p, J_p] = goldenSection([&](double x) { return evaluator.robust(at(std::exp(x), grid_scale)); },
                                            p_lo, p_hi, settings.golden_iterations, std::log(gridP(best_i)), best);
    const double primary = std::exp(log_p);
    // 3. Golden section on log s at that p.
    const double s_lo = std::log(kScales[std::max(0, best_s - 1)]);
    const double s_hi = std::log(kScales[std::min(n_scales - 1, best_s + 1)]);
    const auto [log_s, J_s] = goldenSection([&](double x) { return evaluator.robust(at(primary, std::exp(x))); },
                                            s_lo, s_hi, settings.golden_iterations, std::log(grid_scale), J_p);
    return std::make_pair(at(primary, std::exp(log_s)), J_s);
  };

  auto [choice, J] = search(Choice{}, {Joint::Hip, Joint::Knee});
  if (!std::isfinite(J)) throw std::runtime_error("tune: every grid point diverged or limit-cycled");
  result.shared_objective = J;
  // 4. Per joint, coordinate descent; a joint's gains change only if J_robust falls.
  for (int round = 0; round < settings.joint_rounds; ++round) {
    for (Joint j : kJoints) {
      const auto [candidate, J_candidate] = search(choice, {j});
      if (J_candidate < J) {
        choice = candidate;
        J = J_candidate;
      }
    }
  }

  result.primary = choice.primary;
  result.input_gain_scale = choice.scale;
  result.objective = J;
  for (Joint j : kJoints) result.gains[j] = withChoice(scenario.controller.gains[j], kind, choice.primary[j], choice.scale[j]);
  const Evaluator::Run& chosen = evaluator.run(choice);
  result.rmse_deg = chosen.rmse_deg.front();
  result.chattering_kPa_per_s = chosen.chattering.front();
  result.condition_rmse_deg = chosen.rmse_deg;
  result.condition_chattering_kPa_per_s = chosen.chattering;
  return result;
}

}  // namespace rehab
