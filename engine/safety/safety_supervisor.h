#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "engine/model/exoskeleton.h"
#include "engine/model/safety.h"
#include "engine/safety/torque_hypotheses.h"

namespace rehab {

// What the supervisor knows of the device: fixed at set-up, never the
// controller's state.
struct SupervisedDevice {
  PerJoint<JointActuator> actuators;   // for its own torque estimate and the valve model
  std::array<double, 4> rest_Pa{};     // P0 + P_AP, P0 per joint: the valves' set-points at u = 0
  // The design model's own start equilibrium: the muscle pressures with
  // which the design pair holds the design leg at rest at the start pose
  // (solveStartEquilibrium of the design model). The torque tare's
  // reference; none: the estimate is not tared.
  std::optional<std::array<double, 4>> design_rest_Pa;
  PerJoint<double> cuff_lever_m{0.0, 0.0};
  PerJoint<AngleRange> limit_rad;      // the joint ranges it keeps (resolved: safetyLimits)
  int valve_dead_time_samples = 0;     // what it commands reaches the valves this many samples later
  double sensor_resolution_rad = 0.0;  // the angle sensors' quantisation step (their specification; 0: none)
};

// One sample of what the supervisor reads: its own view of the sensors.
struct SupervisorInput {
  double time_s = 0.0;
  PerJoint<double> reading_rad{0.0, 0.0};        // the angle sensors' readings
  PerJoint<double> planned_rad{0.0, 0.0};        // the session's planned trajectory (the reference), not the controller's state
  // The plan's own motion over the range check's look-ahead L beyond its
  // straight line: plan(t + L) - plan(t) - L plan'(t) (0: a straight plan).
  PerJoint<double> planned_bend_ahead_rad{0.0, 0.0};
  PerJoint<bool> reading_missing{false, false};  // no reading arrived this sample
  std::array<double, 4> pressure_Pa{};           // pressure sensors at the four muscles
  std::array<double, 4> valve_setpoint_Pa{};     // what the valves are told over the next sample (if it does not stop them)
  double supply_Pa = 0.0;                        // supply pressure sensor
  bool command_fresh = true;                     // the controller delivered this sample's command
};

struct SupervisorOutput {
  bool overrides = false;               // the supervisor's set-points reach the valves from now on
  std::array<double, 4> setpoint_Pa{};  // meaningful when overrides
};

// The safety supervisor (issue 10): runs every sample beside the
// controller, from its own reading of the sensors, and on the first
// detection latches the configured stop (SafetySettings::stop, named after
// the IEC 60204-1 categories in engine/model/safety.h).
//
// Detectors (thresholds in SafetySettings, reasons in dsl/KEYS.md):
//   range       y + v L + b outside the joint's limit, L = lookahead, b the
//               plan's own bend over L (SupervisorInput::planned_bend_ahead):
//               a joint that follows its plan turns where the plan turns,
//               so only its speed is extrapolated on a straight line
//   speed       |speed| above max_speed
//   torque      |T| above max_torque, cuff force |T| / lever above
//               max_cuff_force, T the device torque estimate (below; under
//               every muscle set it allows for, muscle_uncertainty)
//   sensor      reading outside limit +- span margin; |dy/dt| above
//               max_reading_rate; the same reading frozen_samples times
//               while the plan, at every lag up to frozen_lag, moved by more
//               than four sensor steps; a reading missing missing_samples
//               times in a row
//   valve, model-free: while every set-point its valve may be acting on
//               (told over the accepted dead time, valve_response_spread x
//               the nominal one, and the last sample) lies more than
//               valve_setpoint_step beyond the pressure on one side, the
//               pressure moving away from them by more than
//               valve_pressure_band in one sample (a stuck valve), or staying
//               within that band for valve_still_time (a dead valve)
//   valve       P further than valve_pressure_error outside the band of its
//               accepted models for longer than valve_time, each the
//               supervisor's own first-order valve
//               P_model(k+1) = P_t + (P_model(k) - P_t) exp(-Ts / tau),
//               P_t = clamp(P_set, P_min, min(P_max, P_cap)), tau and the dead
//               time over valve_response_spread, and P_cap from the supply
//               P_s less valve_supply_margin (the band's low edge) to P_s
//               (its high edge): a regulator that needs supply above its
//               output stalls below P_s
//   supply      supply pressure below supply_low
//   controller  controller_overrun: no fresh command for overrun_samples samples
// Once its stop reaches the valves (after their dead time) it reports the
// safe state (a `safe` event) when every muscle whose valve follows is
// within safe_pressure_tolerance of the stop's target pressure (which its
// command leads by stop_boost), on its pressure sensors. A failed muscle is
// matched by its antagonist in torque (engine/model/safety.h StopKind).
// Its device torque estimate, tared at handover (torque_tare = handover) as
// one zeroes a force sensor: at its first reading (t = 0) the leg is known
// to rest at the start pose y0, so the device then gives the static torque
// the design model needs to hold it there, T_static(y0) = T_d(P_d, y0, 0),
// P_d the design model's own rest pressures (design_rest_Pa). Per joint
//   T_est(t) = T_d(P(t), y(t), v(t)) - [T_d(P_0, y0, 0) - T_d(P_d, y0, 0)],
// T_d the design pair (pairTorque), P(t), y(t), v(t) the measured pressures,
// angle and the supervisor's speed, P_0 the pressures measured at handover;
// the bracket (torque_offset_Nm) is computed once, from measured signals and
// the design model only. Where the true plant is the design model it is 0.
// Assumption: the design model's error is an offset, constant over the run.
// A gain error remains: with true muscles k times the design's about the
// handover point, T_est - T_true = (1 - k) (T_d(P, y, v) - T_d(P_0, y0, 0)),
// so for weaker true muscles (k < 1) the estimate over-reports every change
// of torque from handover (the safe side: it stops early), for stronger ones
// (k > 1) it under-reports it (by (k - 1) / k of the true change).
// Muscle uncertainty (muscle_uncertainty = table_i; default design: the
// design model alone, as above). The true muscles may be any published set
// X of engine/safety/torque_hypotheses.h (the design set, or one of Lilly &
// Quesada 2004's Table I in both muscles of every pair). Each set X gets
// its own estimate, tared against the same static torque, which is a
// property of the leg, not of the muscles:
//   T_X(t) = T_X(P(t), y(t), v(t)) - [T_X(P_0, y0, 0) - T_d(P_d, y0, 0)],
// F_X = T_X / lever. Where the true muscles are set X, T_X carries no gain
// error (only the design leg's static torque error). A check against a
// limit L (max_torque on T, max_cuff_force on F):
//   stops        when every set puts it over L on the same side,
//                min_X F_X > L or max_X F_X < -L (certainly over);
//   warns        (a `warning` event, once per joint and check, no stop) when
//                some set does, max_X |F_X| > L (possibly over).
// Trade-off: a real over-limit force is stopped only once the set that
// reads it lowest passes L, i.e. later than under `design` wherever that set
// is not the design set (the weakest-reading set decides: the warning comes
// first). No plausible set is wrongly stopped on: a device whose muscles are
// one of the sets is stopped only when its own estimate is over L.
// Its speed is its own estimate: v(k) = v(k-1) + g ((y(k) - y(k-1)) / Ts - v(k-1)),
// g = Ts / (Ts + 1 / (2 pi 20 Hz)), independent of the controller's filter.
class SafetySupervisor {
 public:
  SafetySupervisor(const SafetySettings& settings, const SupervisedDevice& device, double sample_time_s);

  SupervisorOutput step(const SupervisorInput& in, std::vector<RunEvent>& events);

  bool stopped() const { return stopped_; }
  double detectionTime_s() const { return detection_s_; }
  bool safe() const { return safe_; }

 private:
  void detect(const SupervisorInput& in, std::vector<RunEvent>& events);
  void sensorFault(Joint j, double t, const std::string& detail, std::vector<RunEvent>& events);
  void raise(double t, const std::string& source, const std::string& detail, std::vector<RunEvent>& events);
  // The device torque and cuff-force checks of joint j (the header's
  // equations), at the reading y and the supervisor's speed v.
  void torqueChecks(Joint j, double y, double v, const SupervisorInput& in, std::vector<RunEvent>& events);
  void warn(double t, Joint j, PerJoint<bool>& warned, const std::string& what, const EstimateSpread& spread,
            double limit, const std::string& unit, std::vector<RunEvent>& events);
  static double nearestToZero(const EstimateSpread& spread);
  std::string spreadText(const EstimateSpread& spread, const std::string& unit) const;
  std::string spreadRange(const EstimateSpread& spread, const std::string& unit) const;
  std::array<double, 4> stopSetpoints(const SupervisorInput& in);
  bool valveStill(int slot, const SupervisorInput& in);
  double plannedAt(Joint j, long sample) const;  // the oldest kept before the ring, the first before the run
  bool planMovedUnderRepeat(Joint j) const;
  bool valveMovingAway(int slot, const SupervisorInput& in) const;
  int setpointSide(int slot, double pressure_Pa) const;
  // The commands that bring the muscles to the stop's target pressures
  // faster (SafetySettings::stop_boost): c = P_t + k (P_t - P).
  std::array<double, 4> boostedCommands(const std::array<double, 4>& target_Pa, const SupervisorInput& in) const;

  SafetySettings settings_;
  SupervisedDevice device_;
  double Ts_;
  double speed_gain_;
  bool first_ = true;
  // The muscle sets the torque estimate allows for ([0] the design model),
  // each set's tare bracket per joint (taken at the first reading) and its
  // estimate of the joint being checked.
  std::vector<MuscleHypothesis> hypotheses_;
  std::vector<PerJoint<double>> torque_offset_Nm_;
  std::vector<double> torque_Nm_;
  PerJoint<bool> torque_warned_{false, false};  // a `warning` written, once per joint and check
  PerJoint<bool> cuff_warned_{false, false};
  PerJoint<double> previous_reading_rad_{0.0, 0.0};
  PerJoint<double> speed_rad_s_{0.0, 0.0};
  PerJoint<int> same_count_{0, 0};
  long sample_ = 0;                                  // samples since the first reading
  PerJoint<long> repeat_start_sample_{0, 0};         // the sample the reading began to repeat at
  std::vector<PerJoint<double>> planned_history_;    // the plan, a ring (plannedAt)
  PerJoint<int> missing_count_{0, 0};
  PerJoint<bool> sensor_failed_{false, false};  // a detection of the joint's angle sensor
  int stale_count_ = 0;
  // The supervisor's valve models, driven by what the valves are told: the
  // nominal valve, the fastest and the slowest it accepts (valve_response_spread).
  struct ValveModels {
    std::array<double, 4> nominal_Pa{};
    std::array<double, 4> fast_Pa{};
    std::array<double, 4> slow_Pa{};
  };
  // Each set twice: with the told set-points capped at the highest output the
  // supply allows (the supply itself) and at the lowest (the supply less
  // valve_supply_margin). The band they span is the accepted one.
  ValveModels full_supply_models_;
  ValveModels low_supply_models_;
  void advanceValveModels(ValveModels& models, const std::array<double, 4>& told,
                          const std::array<double, 4>& told_earlier, double output_cap_Pa) const;
  std::vector<std::array<double, 4>> slow_delay_;  // the slowest valve's extra dead time, a ring
  std::size_t slow_delay_next_ = 0;
  std::array<int, 4> mismatch_count_{};
  // The model-free valve checks (valveStill, valveMovingAway): per valve,
  // the pressure the still window started at, the side its set-point is on
  // (+1 above, -1 below) and the window's samples; the set-points told over
  // the accepted dead time and the last sample (a ring), the pressures of the
  // last sample.
  std::array<double, 4> still_anchor_Pa_{};
  std::array<int, 4> still_side_{};
  std::array<int, 4> still_count_{};
  std::vector<std::array<double, 4>> told_history_;      // capped at the supply
  std::vector<std::array<double, 4>> told_low_history_;  // capped at the supply less valve_supply_margin
  std::size_t told_next_ = 0;
  std::size_t told_count_ = 0;
  std::array<double, 4> previous_pressure_Pa_{};
  std::array<bool, 4> valve_failed_{};
  std::vector<std::string> raised_;  // each detector's source+detail once
  bool stopped_ = false;
  double detection_s_ = -1.0;
  long samples_since_stop_ = 0;
  std::array<double, 4> held_Pa_{};
  PerJoint<double> ramp_target_rad_{0.0, 0.0};
  // The stop's commands on their way through the valve dead time, with the
  // target pressures they bring the muscles to.
  struct StopCommand {
    std::array<double, 4> command_Pa;
    std::array<double, 4> target_Pa;
  };
  std::vector<StopCommand> pipeline_;
  bool safe_ = false;  // commands on their way through the valve dead time
};

// The joint ranges a run keeps: SafetySettings::limit where given, else the
// reference's own extremes +- range_margin (`reference_range`).
PerJoint<AngleRange> safetyLimits(const SafetySettings& settings, const PerJoint<AngleRange>& reference_range);

}  // namespace rehab
