#include "dsl/keys.h"

#include <cmath>
#include <filesystem>
#include <optional>

#include "engine/model/exoskeleton.h"
#include "engine/model/pam_coefficients.h"
#include "engine/model/realism.h"
#include "engine/model/units.h"

namespace rehab::dsl {

PerJoint<AngleRange> defaultRangeOfMotion() {
  return {{units::deg(-30.0), units::deg(120.0)}, {units::deg(-135.0), units::deg(0.0)}};
}

// Profiles built into the program (gait_data/README.md); the same list as
// io::builtinGaitProfileNames() (a test keeps them equal; dsl/ does not link
// io/). A file is given with gait.file.
const std::vector<std::string>& builtinGaitProfiles() {
  static const std::vector<std::string> names = {"opensim_subject01", "schwartz2008_children"};
  return names;
}

void KeyTable::add(std::string key, std::string slot, KeyApply apply) {
  std::string prefix;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    children_[prefix].insert(part);
    if (dot == std::string::npos) break;
    prefix = key.substr(0, dot);
    start = dot + 1;
  }
  index_[key] = keys_.size();
  keys_.push_back({std::move(key), std::move(slot), std::move(apply)});
}

const KeySpec* KeyTable::find(const std::string& key) const {
  auto it = index_.find(key);
  return it == index_.end() ? nullptr : &keys_[it->second];
}

bool KeyTable::isSection(const std::string& prefix) const { return children_.count(prefix) > 0; }

void KeyTable::addRepeatableSection(std::string section) { repeatable_.insert(std::move(section)); }
bool KeyTable::isRepeatable(const std::string& section) const { return repeatable_.count(section) > 0; }

std::vector<std::string> KeyTable::children(const std::string& prefix) const {
  auto it = children_.find(prefix);
  if (it == children_.end()) return {};
  return {it->second.begin(), it->second.end()};
}

namespace {

// A QuantitySpec with its bounds given in its own unit.
QuantitySpec q(Dimension d, const char* what, const char* unit, double unit_si, double min, double max,
               bool min_exclusive = false) {
  return {d, what, unit, unit_si, min * unit_si, max * unit_si, min_exclusive};
}

// A path value relative to the folder of the file it is written in (the
// current folder for --set): the text as written and its absolute form, or
// nothing after a located error (not text, or empty: "'KEY' needs a WHAT").
struct PathValue {
  std::string written;
  std::filesystem::path resolved;
};
std::optional<PathValue> pathBesideFile(KeyContext& c, const char* what) {
  auto v = c.read.text(c.value());
  if (!v) return std::nullopt;
  if (v->empty()) {
    c.read.error(c.value().location, "'" + c.read.key() + "' needs a " + what);
    return std::nullopt;
  }
  std::error_code ec;
  return PathValue{*v, std::filesystem::absolute(c.assignment.directory / *v, ec).lexically_normal()};
}

// Dimensions beyond the base ones.
constexpr Dimension kAngularVelocity{0, 0, -1, 1};
constexpr Dimension kAngularAcceleration{0, 0, -2, 1};
constexpr Dimension kStiffness{0, 1, -2, 0};          // N/m
constexpr Dimension kDamping{0, 1, -1, 0};            // N s/m
constexpr Dimension kStiffnessPerPressure{1, 0, 0, 0};  // N/(m Pa) = m
constexpr Dimension kDampingPerPressure{1, 0, 1, 0};    // N s/(m Pa) = m s
constexpr Dimension kForcePerPressure{2, 0, 0, 0};      // N/Pa = m^2
constexpr Dimension kRotaryDamping{2, 1, -1, -1};       // N m s/rad
constexpr Dimension kPressurePerAngle{-1, 1, -2, -1};   // Pa/rad
constexpr Dimension kPressurePerAngleTime{-1, 1, -3, -1};  // Pa/(rad s)
constexpr Dimension kPressureTimePerAngle{-1, 1, -1, -1};  // Pa s/rad

const QuantitySpec kPlainGain = q(dim::kNone, "a plain number", "", 1.0, 0.0, 1.0e6);
const QuantitySpec kFraction = q(dim::kNone, "a fraction", "", 1.0, 0.0, 1.0);
const QuantitySpec kForce = q(dim::kForce, "a force", "N", 1.0, 0.0, 2000.0);
const QuantitySpec kLoadTime = q(dim::kTime, "a time", "s", 1.0, 0.0, 36000.0);
const QuantitySpec kJointAngle = q(dim::kAngle, "an angle", "deg", units::kDegToRad, -180.0, 180.0);
const QuantitySpec kPressure = q(dim::kPressure, "a pressure", "kPa", units::kKpaToPa, 0.0, 1500.0);

const std::vector<std::string> kJointPrefixes = {"", "hip.", "knee."};

// The joints a key variant applies to: "" = both.
std::vector<Joint> jointsOf(const std::string& variant) {
  if (variant == "hip.") return {Joint::Hip};
  if (variant == "knee.") return {Joint::Knee};
  return {Joint::Hip, Joint::Knee};
}

class Builder {
 public:
  explicit Builder(KeyTable& t) : table_(t) {}

  // A key (and its aliases, same slot) holding one quantity.
  void quantity(const std::string& key, QuantitySpec spec, std::function<void(RunState&, double)> set,
                const std::vector<std::string>& aliases = {}) {
    KeyApply apply = [spec, set](KeyContext& c) {
      if (auto v = c.read.quantity(c.value(), spec)) set(c.state, *v);
    };
    add(key, apply, aliases);
  }

  // section.name, section.hip.name, section.knee.name (plus aliases of name).
  void jointQuantity(const std::string& section, const std::string& name, QuantitySpec spec,
                     std::function<void(RunState&, Joint, double)> set, const std::vector<std::string>& aliases = {}) {
    for (const std::string& variant : kJointPrefixes) {
      const std::vector<Joint> joints = jointsOf(variant);
      std::vector<std::string> full_aliases;
      for (const std::string& a : aliases) full_aliases.push_back(section + "." + variant + a);
      quantity(section + "." + variant + name, spec, [joints, set](RunState& s, double v) {
        for (Joint j : joints) set(s, j, v);
      }, full_aliases);
    }
  }

  void add(const std::string& key, const KeyApply& apply, const std::vector<std::string>& aliases = {}) {
    table_.add(key, key, apply);
    for (const std::string& a : aliases) table_.add(a, key, apply);
  }

  void addInSlot(const std::string& key, const std::string& slot, const KeyApply& apply) {
    table_.add(key, slot, apply);
  }

 private:
  KeyTable& table_;
};

JointActuator& actuator(RunState& s, Joint j) { return s.scenario.exoskeleton.actuators[j]; }
ControllerGains& gains(RunState& s, Joint j) { return s.scenario.controller.gains[j]; }

// --- subject ---
void subjectKeys(Builder& b) {
  b.quantity("subject.mass", q(dim::kMass, "a mass", "kg", 1.0, 20.0, 250.0),
             [](RunState& s, double v) { s.scenario.subject.mass_kg = v; });
  b.quantity("subject.height", q(dim::kLength, "a length", "m", 1.0, 1.0, 2.3),
             [](RunState& s, double v) { s.scenario.subject.height_m = v; });
  for (Joint j : kJoints) {
    const std::string key = std::string("subject.") + name(j) + ".rom";
    b.add(key, [j](KeyContext& c) {
      if (auto r = c.read.range(c.value(), kJointAngle)) c.state.range_of_motion[j] = {r->first, r->second};
    });
  }
}

// --- exoskeleton ---
void muscleKeys(Builder& b, const std::string& prefix, const std::vector<Joint>& joints) {
  struct Muscle {
    const char* name;
    bool anterior;
    bool posterior;
  };
  const Muscle muscles[] = {{"anterior", true, false}, {"posterior", false, true}, {"muscles", true, true}};
  for (const Muscle& m : muscles) {
    const std::string base = prefix + m.name;
    auto each = [joints, m](RunState& s, const std::function<void(PamCoefficients&)>& f) {
      for (Joint j : joints) {
        if (m.anterior) f(actuator(s, j).anterior);
        if (m.posterior) f(actuator(s, j).posterior);
      }
    };
    // A named set of Lilly & Quesada's Table I: exoskeleton.hip.anterior = S1
    b.add(base, [each](KeyContext& c) {
      if (auto set_name = c.read.choice(c.value(), pamCoefficientSetNames())) {
        const PamCoefficients set = *pamCoefficientSet(*set_name);
        each(c.state, [&](PamCoefficients& p) { p = set; });
      }
    });
    // Single coefficients, bounded to a few times the published spread.
    using Field = double PamCoefficients::*;
    struct Coefficient {
      const char* name;
      Field field;
      QuantitySpec spec;
    };
    const Coefficient coefficients[] = {
        {"K0", &PamCoefficients::K0_N_per_m, q(kStiffness, "a stiffness", "N/mm", 1.0e3, 0.0, 100.0)},
        {"K1", &PamCoefficients::K1_N_per_m_Pa,
         q(kStiffnessPerPressure, "a stiffness per pressure", "N/mm/kPa", 1.0, 0.0, 1.0)},
        {"B0i", &PamCoefficients::B0i_Ns_per_m, q(kDamping, "a damping", "N*s/mm", 1.0e3, 0.0, 100.0)},
        {"B1i", &PamCoefficients::B1i_Ns_per_m_Pa,
         q(kDampingPerPressure, "a damping per pressure", "N*s/mm/kPa", 1.0, -1.0, 1.0)},
        {"B0d", &PamCoefficients::B0d_Ns_per_m, q(kDamping, "a damping", "N*s/mm", 1.0e3, 0.0, 100.0)},
        {"B1d", &PamCoefficients::B1d_Ns_per_m_Pa,
         q(kDampingPerPressure, "a damping per pressure", "N*s/mm/kPa", 1.0, -1.0, 1.0)},
        {"F0", &PamCoefficients::F0_N, q(dim::kForce, "a force", "N", 1.0, -5000.0, 5000.0)},
        {"F1", &PamCoefficients::F1_N_per_Pa,
         q(kForcePerPressure, "a force per pressure", "N/kPa", 1.0e-3, 0.0, 100.0)},
    };
    for (const Coefficient& k : coefficients) {
      const Field field = k.field;
      b.quantity(base + "." + k.name, k.spec, [each, field](RunState& s, double v) {
        each(s, [&](PamCoefficients& p) { p.*field = v; });
      });
    }
  }
}

void exoskeletonKeys(Builder& b) {
  b.add("exoskeleton.setup", [](KeyContext& c) {
    if (auto v = c.read.choice<Setup>(c.value())) c.state.scenario.exoskeleton.setup = *v;
  });
  struct Link {
    const char* name;
    ExoLink Exoskeleton::*link;
  };
  for (const Link& l : {Link{"thigh_link", &Exoskeleton::thigh_link}, Link{"shank_link", &Exoskeleton::shank_link}}) {
    const std::string base = std::string("exoskeleton.") + l.name;
    const auto link = l.link;
    b.quantity(base + ".mass", q(dim::kMass, "a mass", "kg", 1.0, 0.0, 50.0),
               [link](RunState& s, double v) { (s.scenario.exoskeleton.*link).mass_kg = v; });
    b.quantity(base + ".com_fraction", kFraction,
               [link](RunState& s, double v) { (s.scenario.exoskeleton.*link).com_fraction = v; });
    b.quantity(base + ".gyration_fraction", kFraction,
               [link](RunState& s, double v) { (s.scenario.exoskeleton.*link).gyration_fraction = v; });
  }

  const std::string e = "exoskeleton";
  b.jointQuantity(e, "pulley_radius", q(dim::kLength, "a length", "mm", 1.0e-3, 0.0, 200.0, true),
                  [](RunState& s, Joint j, double v) { actuator(s, j).pulley_radius_m = v; });
  b.jointQuantity(e, "initial_contraction", q(dim::kLength, "a length", "mm", 1.0e-3, 0.0, 300.0),
                  [](RunState& s, Joint j, double v) { actuator(s, j).initial_contraction_m = v; }, {"y0"});
  b.jointQuantity(e, "neutral_angle", q(dim::kAngle, "an angle", "deg", units::kDegToRad, -90.0, 90.0),
                  [](RunState& s, Joint j, double v) { actuator(s, j).neutral_angle_rad = v; });
  b.jointQuantity(e, "nominal_pressure", kPressure,
                  [](RunState& s, Joint j, double v) { actuator(s, j).nominal_pressure_Pa = v; }, {"P0"});
  b.jointQuantity(e, "rest_length", q(dim::kLength, "a length", "mm", 1.0e-3, 10.0, 2000.0),
                  [](RunState& s, Joint j, double v) { actuator(s, j).rest_length_m = v; }, {"L0"});
  b.jointQuantity(e, "passive_damping", q(kRotaryDamping, "a rotary damping", "N*m*s/rad", 1.0, 0.0, 100.0),
                  [](RunState& s, Joint j, double v) { actuator(s, j).passive_damping_Nms_per_rad = v; });
  for (const std::string& variant : kJointPrefixes) {
    const std::vector<Joint> joints = jointsOf(variant);
    b.add(e + "." + variant + "muscles_per_side", [joints](KeyContext& c) {
      if (auto n = c.read.whole(c.value(), 1, 20)) {
        for (Joint j : joints) actuator(c.state, j).muscles_per_side = static_cast<int>(*n);
      }
    });
    muscleKeys(b, e + "." + variant, joints);
  }
  b.jointQuantity(e, "valve.time_constant", q(dim::kTime, "a time", "ms", 1.0e-3, 1.0, 2000.0),
                  [](RunState& s, Joint j, double v) { actuator(s, j).valve.time_constant_s = v; }, {"valve.tau"});
  b.jointQuantity(e, "valve.dead_time", q(dim::kTime, "a time", "ms", 1.0e-3, 0.0, 1000.0),
                  [](RunState& s, Joint j, double v) { actuator(s, j).valve.dead_time_s = v; });
  b.jointQuantity(e, "valve.min_pressure", kPressure,
                  [](RunState& s, Joint j, double v) { actuator(s, j).valve.min_pressure_Pa = v; });
  b.jointQuantity(e, "valve.max_pressure", kPressure,
                  [](RunState& s, Joint j, double v) { actuator(s, j).valve.max_pressure_Pa = v; });
}

// --- gait ---
void gaitKeys(Builder& b) {
  b.add("gait.profile", [](KeyContext& c) {
    if (auto v = c.read.choice(c.value(), builtinGaitProfiles())) {
      c.state.scenario.gait.profile = *v;
      c.state.scenario.gait.profile_file.clear();
    }
  });
  b.addInSlot("gait.file", "gait.profile", [](KeyContext& c) {
    const auto path = pathBesideFile(c, "file name");
    if (!path) return;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path->resolved, ec)) {
      c.read.error(c.value().location,
                   "gait file \"" + path->written + "\" not found (paths are relative to the scenario's folder)");
      return;
    }
    c.state.scenario.gait.profile = path->written;
    c.state.scenario.gait.profile_file = path->resolved.string();
  });
  b.add("gait.hip_column", [](KeyContext& c) {
    if (auto v = c.read.text(c.value())) {
      c.state.scenario.gait.hip_column = *v;
      c.state.columns_set = true;
    }
  });
  b.add("gait.knee_column", [](KeyContext& c) {
    if (auto v = c.read.text(c.value())) {
      c.state.scenario.gait.knee_column = *v;
      c.state.columns_set = true;
    }
  });
  b.quantity("gait.frequency", q(dim::kFrequency, "a frequency", "Hz", 1.0, 0.05, 2.0),
             [](RunState& s, double v) { s.scenario.gait.frequency_Hz = v; });
  b.add("gait.cycles", [](KeyContext& c) {
    if (auto v = c.read.quantity(c.value(), q(dim::kNone, "a number of cycles", "", 1.0, 0.0, 10000.0, true))) {
      c.state.scenario.gait.cycles = *v;
    }
  }, {"simulation.cycles"});
  // `LOW .. HIGH` rescales the profile onto that range; `recorded` keeps the
  // profile's own extremes. Unset: recorded for a gait.file, the paper's range
  // for a built-in profile (engine/model/gait.h GaitRangeSource).
  for (Joint j : kJoints) {
    b.add(std::string("gait.") + name(j) + ".range", [j](KeyContext& c) {
      GaitSpec& gait = c.state.scenario.gait;
      if (c.value().kind == ValueKind::Word) {
        if (c.value().text == "recorded") {
          gait.range_source[j] = GaitRangeSource::Recorded;
        } else {
          c.read.error(c.value().location, "expected a range (e.g. '-10 deg .. 20 deg') or 'recorded' for '" +
                                               c.read.key() + "', got " + describe(c.value()));
        }
        return;
      }
      if (auto r = c.read.range(c.value(), kJointAngle)) {
        gait.range[j] = {r->first, r->second};
        gait.range_source[j] = GaitRangeSource::Given;
      }
    });
  }
}

// --- load ---
// A force of the load: a quantity or `rated` (SPEC section 6, from the subject).
std::optional<double> loadForce(KeyContext& c, const Value& v, bool& rated) {
  if (v.kind == ValueKind::Word && v.text == "rated") {
    rated = true;
    return 0.0;
  }
  rated = false;
  return c.read.quantity(v, kForce);
}

void setConstant(KeyContext& c, const Value& v) {
  bool rated = false;
  if (auto f = loadForce(c, v, rated)) {
    LoadProfile& load = c.state.scenario.load;
    load.kind = LoadKind::Constant;
    load.constant_N = *f;
    c.state.constant_rated = rated;
  }
}

void setRamp(KeyContext& c, const Value& v) {
  if (v.kind != ValueKind::Ramp) {
    c.read.error(v.location, "expected a ramp 'FROM -> TO over DURATION' for '" + c.read.key() + "', e.g. 0 N -> "
                             "75.44 N over 15 s; got " + describe(v));
    return;
  }
  bool from_rated = false;
  bool to_rated = false;
  const auto from = loadForce(c, v.items[0], from_rated);
  const auto to = loadForce(c, v.items[1], to_rated);
  const auto over = c.read.quantity(v.items[2], q(dim::kTime, "a duration", "s", 1.0, 0.0, 36000.0, true));
  if (!from || !to || !over) return;
  LoadProfile& load = c.state.scenario.load;
  load.kind = LoadKind::Ramp;
  load.ramp_from_N = *from;
  load.ramp_to_N = *to;
  load.ramp_duration_s = *over;
  c.state.ramp_from_rated = from_rated;
  c.state.ramp_to_rated = to_rated;
}

void setSteps(KeyContext& c, const Value& v) {
  if (v.kind != ValueKind::List || v.items.empty()) {
    c.read.error(v.location, "expected a list of steps 'FORCE at TIME' for '" + c.read.key() +
                                 "', e.g. [10 N at 0 s, 20 N at 30 s]; got " + describe(v));
    return;
  }
  std::vector<LoadStep> steps;
  std::vector<bool> rated_flags;
  bool ok = true;
  for (const Value& item : v.items) {
    if (item.kind != ValueKind::Step) {
      c.read.error(item.location, "expected a step 'FORCE at TIME', e.g. 20 N at 30 s; got " + describe(item));
      ok = false;
      continue;
    }
    bool rated = false;
    const auto force = loadForce(c, item.items[0], rated);
    const auto time = c.read.quantity(item.items[1], kLoadTime);
    if (!force || !time) {
      ok = false;
      continue;
    }
    if (!steps.empty() && *time <= steps.back().start_time_s) {
      c.read.error(item.items[1].location, "steps must be in time order: " + item.items[1].source +
                                               " is not after the step before it");
      ok = false;
      continue;
    }
    steps.push_back({*time, *force});
    rated_flags.push_back(rated);
  }
  if (!ok) return;
  LoadProfile& load = c.state.scenario.load;
  load.kind = LoadKind::Steps;
  load.steps = steps;
  c.state.step_rated = rated_flags;
}

void loadKeys(Builder& b) {
  const std::string slot = "load.profile";
  // load = none | FORCE | FROM -> TO over T | [steps]; the kind's own key
  // (load.constant, load.ramp, load.steps) takes its form alone.
  b.addInSlot("load", slot, [](KeyContext& c) {
    const Value& v = c.value();
    if (v.kind == ValueKind::Word && parseEnum<LoadKind>(v.text) == LoadKind::None) {
      c.state.scenario.load.kind = LoadKind::None;
    } else if (v.kind == ValueKind::Ramp) {
      setRamp(c, v);
    } else if (v.kind == ValueKind::List) {
      setSteps(c, v);
    } else if (v.kind == ValueKind::Number || (v.kind == ValueKind::Word && v.text == "rated")) {
      setConstant(c, v);
    } else {
      c.read.error(v.location, std::string("expected ") + name(LoadKind::None) + ", a force, a ramp (0 N -> 75 N "
                               "over 15 s) or a list of steps for 'load', got " + describe(v));
    }
  });
  const std::string load = "load.";
  b.addInSlot(load + name(LoadKind::Constant), slot, [](KeyContext& c) { setConstant(c, c.value()); });
  b.addInSlot(load + name(LoadKind::Ramp), slot, [](KeyContext& c) { setRamp(c, c.value()); });
  b.addInSlot(load + name(LoadKind::Steps), slot, [](KeyContext& c) { setSteps(c, c.value()); });
  b.add("load.at", [](KeyContext& c) {
    const Value& v = c.value();
    if (v.kind == ValueKind::Word) {
      if (v.text == "shank.ankle") {
        c.state.scenario.load.distance_from_knee_m = -1.0;
      } else {
        c.read.error(v.location, "'" + v.text + "' is not a place on the shank: write shank.ankle or a distance "
                                 "from the knee, e.g. 30 cm");
      }
      return;
    }
    if (auto d = c.read.quantity(v, q(dim::kLength, "a distance from the knee", "cm", 1.0e-2, 0.0, 100.0))) {
      c.state.scenario.load.distance_from_knee_m = *d;
    }
  });
}

// --- controller ---
// SPEC section 9: the sliding-mode gains act on angles in rad and are written
// as plain numbers in those SI units; the PID gains carry units.
struct GainKey {
  GainField field;
  QuantitySpec spec;
};
const std::vector<GainKey>& gainKeys() {
  static const std::vector<GainKey> keys = {
      {{"c1", &ControllerGains::c1}, q(dim::kNone, "a plain number", "", 1.0, 0.0, 2.0, true)},
      {{"c2", &ControllerGains::c2}, q(dim::kNone, "a plain number", "", 1.0, 0.0, 2.0, true)},
      {{"rho", &ControllerGains::rho}, kPlainGain},
      {{"alpha", &ControllerGains::alpha}, kPlainGain},
      {{"beta", &ControllerGains::beta}, kPlainGain},
      {{"gamma", &ControllerGains::gamma}, kPlainGain},
      {{"k_s", &ControllerGains::k_s}, kPlainGain},
      {{"phi", &ControllerGains::phi}, kPlainGain},
      {{"input_gain_scale", &ControllerGains::input_gain_scale}, q(dim::kNone, "a plain number", "", 1.0, 0.01, 100.0)},
      {{"zeta_cutoff", &ControllerGains::zeta_cutoff_Hz}, q(dim::kFrequency, "a frequency", "Hz", 1.0, 0.0, 1000.0)},
      {{"kp", &ControllerGains::kp_Pa_per_rad}, q(kPressurePerAngle, "a pressure per angle", "kPa/rad", 1.0e3, 0.0, 1.0e6)},
      {{"ki", &ControllerGains::ki_Pa_per_rad_s},
       q(kPressurePerAngleTime, "a pressure per angle and time", "kPa/rad/s", 1.0e3, 0.0, 1.0e6)},
      {{"kd", &ControllerGains::kd_Pa_s_per_rad},
       q(kPressureTimePerAngle, "a pressure time per angle", "kPa*s/rad", 1.0e3, 0.0, 1.0e6)},
  };
  return keys;
}
QuantitySpec gainSpec(std::size_t i) { return gainKeys()[i].spec; }


void controllerKeys(Builder& b) {
  KeyApply kind = [](KeyContext& c) {
    if (auto v = c.read.choice<ControllerKind>(c.value())) c.state.scenario.controller.kind = *v;
  };
  b.addInSlot("controller", "controller.kind", kind);
  b.addInSlot("controller.kind", "controller.kind", kind);
  b.add("controller.zeta", [](KeyContext& c) {
    if (auto v = c.read.choice<ZetaEstimator>(c.value())) c.state.scenario.controller.zeta = *v;
  });
  b.add("controller.passive_model", [](KeyContext& c) {
    if (auto v = c.read.choice(c.value(), {"riener1999", "none"})) {
      ControllerConfig& config = c.state.scenario.controller;
      config.passive_model_given = true;
      config.passive_model = *v == "riener1999" ? PassiveMomentModel::Riener1999 : PassiveMomentModel::None;
    }
  });
  // controller.valve_compensation, controller.hip.valve_compensation, controller.knee.valve_compensation.
  for (const std::string& variant : kJointPrefixes) {
    const std::vector<Joint> joints = jointsOf(variant);
    b.add("controller." + variant + "valve_compensation", [joints](KeyContext& c) {
      if (auto v = c.read.choice<ValveCompensation>(c.value())) {
        for (Joint j : joints) c.state.scenario.controller.valve_compensation[j] = *v;
      }
    });
  }
  for (std::size_t i = 0; i < controllerGainFields().size(); ++i) {
    const auto field = controllerGainFields()[i].field;
    const unsigned bit = 1u << i;
    b.jointQuantity("controller", controllerGainFields()[i].name, gainSpec(i), [field, bit](RunState& s, Joint j, double v) {
      gains(s, j).*field = v;
      s.gains_set[j] |= bit;
    });
  }
}

// --- sensor, simulation, reference, output ---
void sensorKeys(Builder& b) {
  const QuantitySpec small_angle = q(dim::kAngle, "an angle", "deg", units::kDegToRad, 0.0, 10.0);
  b.quantity("sensor.noise", small_angle, [](RunState& s, double v) { s.scenario.sensor.noise_std_rad = v; });
  b.quantity("sensor.quantisation", small_angle,
             [](RunState& s, double v) { s.scenario.sensor.quantisation_rad = v; }, {"sensor.resolution"});
  b.quantity("sensor.filter_cutoff", q(dim::kFrequency, "a frequency", "Hz", 1.0, 0.0, 10000.0),
             [](RunState& s, double v) { s.scenario.sensor.filter_cutoff_Hz = v; });
  b.add("sensor.seed", [](KeyContext& c) {
    if (auto v = c.read.whole(c.value(), 0, 4294967295LL)) c.state.scenario.sensor.noise_seed = static_cast<std::uint64_t>(*v);
  });
}

void simulationKeys(Builder& b) {
  b.quantity("simulation.sample_time", q(dim::kTime, "a time", "ms", 1.0e-3, 0.1, 100.0),
             [](RunState& s, double v) { s.scenario.simulation.sample_time_s = v; }, {"simulation.Ts"});
  b.quantity("simulation.duration", q(dim::kTime, "a time", "s", 1.0, 0.0, 36000.0, true),
             [](RunState& s, double v) { s.scenario.simulation.duration_s = v; });
  b.add("simulation.fixed_steps_per_sample", [](KeyContext& c) {
    if (auto v = c.read.whole(c.value(), 0, 10000)) {
      c.state.scenario.simulation.fixed_steps_per_sample = static_cast<int>(*v);
    }
  });
  b.quantity("simulation.accuracy", q(dim::kNone, "a plain number", "", 1.0, 1.0e-12, 0.1),
             [](RunState& s, double v) { s.scenario.simulation.accuracy = v; });
  b.add("simulation.integrator", [](KeyContext& c) {
    if (auto v = c.read.choice<IntegratorKind>(c.value())) c.state.scenario.simulation.integrator = *v;
  });
  b.add("simulation.engine", [](KeyContext& c) {
    if (auto v = c.read.choice<PlantEngine>(c.value())) c.state.scenario.simulation.engine = *v;
  });
  b.add("simulation.metrics_window", [](KeyContext& c) {
    if (auto r = c.read.range(c.value(), kLoadTime)) {
      c.state.scenario.simulation.metrics_start_s = r->first;
      c.state.scenario.simulation.metrics_end_s = r->second;
    }
  });
  b.quantity("simulation.divergence_limit", q(dim::kAngle, "an angle", "deg", units::kDegToRad, 1.0, 720.0),
             [](RunState& s, double v) { s.scenario.simulation.divergence_limit_rad = v; });
}

void referenceKeys(Builder& b) {
  b.add("reference.source", [](KeyContext& c) {
    if (auto v = c.read.choice<ReferenceSource>(c.value())) c.state.scenario.reference.source = *v;
  });
  b.add("reference.harmonics", [](KeyContext& c) {
    if (auto v = c.read.whole(c.value(), 1, 50)) c.state.scenario.reference.harmonics = static_cast<int>(*v);
  });
  b.add("reference.collocation_points", [](KeyContext& c) {
    if (auto v = c.read.whole(c.value(), 10, 20000)) {
      c.state.scenario.reference.collocation_points = static_cast<int>(*v);
    }
  });
  b.quantity("reference.smoothness", q(dim::kNone, "a plain number", "", 1.0, 0.0, 1.0e6),
             [](RunState& s, double v) { s.scenario.reference.smoothness_weight = v; });
  b.jointQuantity("reference", "max_velocity",
                  q(kAngularVelocity, "an angular velocity", "deg/s", units::kDegToRad, 0.0, 10000.0, true),
                  [](RunState& s, Joint j, double v) { s.scenario.reference.max_velocity_rad_s[j] = v; });
  b.jointQuantity("reference", "max_acceleration",
                  q(kAngularAcceleration, "an angular acceleration", "deg/s^2", units::kDegToRad, 0.0, 1.0e6, true),
                  [](RunState& s, Joint j, double v) { s.scenario.reference.max_acceleration_rad_s2[j] = v; });
  b.quantity("reference.torque_fraction_limit", q(dim::kNone, "a fraction", "", 1.0, 0.0, 1.0, true),
             [](RunState& s, double v) { s.scenario.reference.torque_fraction_limit = v; });
  b.add("reference.feasibility", [](KeyContext& c) {
    if (auto v = c.read.choice<FeasibilityMode>(c.value())) c.state.scenario.reference.feasibility = *v;
  });
}

void outputKeys(Builder& b) {
  // Relative to the folder of the file it is written in (the current folder
  // for --set), as gait.file; `rehabsim run` writes there unless -o is given.
  b.add("output.directory", [](KeyContext& c) {
    if (const auto path = pathBesideFile(c, "folder name")) c.state.scenario.output.directory = path->resolved.string();
  });
  struct Flag {
    const char* name;
    bool OutputSettings::*field;
  };
  const Flag flags[] = {{"timeseries", &OutputSettings::timeseries}, {"metrics", &OutputSettings::metrics},
                        {"reference", &OutputSettings::reference},   {"motion", &OutputSettings::motion},
                        {"plots", &OutputSettings::plots},           {"report", &OutputSettings::report},
                        {"frames", &OutputSettings::frames}};
  for (const Flag& f : flags) {
    const auto field = f.field;
    b.add(std::string("output.") + f.name, [field](KeyContext& c) {
      if (auto v = c.read.flag(c.value())) c.state.scenario.output.*field = *v;
    });
  }
  b.add("output.frame_width", [](KeyContext& c) {
    if (auto v = c.read.whole(c.value(), kMinFrameSize_px, kMaxFrameSize_px)) {
      c.state.scenario.output.frame_width_px = static_cast<int>(*v);
    }
  });
  b.add("output.frame_height", [](KeyContext& c) {
    if (auto v = c.read.whole(c.value(), kMinFrameSize_px, kMaxFrameSize_px)) {
      c.state.scenario.output.frame_height_px = static_cast<int>(*v);
    }
  });
  b.quantity("output.frame_rate", q(dim::kFrequency, "a frequency", "Hz", 1.0, kMinFrameRate_Hz, kMaxFrameRate_Hz),
             [](RunState& s, double v) { s.scenario.output.frame_rate_Hz = v; });
}

// design.model = nominal | true_plant: which plant the reference fit and
// the controllers' models are built from (engine/model/scenario.h
// DesignModel). nominal: the subject and muscles of the scenario's common
// part (what is set outside sweeps, sessions and sample blocks, plus --set);
// true_plant: each run's own (the designer knows the patient and device).
void designKeys(Builder& b) {
  b.add("design.model", [](KeyContext& c) {
    if (auto v = c.read.choice(c.value(), {"nominal", "true_plant"})) c.state.design_knows_true_plant = *v == "true_plant";
  });
}

// --- patient (issue 9; engine/model/patient.h, sources in dsl/KEYS.md) ---
constexpr Dimension kRotaryStiffness{2, 1, -2, -1};  // N m/rad

// patient.spasticity[.hip|.knee] = "MAS 1+" | "1+" | 2: a Modified Ashworth
// grade (0, 1, 1+, 2, 3, 4) -> preset reflex gains and thresholds.
void setMasGrade(KeyContext& c, const std::vector<Joint>& joints) {
  const Value& v = c.value();
  std::string grade;
  if (v.kind == ValueKind::Number && v.unit.empty() && v.number == std::floor(v.number)) {
    grade = std::to_string(static_cast<long long>(v.number));
  } else if (v.kind == ValueKind::String) {
    grade = v.text;
    if (grade.rfind("MAS", 0) == 0) grade = grade.substr(3);
    const std::size_t first = grade.find_first_not_of(' ');
    grade = first == std::string::npos ? "" : grade.substr(first);
  } else {
    c.read.error(v.location, "expected a Modified Ashworth grade for '" + c.read.key() +
                                 "': 0, 1, \"1+\", 2, 3 or 4 (or \"MAS 1+\"); got " + describe(v));
    return;
  }
  JointSpasticity preset;
  if (!masPreset(grade, preset)) {
    c.read.error(v.location, "'" + grade + "' is not a Modified Ashworth grade: use 0, 1, \"1+\", 2, 3 or 4");
    return;
  }
  for (Joint j : joints) c.state.scenario.patient.spasticity[j] = preset;
}

void patientKeys(Builder& b) {
  b.add("patient.passive", [](KeyContext& c) {
    if (auto v = c.read.choice(c.value(), {"riener1999", "none"})) {
      PatientSettings& p = c.state.scenario.patient;
      p.passive_given = true;
      p.passive = *v == "riener1999" ? PassiveMomentModel::Riener1999 : PassiveMomentModel::None;
    }
  });
  b.quantity("patient.effort", q(dim::kNone, "an effort from -1 (resisting) to 1 (fully active)", "", 1.0, -1.0, 1.0),
             [](RunState& s, double v) { s.scenario.patient.effort = v; });
  using Group = StretchReflexSettings JointSpasticity::*;
  struct GroupVariant {
    const char* prefix;
    std::vector<Group> groups;
  };
  const GroupVariant groups[] = {{"", {&JointSpasticity::flexors, &JointSpasticity::extensors}},
                                 {"flexors.", {&JointSpasticity::flexors}},
                                 {"extensors.", {&JointSpasticity::extensors}}};
  using Field = double StretchReflexSettings::*;
  struct ReflexField {
    const char* name;
    Field field;
    QuantitySpec spec;
  };
  const ReflexField fields[] = {
      {"gain", &StretchReflexSettings::gain_Nm_s_per_rad,
       q(kRotaryDamping, "a reflex gain", "N*m*s/rad", 1.0, 0.0, 1000.0)},
      {"threshold", &StretchReflexSettings::threshold_rad_s,
       q(kAngularVelocity, "a stretch velocity", "deg/s", units::kDegToRad, 0.0, 2000.0)},
      {"delay", &StretchReflexSettings::delay_s, q(dim::kTime, "a time", "ms", 1.0e-3, 0.0, 500.0)},
      {"activation_time_constant", &StretchReflexSettings::activation_time_constant_s,
       q(dim::kTime, "a time", "ms", 1.0e-3, 1.0, 1000.0)},
  };
  for (const std::string& variant : kJointPrefixes) {
    const std::vector<Joint> joints = jointsOf(variant);
    const std::string base = "patient.spasticity" + (variant.empty() ? std::string() : "." + variant.substr(0, variant.size() - 1));
    b.add(base, [joints](KeyContext& c) { setMasGrade(c, joints); });
    for (const GroupVariant& g : groups) {
      for (const ReflexField& f : fields) {
        const std::vector<Group> members = g.groups;
        const Field field = f.field;
        b.quantity(base + "." + g.prefix + f.name, f.spec, [joints, members, field](RunState& s, double v) {
          for (Joint j : joints) {
            for (Group m : members) (s.scenario.patient.spasticity[j].*m).*field = v;
          }
        });
      }
    }
  }
  for (Joint j : kJoints) {
    const std::string base = std::string("patient.contracture.") + name(j);
    b.quantity(base, kJointAngle, [j](RunState& s, double v) {
      s.scenario.patient.contracture[j].present = true;
      s.scenario.patient.contracture[j].limit_rad = v;
    });
    b.quantity(base + ".stiffness", q(kRotaryStiffness, "a rotary stiffness", "N*m/rad", 1.0, 1.0, 1.0e5),
               [j](RunState& s, double v) { s.scenario.patient.contracture[j].stiffness_Nm_per_rad = v; });
  }
  // Cuffs (engine/model/exoskeleton.h Cuffs): positions as fractions of the
  // driven segment from its joint, and the comfort threshold of the warning.
  b.quantity("exoskeleton.cuff.thigh_position", q(dim::kNone, "a fraction", "", 1.0, 0.0, 1.0, true),
             [](RunState& s, double v) { s.scenario.exoskeleton.cuffs.thigh_fraction = v; });
  b.quantity("exoskeleton.cuff.shank_position", q(dim::kNone, "a fraction", "", 1.0, 0.0, 1.0, true),
             [](RunState& s, double v) { s.scenario.exoskeleton.cuffs.shank_fraction = v; });
  b.quantity("exoskeleton.cuff.comfort_force", q(dim::kForce, "a force", "N", 1.0, 0.0, 5000.0, true),
             [](RunState& s, double v) { s.scenario.exoskeleton.cuffs.comfort_force_N = v; });
}


// --- the rig and the realism of the true plant (issue 11) ---
// One block: `exoskeleton = paper_rig`, `rig.plane`, `plant.realism` and the
// single realism effects (engine/model/realism.h, sources in
// engine/model/realism.cpp and dsl/KEYS.md). Keys apply in file order: a
// preset written first, single keys after it to change its values.
constexpr Dimension kTorque{2, 1, -2, 0};  // N m
constexpr Dimension kSpeed{1, 0, -1, 0};   // m/s

void realismKeys(Builder& b) {
  b.add("exoskeleton", [](KeyContext& c) {
    if (auto v = c.read.choice(c.value(), {"default", "paper_rig"})) {
      Exoskeleton& exo = c.state.scenario.exoskeleton;
      const Setup setup = exo.setup;
      const RigPlane plane = exo.plane;
      exo = *v == "paper_rig" ? paperRigExoskeleton(plane) : defaultExoskeleton();
      exo.setup = setup;
      exo.plane = plane;
      // The rig as built comes with its realism.
      if (*v == "paper_rig") applyRealismPreset("lab", c.state.scenario.realism, c.state.scenario.sensor);
    }
  });
  b.add("rig.plane", [](KeyContext& c) {
    if (auto v = c.read.choice<RigPlane>(c.value())) c.state.scenario.exoskeleton.plane = *v;
  });
  b.add("plant.realism", [](KeyContext& c) {
    if (auto v = c.read.choice(c.value(), {"ideal", "lab"})) {
      applyRealismPreset(*v, c.state.scenario.realism, c.state.scenario.sensor);
    }
  });
  auto realism = [](RunState& s) -> PlantRealism& { return s.scenario.realism; };
  const std::string p = "plant";
  b.jointQuantity(p, "muscle_force_scale", q(dim::kNone, "a plain number", "", 1.0, 0.05, 20.0),
                  [realism](RunState& s, Joint j, double v) { realism(s).muscle_force_scale[j] = v; });
  // Joint friction.
  b.jointQuantity(p, "friction.coulomb", q(kTorque, "a torque", "N*m", 1.0, 0.0, 100.0),
                  [realism](RunState& s, Joint j, double v) { realism(s).friction[j].coulomb_Nm = v; });
  b.jointQuantity(p, "friction.viscous", q(kRotaryDamping, "a rotary damping", "N*m*s/rad", 1.0, 0.0, 100.0),
                  [realism](RunState& s, Joint j, double v) { realism(s).friction[j].viscous_Nms_per_rad = v; });
  b.jointQuantity(p, "friction.smoothing",
                  q(kAngularVelocity, "an angular velocity", "deg/s", units::kDegToRad, 0.0, 1000.0, true),
                  [realism](RunState& s, Joint j, double v) { realism(s).friction[j].smoothing_rad_s = v; });
  // Braid friction of the muscles.
  b.jointQuantity(p, "braid_friction.force", q(dim::kForce, "a force", "N", 1.0, 0.0, 1000.0),
                  [realism](RunState& s, Joint j, double v) { realism(s).braid[j].force_N = v; });
  b.jointQuantity(p, "braid_friction.force_per_pressure",
                  q(kForcePerPressure, "a force per pressure", "N/kPa", 1.0e-3, 0.0, 10.0),
                  [realism](RunState& s, Joint j, double v) { realism(s).braid[j].force_per_pressure_N_per_Pa = v; });
  b.jointQuantity(p, "braid_friction.smoothing", q(kSpeed, "a speed", "mm/s", 1.0e-3, 0.0, 1000.0, true),
                  [realism](RunState& s, Joint j, double v) { realism(s).braid[j].smoothing_m_s = v; });
  // The valve as a pressure regulator.
  const QuantitySpec small_pressure = q(dim::kPressure, "a pressure", "kPa", units::kKpaToPa, 0.0, 200.0);
  const QuantitySpec valve_time = q(dim::kTime, "a time", "ms", 1.0e-3, 0.0, 2000.0);
  b.jointQuantity(p, "valve.resolution", small_pressure,
                  [realism](RunState& s, Joint j, double v) { realism(s).valve[j].resolution_Pa = v; });
  b.jointQuantity(p, "valve.dead_time", valve_time,
                  [realism](RunState& s, Joint j, double v) { realism(s).valve[j].dead_time_s = v; });
  b.jointQuantity(p, "valve.fill_time_constant", valve_time,
                  [realism](RunState& s, Joint j, double v) { realism(s).valve[j].fill_time_constant_s = v; });
  b.jointQuantity(p, "valve.exhaust_time_constant", valve_time,
                  [realism](RunState& s, Joint j, double v) { realism(s).valve[j].exhaust_time_constant_s = v; });
  b.jointQuantity(p, "valve.hysteresis", small_pressure,
                  [realism](RunState& s, Joint j, double v) { realism(s).valve[j].hysteresis_Pa = v; });
  b.jointQuantity(p, "valve.sensitivity", small_pressure,
                  [realism](RunState& s, Joint j, double v) { realism(s).valve[j].sensitivity_Pa = v; });
  b.jointQuantity(p, "valve.command_offset", small_pressure,
                  [realism](RunState& s, Joint j, double v) { realism(s).valve[j].command_offset_Pa = v; });
  b.add("plant.valve.offset_seed", [](KeyContext& c) {
    if (auto v = c.read.whole(c.value(), 0, 4294967295LL)) c.state.scenario.realism.offset_seed = static_cast<std::uint64_t>(*v);
  });
  // Supply.
  b.quantity("plant.supply_pressure", q(dim::kPressure, "a pressure", "kPa", units::kKpaToPa, 0.0, 2000.0),
             [](RunState& s, double v) { s.scenario.realism.supply_pressure_Pa = v; });
  b.quantity("plant.supply_margin", q(dim::kPressure, "a pressure", "kPa", units::kKpaToPa, 0.0, 500.0),
             [](RunState& s, double v) { s.scenario.realism.supply_margin_Pa = v; });
  // The potentiometer's linearity error (read by the sensor only).
  b.quantity("sensor.linearity", q(dim::kNone, "a fraction", "", 1.0, 0.0, 0.1),
             [](RunState& s, double v) { s.scenario.sensor.linearity_fraction = v; });
  b.quantity("sensor.span", q(dim::kAngle, "an angle", "deg", units::kDegToRad, 0.0, 3600.0, true),
             [](RunState& s, double v) { s.scenario.sensor.span_rad = v; });
}
// --- the measured run `rehabsim calibrate` reads (issue 11) ---
// Column names as for a gait file's (gait.hip_column): as in the file, a
// leading '-' negates; engine/model/measured_run_settings.h says the units
// and the defaults (timeseries.csv's). The noise sigmas weight the channels
// of the calibration residual (engine/calibration/calibrator.h).
void measuredKeys(Builder& b) {
  auto text = [&b](const std::string& key, std::function<void(RunState&, const std::string&)> set) {
    b.add(key, [set](KeyContext& c) {
      if (auto v = c.read.text(c.value())) {
        if (v->empty() || *v == "-") {
          c.read.error(c.value().location, "'" + c.assignment.key + "' needs a column name");
          return;
        }
        set(c.state, *v);
      }
    });
  };
  text("measured.time_column", [](RunState& s, const std::string& v) { s.scenario.measured.columns.time = v; });
  // Each joint's columns; an optional channel written in the scenario sets
  // its flag (a missing one is then an error).
  using Column = PerJoint<std::string> MeasuredColumns::*;
  using Flag = bool MeasuredColumns::*;
  struct JointColumn {
    const char* key;
    Column column;
    Flag written;  // nullptr: a column every measured file has
  };
  const JointColumn joint_columns[] = {
      {"angle_column", &MeasuredColumns::angle, nullptr},
      {"command_column", &MeasuredColumns::command, nullptr},
      {"anterior_pressure_column", &MeasuredColumns::anterior_pressure, &MeasuredColumns::pressures_set},
      {"posterior_pressure_column", &MeasuredColumns::posterior_pressure, &MeasuredColumns::pressures_set},
      {"anterior_force_column", &MeasuredColumns::anterior_force, &MeasuredColumns::forces_set},
      {"posterior_force_column", &MeasuredColumns::posterior_force, &MeasuredColumns::forces_set},
  };
  for (Joint j : kJoints) {
    for (const JointColumn& c : joint_columns) {
      const Column column = c.column;
      const Flag written = c.written;
      text(std::string("measured.") + name(j) + "." + c.key, [j, column, written](RunState& s, const std::string& v) {
        MeasuredColumns& columns = s.scenario.measured.columns;
        (columns.*column)[j] = v;
        if (written) columns.*written = true;
      });
    }
  }
  b.add("measured.pressures", [](KeyContext& c) {
    if (auto v = c.read.flag(c.value())) c.state.scenario.measured.columns.use_pressures = *v;
  });
  b.add("measured.forces", [](KeyContext& c) {
    if (auto v = c.read.flag(c.value())) c.state.scenario.measured.columns.use_forces = *v;
  });
  b.quantity("measured.angle_noise", q(dim::kAngle, "an angle", "deg", units::kDegToRad, 0.0, 10.0, true),
             [](RunState& s, double v) { s.scenario.measured.noise.angle_rad = v; });
  b.quantity("measured.pressure_noise", q(dim::kPressure, "a pressure", "kPa", units::kKpaToPa, 0.0, 100.0, true),
             [](RunState& s, double v) { s.scenario.measured.noise.pressure_Pa = v; });
  b.quantity("measured.force_noise", q(dim::kForce, "a force", "N", 1.0, 0.0, 1000.0, true),
             [](RunState& s, double v) { s.scenario.measured.noise.force_N = v; });
}

// --- safety supervisor and scripted faults (issue 10; engine/model/safety.h,
// sources and reasons in dsl/KEYS.md) ---
// `fault { }` may be written several times: each block is one FaultSpec
// (Assignment::instance); a key of no block (a sweep, --set, a top-level
// `fault.kind = ...`) sets the first fault, which it creates if there is none.
FaultSpec& faultOf(KeyContext& c) {
  RunState& s = c.state;
  const int instance = c.assignment.instance < 0 ? -1 : c.assignment.instance;
  auto it = s.fault_index.find(instance);
  if (it == s.fault_index.end() && instance < 0 && !s.scenario.faults.empty()) {
    it = s.fault_index.emplace(-1, 0).first;  // the first fault already written
  }
  if (it == s.fault_index.end()) {
    it = s.fault_index.emplace(instance, s.scenario.faults.size()).first;
    s.scenario.faults.emplace_back();
    s.fault_written.push_back({c.assignment.location, false, {}});
  }
  return s.scenario.faults[it->second];
}
FaultWritten& faultWrittenOf(KeyContext& c) {
  faultOf(c);
  const int instance = c.assignment.instance < 0 ? -1 : c.assignment.instance;
  return c.state.fault_written[c.state.fault_index.at(instance)];
}

void faultKeys(Builder& b) {
  b.add("fault.kind", [](KeyContext& c) {
    if (auto v = c.read.choice<FaultKind>(c.value())) faultOf(c).kind = *v;
  });
  b.add("fault.joint", [](KeyContext& c) {
    if (auto v = c.read.choice(c.value(), {"hip", "knee"})) faultOf(c).joint = *v == "hip" ? Joint::Hip : Joint::Knee;
  });
  b.add("fault.muscle", [](KeyContext& c) {
    if (auto v = c.read.choice<MuscleSide>(c.value())) faultOf(c).muscle = *v;
  });
  b.add("fault.stuck_at", [](KeyContext& c) {
    if (auto v = c.read.choice<StuckAt>(c.value())) faultOf(c).stuck_at = *v;
  });
  b.add("fault.at", [](KeyContext& c) {
    if (auto v = c.read.quantity(c.value(), kLoadTime)) {
      faultOf(c).at_s = *v;
      FaultWritten& w = faultWrittenOf(c);
      w.at_set = true;
      w.at = c.value().location;
    }
  });
  b.add("fault.duration", [](KeyContext& c) {
    if (auto v = c.read.quantity(c.value(), kLoadTime)) faultOf(c).duration_s = *v;
  });
  b.add("fault.offset", [](KeyContext& c) {
    if (auto v = c.read.quantity(c.value(), q(dim::kAngle, "an angle", "deg", units::kDegToRad, -90.0, 90.0))) {
      faultOf(c).offset_rad = *v;
    }
  });
  b.add("fault.noise", [](KeyContext& c) {
    if (auto v = c.read.quantity(c.value(), q(dim::kAngle, "an angle", "deg", units::kDegToRad, 0.0, 45.0))) {
      faultOf(c).noise_rad = *v;
    }
  });
  b.add("fault.pressure", [](KeyContext& c) {
    if (auto v = c.read.quantity(c.value(), kPressure)) faultOf(c).pressure_Pa = *v;
  });
  b.add("fault.time_constant", [](KeyContext& c) {
    if (auto v = c.read.quantity(c.value(), q(dim::kTime, "a time", "ms", 1.0e-3, 1.0, 60000.0))) {
      faultOf(c).time_constant_s = *v;
    }
  });
  b.add("fault.samples", [](KeyContext& c) {
    if (auto v = c.read.whole(c.value(), 1, 100000)) faultOf(c).samples = static_cast<int>(*v);
  });
  b.add("fault.force", [](KeyContext& c) {
    if (auto v = c.read.quantity(c.value(), q(dim::kForce, "a force", "N", 1.0, -2000.0, 2000.0))) {
      faultOf(c).force_N = *v;
    }
  });

  b.add("safety.supervisor", [](KeyContext& c) {
    if (auto v = c.read.flag(c.value())) c.state.scenario.safety.supervisor = *v;
  });
  b.add("safety.stop", [](KeyContext& c) {
    if (auto v = c.read.choice<StopKind>(c.value())) c.state.scenario.safety.stop = *v;
  });
  b.add("safety.torque_tare", [](KeyContext& c) {
    if (auto v = c.read.choice<TorqueTare>(c.value())) c.state.scenario.safety.torque_tare = *v;
  });
  b.add("safety.muscle_uncertainty", [](KeyContext& c) {
    if (auto v = c.read.choice<MuscleUncertainty>(c.value())) c.state.scenario.safety.muscle_uncertainty = *v;
  });
  const QuantitySpec angle = q(dim::kAngle, "an angle", "deg", units::kDegToRad, 0.0, 90.0);
  const QuantitySpec speed = q(kAngularVelocity, "an angular velocity", "deg/s", units::kDegToRad, 0.0, 100000.0, true);
  const QuantitySpec time = q(dim::kTime, "a time", "ms", 1.0e-3, 0.0, 10000.0);
  for (Joint j : kJoints) {
    const std::string joint = std::string("safety.") + name(j);
    b.add(joint + ".limit", [j](KeyContext& c) {
      if (auto r = c.read.range(c.value(), kJointAngle)) {
        c.state.scenario.safety.limit[j] = {r->first, r->second};
        c.state.scenario.safety.limit_given[j] = true;
      }
    });
    b.quantity(joint + ".pose", kJointAngle, [j](RunState& s, double v) {
      s.scenario.safety.pose_rad[j] = v;
      s.scenario.safety.pose_given[j] = true;
    });
  }
  using Field = double SafetySettings::*;
  struct SafetyQuantity {
    const char* key;
    Field field;
    QuantitySpec spec;
  };
  const SafetyQuantity quantities[] = {
      {"range_margin", &SafetySettings::range_margin_rad, angle},
      {"max_speed", &SafetySettings::max_speed_rad_s, speed},
      {"max_torque", &SafetySettings::max_torque_Nm, q(kTorque, "a torque", "N*m", 1.0, 0.0, 10000.0)},
      {"max_cuff_force", &SafetySettings::max_cuff_force_N, q(dim::kForce, "a force", "N", 1.0, 0.0, 10000.0)},
      {"lookahead", &SafetySettings::lookahead_s, time},
      {"sensor_span_margin", &SafetySettings::sensor_span_margin_rad, angle},
      {"max_reading_rate", &SafetySettings::max_reading_rate_rad_s, speed},
      {"valve_pressure_error", &SafetySettings::valve_pressure_error_Pa, kPressure},
      {"valve_time", &SafetySettings::valve_time_s, time},
      {"frozen_lag", &SafetySettings::frozen_lag_s, time},
      {"valve_response_spread", &SafetySettings::valve_response_spread,
       q(dim::kNone, "a plain number (a factor)", "", 1.0, 1.0, 20.0)},
      {"valve_supply_margin", &SafetySettings::valve_supply_margin_Pa, kPressure},
      {"valve_setpoint_step", &SafetySettings::valve_setpoint_step_Pa, kPressure},
      {"valve_pressure_band", &SafetySettings::valve_pressure_band_Pa, kPressure},
      {"valve_still_time", &SafetySettings::valve_still_time_s, time},
      {"stop_boost", &SafetySettings::stop_boost, q(dim::kNone, "a plain number (a gain)", "", 1.0, 0.0, 1.0)},
      {"supply_low", &SafetySettings::supply_low_Pa, kPressure},
      {"safe_speed", &SafetySettings::safe_speed_rad_s, speed},
      {"safe_pressure_tolerance", &SafetySettings::safe_pressure_tolerance_Pa, kPressure},
      {"ramp_speed", &SafetySettings::ramp_speed_rad_s, speed},
      {"excursion_tolerance", &SafetySettings::excursion_tolerance_rad, angle},
      {"safe_within", &SafetySettings::safe_within_s, time},
  };
  for (const SafetyQuantity& k : quantities) {
    const Field field = k.field;
    b.quantity(std::string("safety.") + k.key, k.spec, [field](RunState& s, double v) { s.scenario.safety.*field = v; });
  }
  using Count = int SafetySettings::*;
  const std::pair<const char*, Count> counts[] = {{"frozen_samples", &SafetySettings::frozen_samples},
                                                  {"missing_samples", &SafetySettings::missing_samples},
                                                  {"overrun_samples", &SafetySettings::overrun_samples}};
  for (const auto& [key, field_ptr] : counts) {
    const Count field = field_ptr;
    b.add(std::string("safety.") + key, [field](KeyContext& c) {
      if (auto v = c.read.whole(c.value(), 1, 100000)) c.state.scenario.safety.*field = static_cast<int>(*v);
    });
  }
}
// --- end of the safety and fault keys ---

}  // namespace

const std::vector<GainField>& controllerGainFields() {
  static const std::vector<GainField> fields = [] {
    std::vector<GainField> f;
    for (const GainKey& k : gainKeys()) f.push_back(k.field);
    return f;
  }();
  return fields;
}

const KeyTable& KeyTable::instance() {
  static const KeyTable table = [] {
    KeyTable t;
    Builder b(t);
    subjectKeys(b);
    exoskeletonKeys(b);
    gaitKeys(b);
    loadKeys(b);
    controllerKeys(b);
    sensorKeys(b);
    simulationKeys(b);
    referenceKeys(b);
    outputKeys(b);
    patientKeys(b);
    realismKeys(b);
    measuredKeys(b);
    faultKeys(b);
    t.addRepeatableSection("fault");
    designKeys(b);
    return t;
  }();
  return table;
}

}  // namespace rehab::dsl
