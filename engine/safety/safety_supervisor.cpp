#include "engine/safety/safety_supervisor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "engine/model/units.h"
#include "engine/pam/antagonistic_pair.h"

namespace rehab {

namespace {

// Cut-off of the supervisor's own speed estimate. Assumed: 20 Hz keeps the
// gait's content (below 5 Hz at 0.5 Hz cycles) and damps sample noise.
constexpr double kSpeedCutoff_Hz = 20.0;
// ramp_to_pose: the supervisor's own pose law u = kp (th* - y) - kd v on the
// pair's pressure difference. Assumed gains (no source): 1000 kPa/rad is
// 17.5 kPa per deg, 50 kPa s/rad damps the pose's approach.
constexpr double kRampKp_Pa_per_rad = 1.0e6;
constexpr double kRampKd_Pa_s_per_rad = 5.0e4;

const char* sideName(int slot) { return slot % 2 == 0 ? "anterior" : "posterior"; }
Joint jointOf(int slot) { return slot < 2 ? Joint::Hip : Joint::Knee; }
std::string deg(double rad) {
  std::ostringstream t;
  t.precision(4);
  t << rad * units::kRadToDeg;
  return t.str();
}

// The pressure a valve delivers for a set-point under an output cap (the
// measured supply, or the supply less the regulator's margin): the set-point
// within [P_min, min(P_max, cap)], the cap never below P_min (a lost supply
// leaves the valve at its minimum).
double deliverable_Pa(const ValveParameters& v, double setpoint_Pa, double cap_Pa) {
  const double highest_Pa = std::max(v.min_pressure_Pa, std::min(v.max_pressure_Pa, cap_Pa));
  return std::clamp(setpoint_Pa, v.min_pressure_Pa, highest_Pa);
}

}  // namespace

PerJoint<AngleRange> safetyLimits(const SafetySettings& s, const PerJoint<AngleRange>& reference_range) {
  PerJoint<AngleRange> limits;
  for (Joint j : kJoints) {
    limits[j] = s.limit_given[j] ? s.limit[j]
                                 : AngleRange{reference_range[j].min_rad - s.range_margin_rad,
                                              reference_range[j].max_rad + s.range_margin_rad};
  }
  return limits;
}

SafetySupervisor::SafetySupervisor(const SafetySettings& settings, const SupervisedDevice& device, double Ts)
    : settings_(settings),
      device_(device),
      Ts_(Ts),
      hypotheses_(muscleHypotheses(settings.muscle_uncertainty, device.actuators)),
      torque_offset_Nm_(hypotheses_.size(), PerJoint<double>{0.0, 0.0}),
      torque_Nm_(hypotheses_.size(), 0.0) {
  speed_gain_ = Ts / (Ts + 1.0 / (2.0 * units::kPi * kSpeedCutoff_Hz));
  const auto extra = static_cast<std::size_t>(
      std::lround((settings.valve_response_spread - 1.0) * std::max(0, device.valve_dead_time_samples)));
  slow_delay_.assign(extra, std::array<double, 4>{});
  // The set-points a valve within the accepted dead time may act on over
  // one sample: the last spread x dead time samples' and the sample's.
  told_history_.assign(extra + static_cast<std::size_t>(std::max(0, device.valve_dead_time_samples)) + 1,
                       std::array<double, 4>{});
  told_low_history_ = told_history_;
  // The plan over the longest repeat judged in full (2 s) and the lag.
  planned_history_.assign(static_cast<std::size_t>(std::lround((2.0 + settings.frozen_lag_s) / Ts)) + 1,
                          PerJoint<double>{0.0, 0.0});
}

void SafetySupervisor::raise(double t, const std::string& source, const std::string& detail,
                             std::vector<RunEvent>& events) {
  const std::string key = source + "|" + detail;
  if (std::find(raised_.begin(), raised_.end(), key) != raised_.end()) return;
  raised_.push_back(key);
  events.push_back({t, EventKind::Detection, source, detail});
  if (!stopped_) {
    stopped_ = true;
    detection_s_ = t;
    events.push_back({t, EventKind::Stop, "supervisor", std::string(name(settings_.stop)) + " (" + source + ": " + detail + ")"});
  }
}

void SafetySupervisor::sensorFault(Joint j, double t, const std::string& detail, std::vector<RunEvent>& events) {
  sensor_failed_[j] = true;
  raise(t, std::string(name(j)) + " sensor", detail, events);
}

void SafetySupervisor::detect(const SupervisorInput& in, std::vector<RunEvent>& events) {
  const double t = in.time_s;
  for (Joint j : kJoints) {
    const std::string joint = name(j);
    const double y = in.reading_rad[j];
    const AngleRange& limit = device_.limit_rad[j];
    // Sensor plausibility first: a reading that is not believable also
    // makes the range and speed checks meaningless.
    missing_count_[j] = in.reading_missing[j] ? missing_count_[j] + 1 : 0;
    if (missing_count_[j] >= settings_.missing_samples) sensorFault(j, t, "reading missing", events);
    if (in.reading_missing[j]) continue;
    if (y < limit.min_rad - settings_.sensor_span_margin_rad || y > limit.max_rad + settings_.sensor_span_margin_rad) {
      sensorFault(j, t, "reading out of range (" + deg(y) + " deg)", events);
    }
    if (!first_) {
      const double rate = (y - previous_reading_rad_[j]) / Ts_;
      if (std::abs(rate) > settings_.max_reading_rate_rad_s) {
        sensorFault(j, t, "reading changes implausibly fast (" + deg(rate) + " deg/s)", events);
      }
      same_count_[j] = y == previous_reading_rad_[j] ? same_count_[j] + 1 : 0;
      if (same_count_[j] == 0) repeat_start_sample_[j] = sample_;
      // Before a stop only: once stopped the leg no longer follows the plan.
      if (!stopped_ && same_count_[j] >= settings_.frozen_samples && planMovedUnderRepeat(j)) {
        sensorFault(j, t, "reading frozen", events);
      }
      speed_rad_s_[j] += speed_gain_ * (rate - speed_rad_s_[j]);
    }
    previous_reading_rad_[j] = y;
    const double v = speed_rad_s_[j];
    const double ahead = y + v * settings_.lookahead_s + in.planned_bend_ahead_rad[j];
    if (ahead < limit.min_rad || ahead > limit.max_rad) {
      raise(t, joint, "range: " + deg(y) + " deg at " + deg(v) + " deg/s leaves " + deg(limit.min_rad) + " .. " +
                          deg(limit.max_rad) + " deg",
            events);
    }
    if (std::abs(v) > settings_.max_speed_rad_s) raise(t, joint, "speed " + deg(v) + " deg/s", events);
    torqueChecks(j, y, v, in, events);
  }
  // Valves without a model: a pressure that moves away from every set-point
  // its valve may be acting on, or does not move while they are away.
  if (told_count_ >= told_history_.size()) {
    for (int slot = 0; slot < 4; ++slot) {
      const bool away = valveMovingAway(slot, in);
      const bool still = valveStill(slot, in);
      if (valve_failed_[slot] || !(away || still)) continue;
      valve_failed_[slot] = true;
      raise(t, std::string(name(jointOf(slot))) + " " + sideName(slot) + " valve",
            away ? "pressure moving away from its set-point" : "pressure not moving while its set-point is away",
            events);
    }
  }
  // Valves against the supervisor's own valve model.
  for (int slot = 0; slot < 4; ++slot) {
    // Distance outside the band the accepted valve responses span.
    // A lower cap only lowers a first-order response, so the low edge comes
    // from the models capped at the low supply, the high from the full one.
    const ValveModels& lo = low_supply_models_;
    const ValveModels& hi = full_supply_models_;
    const double low = std::min({lo.nominal_Pa[slot], lo.fast_Pa[slot], lo.slow_Pa[slot]});
    const double high = std::max({hi.nominal_Pa[slot], hi.fast_Pa[slot], hi.slow_Pa[slot]});
    const double P = in.pressure_Pa[slot];
    const double error = P < low ? low - P : (P > high ? P - high : 0.0);
    mismatch_count_[slot] = error > settings_.valve_pressure_error_Pa ? mismatch_count_[slot] + 1 : 0;
    if (mismatch_count_[slot] * Ts_ > settings_.valve_time_s + 1e-12 && !valve_failed_[slot]) {
      valve_failed_[slot] = true;
      raise(t, std::string(name(jointOf(slot))) + " " + sideName(slot) + " valve", "pressure not following its set-point",
            events);
    }
  }
  if (in.supply_Pa < settings_.supply_low_Pa) raise(t, "supply", "pressure low", events);
  stale_count_ = in.command_fresh ? 0 : stale_count_ + 1;
  if (stale_count_ >= settings_.overrun_samples) raise(t, "controller", "no fresh command (overrun)", events);
}

void SafetySupervisor::torqueChecks(Joint j, double y, double v, const SupervisorInput& in,
                                    std::vector<RunEvent>& events) {
  const double t = in.time_s;
  const std::string joint = name(j);
  const double Pa = in.pressure_Pa[2 * index(j)];
  const double Pp = in.pressure_Pa[2 * index(j) + 1];
  // The tare (the header's equation), for every muscle set against the one
  // static torque the design leg needs at y0: at the first reading, at rest
  // (v = 0). A joint whose first reading is missing keeps the untared
  // estimate (its sensor detection stops the run in any case).
  if (first_ && settings_.torque_tare == TorqueTare::Handover && device_.design_rest_Pa) {
    const std::array<double, 4>& Pd = *device_.design_rest_Pa;
    const double static_Nm =
        pairTorque(device_.actuators[j], y, 0.0, Pd[2 * index(j)], Pd[2 * index(j) + 1]).torque_Nm;
    for (std::size_t h = 0; h < hypotheses_.size(); ++h) {
      torque_offset_Nm_[h][j] = pairTorque(hypotheses_[h].actuators[j], y, 0.0, Pa, Pp).torque_Nm - static_Nm;
    }
  }
  for (std::size_t h = 0; h < hypotheses_.size(); ++h) {
    torque_Nm_[h] = pairTorque(hypotheses_[h].actuators[j], y, v, Pa, Pp).torque_Nm - torque_offset_Nm_[h][j];
  }
  const EstimateSpread torque = spreadOf(torque_Nm_);
  if (settings_.max_torque_Nm > 0.0) {
    const LimitVerdict verdict = judgeAgainstLimit(torque, settings_.max_torque_Nm);
    if (verdict == LimitVerdict::CertainlyOver) {
      raise(t, joint, "device torque " + std::to_string(nearestToZero(torque)) + " N m" + spreadText(torque, "N m"),
            events);
    } else if (verdict == LimitVerdict::PossiblyOver) {
      warn(t, j, torque_warned_, "device torque", torque, settings_.max_torque_Nm, "N m", events);
    }
  }
  const double lever = device_.cuff_lever_m[j];
  if (lever > 0.0 && settings_.max_cuff_force_N > 0.0) {
    // F = T / lever, signed (the same side of the limit as the torque).
    EstimateSpread force = torque;
    force.lowest /= lever;
    force.highest /= lever;
    const LimitVerdict verdict = judgeAgainstLimit(force, settings_.max_cuff_force_N);
    if (verdict == LimitVerdict::CertainlyOver) {
      raise(t, joint, "cuff force " + std::to_string(std::abs(nearestToZero(force))) + " N" + spreadText(force, "N"),
            events);
    } else if (verdict == LimitVerdict::PossiblyOver) {
      warn(t, j, cuff_warned_, "cuff force", force, settings_.max_cuff_force_N, "N", events);
    }
  }
}

// The estimate nearest to zero of a spread on one side of zero: the least
// the sets agree on (under `design` the one estimate).
double SafetySupervisor::nearestToZero(const EstimateSpread& s) { return s.lowest > 0.0 ? s.lowest : s.highest; }

// Under `table_i`, which sets give the extremes; nothing under `design`, so
// its detections read as before.
std::string SafetySupervisor::spreadText(const EstimateSpread& s, const std::string& unit) const {
  if (hypotheses_.size() < 2) return "";
  return " under every muscle set (" + spreadRange(s, unit) + ")";
}

// "lowest unit SET .. highest unit SET", the sets that give the extremes.
std::string SafetySupervisor::spreadRange(const EstimateSpread& s, const std::string& unit) const {
  std::ostringstream text;
  text.precision(4);
  text << s.lowest << " " << unit << " " << hypotheses_[s.lowest_index].name << " .. " << s.highest << " " << unit
       << " " << hypotheses_[s.highest_index].name;
  return text.str();
}

void SafetySupervisor::warn(double t, Joint j, PerJoint<bool>& warned, const std::string& what,
                            const EstimateSpread& s, double limit, const std::string& unit,
                            std::vector<RunEvent>& events) {
  if (warned[j]) return;
  warned[j] = true;
  std::ostringstream detail;
  detail.precision(4);
  detail << what << " possibly over its limit " << limit << " " << unit << ", not certainly (" << spreadRange(s, unit)
         << ")";
  events.push_back({t, EventKind::Warning, name(j), detail.str()});
}

std::array<double, 4> SafetySupervisor::boostedCommands(const std::array<double, 4>& target_Pa,
                                                        const SupervisorInput& in) const {
  // c = P_t + k (P_t - P): with the first-order valve P' = (c - P) / tau the
  // muscle approaches P_t as P' = (1 + k) (P_t - P) / tau, i.e. with tau /
  // (1 + k), until c meets the valve's range. The loop through the dead
  // time d, tau s + 1 + k exp(-s d) = 0, has no root on the imaginary axis
  // for k <= 1 (|tau j w + 1| > 1 >= k for w > 0), so it is stable for any
  // dead time and any slower valve. P_t is the target as the measured
  // supply allows it, min(P_target, P_supply), the pressure the safe state
  // is judged against: under a falling supply the muscle then follows the
  // supply down with tau / (1 + k) instead of tau. A failed muscle gets its
  // target (its valve does not act on it anyway).
  std::array<double, 4> command = target_Pa;
  for (int slot = 0; slot < 4; ++slot) {
    if (valve_failed_[slot]) continue;
    const ValveParameters& v = device_.actuators[jointOf(slot)].valve;
    const double reachable = deliverable_Pa(v, target_Pa[slot], in.supply_Pa);
    const double lead = settings_.stop_boost * (reachable - in.pressure_Pa[slot]);
    command[slot] = std::clamp(reachable + lead, v.min_pressure_Pa, v.max_pressure_Pa);
  }
  return command;
}

// Every set-point a valve may be acting on over the last sample (those told
// over the accepted dead time and the sample): on which side of `pressure`
// they all lie more than valve_setpoint_step away (+1 above, -1 below, 0
// neither).
double SafetySupervisor::plannedAt(Joint j, long sample) const {
  const long size = static_cast<long>(planned_history_.size());
  const long i = std::clamp(sample, std::max(0L, sample_ - size + 1), sample_);
  return planned_history_[static_cast<std::size_t>(i % size)][j];
}

bool SafetySupervisor::planMovedUnderRepeat(Joint j) const {
  // A quantised reading repeats by itself while the joint moves less than a
  // step, and a healthy joint lags its plan: at a turning point the plan
  // has turned while the joint still runs on. So the reading is judged
  // frozen only when, for every lag l from 0 to frozen_lag, the plan
  // shifted by l moved by more than four sensor steps over the repeat
  // (any motion, for a sensor without quantisation):
  //   min over l of |plan(k - l) - plan(k0 - l)| > 4 q,
  // k0 the repeat's first sample. Four steps: two of the joint's own motion
  // plus as much again for its error (0.084 deg steps, the default leg at
  // rest accelerating into 0.2 Hz: 0.24 deg planned over 50 ms, 0.08 deg
  // moved).
  const long lag_samples = std::lround(settings_.frozen_lag_s / Ts_);
  double least_rad = std::numeric_limits<double>::infinity();
  for (long l = 0; l <= lag_samples; ++l) {
    least_rad = std::min(least_rad, std::abs(plannedAt(j, sample_ - l) - plannedAt(j, repeat_start_sample_[j] - l)));
  }
  return least_rad > 4.0 * device_.sensor_resolution_rad;
}

int SafetySupervisor::setpointSide(int slot, double pressure_Pa) const {
  // Above: judged on the set-points as the weakest accepted regulator
  // delivers them (capped at the supply less its margin); below: as the
  // strongest does (capped at the supply). A pressure stalled under the
  // supply by less than the margin is not "away" from a set-point above it.
  double lowest = told_low_history_.front()[slot];
  double highest = told_history_.front()[slot];
  for (const std::array<double, 4>& told : told_low_history_) lowest = std::min(lowest, told[slot]);
  for (const std::array<double, 4>& told : told_history_) highest = std::max(highest, told[slot]);
  const double step = settings_.valve_setpoint_step_Pa;
  return lowest > pressure_Pa + step ? 1 : (highest < pressure_Pa - step ? -1 : 0);
}

bool SafetySupervisor::valveMovingAway(int slot, const SupervisorInput& in) const {
  const double before = previous_pressure_Pa_[slot];
  const double moved = in.pressure_Pa[slot] - before;
  const int side = setpointSide(slot, before);
  return side != 0 && side * moved < -settings_.valve_pressure_band_Pa;
}

bool SafetySupervisor::valveStill(int slot, const SupervisorInput& in) {
  const double P = in.pressure_Pa[slot];
  const int side = setpointSide(slot, still_anchor_Pa_[slot]);
  const bool still = std::abs(P - still_anchor_Pa_[slot]) <= settings_.valve_pressure_band_Pa;
  if (still_count_[slot] > 0 && still && side != 0 && side == still_side_[slot]) {
    ++still_count_[slot];
  } else {
    // A new window from this sample: the pressure now is its anchor.
    still_anchor_Pa_[slot] = P;
    still_side_[slot] = setpointSide(slot, P);
    still_count_[slot] = still_side_[slot] != 0 ? 1 : 0;
  }
  // The pressure within the band over (count - 1) samples while its valve
  // acted on set-points all beyond it.
  return still_count_[slot] > 0 && (still_count_[slot] - 1) * Ts_ >= settings_.valve_still_time_s - 1e-12;
}

std::array<double, 4> SafetySupervisor::stopSetpoints(const SupervisorInput& in) {
  std::array<double, 4> set{};
  switch (settings_.stop) {
    case StopKind::Hold: set = held_Pa_; break;
    case StopKind::Vent: set = device_.rest_Pa; break;
    case StopKind::RampToPose:
      for (Joint j : kJoints) {
        // A joint whose own sensor failed cannot be brought to a pose by
        // its reading, nor one whose valve failed by its pair (the one
        // muscle left goes to matching the failed one): it is vented.
        if (sensor_failed_[j] || valve_failed_[2 * index(j)] || valve_failed_[2 * index(j) + 1]) {
          set[2 * index(j)] = device_.rest_Pa[2 * index(j)];
          set[2 * index(j) + 1] = device_.rest_Pa[2 * index(j) + 1];
          continue;
        }
        const AngleRange& limit = device_.limit_rad[j];
        const double pose = settings_.pose_given[j] ? settings_.pose_rad[j] : limit.mid_rad();
        const double step = settings_.ramp_speed_rad_s * Ts_;
        double& target = ramp_target_rad_[j];
        target += std::clamp(pose - target, -step, step);
        const double u = kRampKp_Pa_per_rad * (target - in.reading_rad[j]) - kRampKd_Pa_s_per_rad * speed_rad_s_[j];
        set[2 * index(j)] = device_.rest_Pa[2 * index(j)] + u;
        set[2 * index(j) + 1] = device_.rest_Pa[2 * index(j) + 1] - u;
      }
      break;
  }
  // A muscle that does not follow its valve is matched by its antagonist:
  // the pair gives, at the measured angle and speed, the torque it would give
  // at the stop's own set-points (the supervisor's design model of the pair),
  // as near as the antagonist's range allows. Where the angle reading failed
  // too, the pair keeps the pressure difference it has at rest (P_AP).
  for (Joint j : kJoints) {
    const int a = 2 * index(j);
    const int p = a + 1;
    const JointActuator& pair = device_.actuators[j];
    const ValveParameters& v = pair.valve;
    set[a] = std::clamp(set[a], v.min_pressure_Pa, v.max_pressure_Pa);
    set[p] = std::clamp(set[p], v.min_pressure_Pa, v.max_pressure_Pa);
    if (valve_failed_[a] == valve_failed_[p]) continue;
    const bool anterior_failed = valve_failed_[a];
    if (sensor_failed_[j]) {
      const double offset = device_.rest_Pa[a] - device_.rest_Pa[p];
      if (anterior_failed) set[p] = std::clamp(in.pressure_Pa[a] - offset, v.min_pressure_Pa, v.max_pressure_Pa);
      if (!anterior_failed) set[a] = std::clamp(in.pressure_Pa[p] + offset, v.min_pressure_Pa, v.max_pressure_Pa);
      continue;
    }
    const double y = in.reading_rad[j];
    const double w = speed_rad_s_[j];
    const double wanted_Nm = pairTorque(pair, y, w, set[a], set[p]).torque_Nm;
    // The torque rises with the anterior pressure and falls with the
    // posterior one: bisection on the healthy muscle's pressure.
    const auto torque = [&](double healthy_Pa) {
      return anterior_failed ? pairTorque(pair, y, w, in.pressure_Pa[a], healthy_Pa).torque_Nm
                             : pairTorque(pair, y, w, healthy_Pa, in.pressure_Pa[p]).torque_Nm;
    };
    double lo = v.min_pressure_Pa;
    double hi = v.max_pressure_Pa;
    for (int i = 0; i < 40; ++i) {
      const double mid = 0.5 * (lo + hi);
      const bool too_much = anterior_failed ? torque(mid) < wanted_Nm : torque(mid) > wanted_Nm;
      (too_much ? hi : lo) = mid;
    }
    set[anterior_failed ? p : a] = 0.5 * (lo + hi);
  }
  return set;
}

SupervisorOutput SafetySupervisor::step(const SupervisorInput& in, std::vector<RunEvent>& events) {
  if (!first_) ++sample_;
  planned_history_[static_cast<std::size_t>(sample_ % static_cast<long>(planned_history_.size()))] = in.planned_rad;
  if (first_) {
    for (ValveModels* m : {&full_supply_models_, &low_supply_models_}) {
      m->nominal_Pa = m->fast_Pa = m->slow_Pa = in.pressure_Pa;
    }
    for (std::array<double, 4>& told : slow_delay_) told = in.valve_setpoint_Pa;
  }
  const bool was_stopped = stopped_;
  detect(in, events);
  first_ = false;
  if (stopped_ && !was_stopped) {
    held_Pa_ = in.valve_setpoint_Pa;
    ramp_target_rad_ = in.reading_rad;
  }

  SupervisorOutput out;
  if (stopped_) {
    const std::array<double, 4> target = stopSetpoints(in);
    pipeline_.push_back({boostedCommands(target, in), target});
    if (static_cast<int>(pipeline_.size()) > device_.valve_dead_time_samples) {
      out.overrides = true;
      out.setpoint_Pa = pipeline_.front().command_Pa;
      const std::array<double, 4> arriving_target = pipeline_.front().target_Pa;
      pipeline_.erase(pipeline_.begin());
      // The safe state: the stop in effect at every muscle whose valve
      // follows (its pressure within the tolerance of the pressure the stop
      // brings it to, the target of the command reaching its valve now).
      bool in_effect = true;
      for (int slot = 0; slot < 4; ++slot) {
        if (valve_failed_[slot]) continue;
        const ValveParameters& v = device_.actuators[jointOf(slot)].valve;
        const double wanted = std::clamp(arriving_target[slot], v.min_pressure_Pa, std::min(v.max_pressure_Pa, in.supply_Pa));
        in_effect = in_effect && std::abs(in.pressure_Pa[slot] - wanted) <= settings_.safe_pressure_tolerance_Pa;
      }
      if (in_effect && !safe_) {
        safe_ = true;
        events.push_back({in.time_s, EventKind::Safe, "supervisor", "stop in effect: every following muscle within " +
                                                                        std::to_string(static_cast<int>(settings_.safe_pressure_tolerance_Pa / 1e3)) +
                                                                        " kPa of its stop target"});
      }
    }
  }
  // The valve model advances with what the valves are told over this sample.
  const std::array<double, 4>& told = out.overrides ? out.setpoint_Pa : in.valve_setpoint_Pa;
  // What the model-free checks judge the next samples against: the told
  // set-points within what the valves can deliver (their range, the
  // measured supply), and the pressures now.
  for (int slot = 0; slot < 4; ++slot) {
    const ValveParameters& v = device_.actuators[jointOf(slot)].valve;
    told_history_[told_next_][slot] = deliverable_Pa(v, told[slot], in.supply_Pa);
    told_low_history_[told_next_][slot] = deliverable_Pa(v, told[slot], in.supply_Pa - settings_.valve_supply_margin_Pa);
  }
  told_next_ = (told_next_ + 1) % told_history_.size();
  told_count_ = std::min(told_count_ + 1, told_history_.size());
  previous_pressure_Pa_ = in.pressure_Pa;
  std::array<double, 4> told_earlier = told;  // what the slowest valve acts on now
  if (!slow_delay_.empty()) {
    told_earlier = slow_delay_[slow_delay_next_];
    slow_delay_[slow_delay_next_] = told;
    slow_delay_next_ = (slow_delay_next_ + 1) % slow_delay_.size();
  }
  advanceValveModels(full_supply_models_, told, told_earlier, in.supply_Pa);
  advanceValveModels(low_supply_models_, told, told_earlier, in.supply_Pa - settings_.valve_supply_margin_Pa);
  return out;
}

void SafetySupervisor::advanceValveModels(ValveModels& models, const std::array<double, 4>& told,
                                          const std::array<double, 4>& told_earlier, double output_cap_Pa) const {
  const double spread = settings_.valve_response_spread;
  for (int slot = 0; slot < 4; ++slot) {
    const ValveParameters& v = device_.actuators[jointOf(slot)].valve;
    const double target = deliverable_Pa(v, told[slot], output_cap_Pa);
    const double late_target = deliverable_Pa(v, told_earlier[slot], output_cap_Pa);
    models.nominal_Pa[slot] = target + (models.nominal_Pa[slot] - target) * std::exp(-Ts_ / v.time_constant_s);
    models.fast_Pa[slot] = target + (models.fast_Pa[slot] - target) * std::exp(-Ts_ * spread / v.time_constant_s);
    models.slow_Pa[slot] =
        late_target + (models.slow_Pa[slot] - late_target) * std::exp(-Ts_ / (spread * v.time_constant_s));
  }
}

}  // namespace rehab
