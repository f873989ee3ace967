#include "app/config/scenario.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "app/util/run_dir.h"
#include "sensors/registers.h"
#include "sim/attitude.h"

namespace imubench {

const std::vector<SetupInfo>& setups() {
  static const std::vector<SetupInfo> kSetups = {
      {"rig", "rig.xml", {{"yaw", true}, {"roll", true}, {"pitch", true}}, {"roll"}, {}},
      {"table", "table.xml", {{"x", false}, {"y", false}, {"yaw", true}}, {}, {}},
      {"wedge", "wedge.xml", {}, {}, {}},
      {"motor_bench", "motor_bench.xml", {{"yaw", true}}, {}, {"yaw"}},
      {"hand", "hand.xml", {}, {}, {}},
  };
  return kSetups;
}

const SetupInfo* findSetup(const std::string& kind) {
  for (const auto& s : setups())
    if (kind == s.kind) return &s;
  return nullptr;
}

const std::vector<ErrorKey>& errorKeys() {
  // Datasheet DocID026899 (typ.), read as 1 sigma of the per-device draw, and the README's assumptions where it is silent.
  static const std::vector<ErrorKey> keys = {
      {"gyro_noise_dps_rthz", 0.007, 1},
      {"gyro_bias_dps", 10, 100},
      {"gyro_bias_instability_dps", 0, 10},
      {"gyro_bias_corr_s", 100, 1e6},
      {"gyro_random_walk_dps_rts", 0, 10},
      {"gyro_scale", 0.01, 0.5},
      {"gyro_cross_axis", 0.005, 0.5},
      {"gyro_bias_tempco_dps_per_c", 0.05, 10},
      {"gyro_scale_tempco_per_c", 0.015 / 65, 0.01},
      {"accel_noise_g_rthz", 90e-6, 0.1},
      {"accel_bias_g", 0.040, 1},
      {"accel_bias_instability_g", 0, 1},
      {"accel_bias_corr_s", 100, 1e6},
      {"accel_random_walk_g_rts", 0, 1},
      {"accel_scale", 0.01, 0.5},
      {"accel_cross_axis", 0.005, 0.5},
      {"accel_bias_tempco_g_per_c", 0.0005, 0.1},
      {"accel_scale_tempco_per_c", 0.01 / 65, 0.01},
      {"temp_offset_c", 5, 50},
  };
  return keys;
}

const std::vector<std::pair<std::string, std::vector<std::pair<std::string, int>>>>& registerPresets() {
  static const std::vector<std::pair<std::string, std::vector<std::pair<std::string, int>>>> presets = {
      // The rig's sketch (course annex): 416 Hz, +-16 g, +-2000 dps, IF_INC + BLE, anti-alias from BW_XL (400 Hz).
      {"rig_sketch",
       {{"CTRL3_C", 0x06}, {"CTRL1_XL", 0x64}, {"CTRL2_G", 0x6C}, {"CTRL4_C", 0x80}, {"CTRL5_C", 0x00},
        {"CTRL6_C", 0x00}, {"CTRL7_G", 0x00}, {"CTRL8_XL", 0x00}, {"CTRL9_XL", 0x38}, {"CTRL10_C", 0x38},
        {"ORIENT_CFG_G", 0x00}}},
      // What the Seeed Arduino library's begin() leaves: 416 Hz, +-16 g with a 100 Hz anti-alias, +-2000 dps, CTRL3_C at
      // its default (IF_INC, BLE = 0).
      {"seeed_library",
       {{"CTRL3_C", 0x04}, {"CTRL1_XL", 0x66}, {"CTRL2_G", 0x6C}, {"CTRL4_C", 0x80}, {"CTRL5_C", 0x00},
        {"CTRL6_C", 0x00}, {"CTRL7_G", 0x00}, {"CTRL8_XL", 0x00}, {"CTRL9_XL", 0x38}, {"CTRL10_C", 0x38},
        {"ORIENT_CFG_G", 0x00}}},
  };
  return presets;
}

double Scenario::chipError(const std::string& key) const {
  for (const auto& e : chip_errors)
    if (e.first == key) return e.second;
  throw std::logic_error("no chip error key " + key);
}

namespace {

constexpr int kWedgeAngles[] = {45, 60, 75, 90};

// Where a value came from, for messages: the file, or a --set argument that replaced part of the tree.
struct Ctx {
  std::string file;
  struct Override {
    std::string path;   // the key path it replaced
    std::string label;  // "--set ARG" or "--estimators LIST"
    bool own_values;    // the values below the path are its own (--set), or only the nodes it created (--estimators)
  };
  std::vector<Override> sets;
};

std::string joinPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

[[noreturn]] void fail(const Ctx& c, const YAML::Node& at, const std::string& path, const std::string& msg) {
  // The value a --set gave, or a key on its way there that the --set created (a node not from the file has no mark).
  const bool created = at.Mark().line < 0;
  for (const auto& s : c.sets)
    if (((path == s.path || path.rfind(s.path + ".", 0) == 0) && (s.own_values || created)) ||
        (s.path.rfind(path + ".", 0) == 0 && created))
      throw ScenarioError(s.label + ": key '" + path + "': " + msg);
  std::ostringstream os;
  os << c.file;
  const YAML::Mark mark = at.Mark();
  if (mark.line >= 0) os << ':' << mark.line + 1 << ':' << mark.column + 1;
  os << ": key '" << path << "': " << msg;
  throw ScenarioError(os.str());
}

std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Scalar: return "'" + n.Scalar() + "'";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Null: return "nothing";
    default: return "an undefined value";
  }
}

// Edit distance, for "did you mean" suggestions.
size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string suggestion(const std::string& key, const std::vector<std::string>& allowed) {
  std::string best;
  size_t best_d = std::max<size_t>(2, key.size() / 3) + 1;
  for (const auto& a : allowed) {
    const size_t d = editDistance(key, a);
    if (d < best_d) {
      best_d = d;
      best = a;
    }
  }
  return best.empty() ? "" : "did you mean '" + best + "'? ";
}

// A mapping whose keys must all be in `allowed`; duplicate keys are errors too.
void checkKeys(const Ctx& c, const YAML::Node& map, const std::string& path, const std::vector<std::string>& allowed) {
  std::set<std::string> seen;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string key = it->first.Scalar();
    const std::string kp = joinPath(path, key);
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(c, it->first, kp, "unknown key; " + suggestion(key, allowed) + "(expected one of: " + list + ")");
    }
    if (!seen.insert(key).second) fail(c, it->first, kp, "duplicate key");
  }
}

YAML::Node requireMap(const Ctx& c, const YAML::Node& n, const std::string& path) {
  if (!n.IsMap()) fail(c, n, path, "expected a mapping, got " + describe(n));
  return n;
}

double asNumber(const Ctx& c, const YAML::Node& n, const std::string& path, double lo, double hi, bool open_lo = false) {
  double v = 0;
  const NumberParse r = n.IsScalar() ? parseNumber(n.Scalar(), v) : NumberParse::Bad;
  if (r == NumberParse::Bad) fail(c, n, path, "expected a number, got " + describe(n));
  if (r == NumberParse::Range || v < lo || v > hi || (open_lo && v == lo)) {
    std::ostringstream os;
    os << "value " << n.Scalar() << " is out of range (" << (open_lo ? "> " : ">= ") << lo << " and <= " << hi << ")";
    fail(c, n, path, os.str());
  }
  return v;
}

long long asInteger(const Ctx& c, const YAML::Node& n, const std::string& path, long long lo, long long hi) {
  long long v = 0;
  const NumberParse r = n.IsScalar() ? parseInteger(n.Scalar(), v) : NumberParse::Bad;
  if (r == NumberParse::Bad) fail(c, n, path, "expected an integer, got " + describe(n));
  if (r == NumberParse::Range || v < lo || v > hi)
    fail(c, n, path, "value " + n.Scalar() + " is out of range (" + std::to_string(lo) + " to " + std::to_string(hi) + ")");
  return v;
}

std::string asString(const Ctx& c, const YAML::Node& n, const std::string& path) {
  if (!n.IsScalar()) fail(c, n, path, "expected a string, got " + describe(n));
  return n.Scalar();
}

YAML::Node required(const Ctx& c, const YAML::Node& map, const std::string& key, const std::string& path) {
  const YAML::Node n = map[key];
  if (!n) fail(c, map, joinPath(path, key), "missing (required)");
  return n;
}

const SetupJoint* findJoint(const SetupInfo& s, const std::string& name) {
  for (const auto& j : s.joints)
    if (name == j.name) return &j;
  return nullptr;
}

std::string jointList(const SetupInfo& s) {
  std::string out;
  for (const auto& j : s.joints) out += (out.empty() ? "" : ", ") + std::string(j.name);
  return out.empty() ? "none" : out;
}

// Unit suffixes a joint value may carry, per use, and their factor to SI.
struct Unit {
  const char* suffix;
  bool hinge;
  double to_si;
};
const std::vector<Unit> kPositionUnits = {{"deg", true, kDeg}, {"m", false, 1.0}};
const std::vector<Unit> kRateUnits = {{"dps", true, kDeg}, {"rpm", true, 2 * kPi / 60}, {"mps", false, 1.0}};

// Parses a mapping of "<joint>_<unit>: value" for the setup. `limit_hinge`/`limit_slide` bound |value| in the written unit
// for deg/dps and m/mps; rpm is bounded by the dps limit.
std::vector<JointValue> jointValues(const Ctx& c, const YAML::Node& map, const std::string& path, const SetupInfo& setup,
                                    const std::vector<Unit>& units, double limit_hinge, double limit_slide) {
  requireMap(c, map, path);
  if (map.size() == 0) fail(c, map, path, "names no joint (joints of setup '" + std::string(setup.kind) + "': " +
                                              jointList(setup) + ")");
  std::vector<JointValue> out;
  std::set<std::string> seen;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string key = it->first.Scalar();
    const std::string kp = joinPath(path, key);
    const auto us = key.rfind('_');
    std::string expected;
    for (const auto& u : units) expected += (expected.empty() ? "" : ", ") + std::string(u.suffix);
    if (us == std::string::npos)
      fail(c, it->first, kp, "expected <joint>_<unit> (units: " + expected + ")");
    const std::string joint = key.substr(0, us), unit = key.substr(us + 1);
    const SetupJoint* sj = findJoint(setup, joint);
    if (!sj)
      fail(c, it->first, kp, "setup '" + std::string(setup.kind) + "' has no joint '" + joint + "' (joints: " +
                                 jointList(setup) + ")");
    const Unit* found = nullptr;
    for (const auto& u : units)
      if (unit == u.suffix && u.hinge == sj->hinge) found = &u;
    if (!found) {
      std::string ok;
      for (const auto& u : units)
        if (u.hinge == sj->hinge) ok += (ok.empty() ? "" : ", ") + std::string(u.suffix);
      fail(c, it->first, kp, "unit '" + unit + "' does not fit " + (sj->hinge ? "hinge" : "slide") + " joint '" + joint +
                                 "' (use " + ok + ")");
    }
    if (!seen.insert(joint).second) fail(c, it->first, kp, "joint '" + joint + "' given twice");
    double limit = sj->hinge ? limit_hinge : limit_slide;
    if (std::string(found->suffix) == "rpm") limit = limit_hinge / 6.0;  // 1 rpm = 6 deg/s
    JointValue jv;
    jv.key = key;
    jv.joint = joint;
    jv.value = asNumber(c, it->second, kp, -limit, limit);
    jv.si = jv.value * found->to_si;
    out.push_back(jv);
  }
  return out;
}

std::vector<std::string> jointNames(const Ctx& c, const YAML::Node& list, const std::string& path, const SetupInfo& setup,
                                    const std::vector<std::string>* only = nullptr) {
  if (!list.IsSequence()) fail(c, list, path, "expected a list of joint names, got " + describe(list));
  std::vector<std::string> out;
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string ip = joinPath(path, std::to_string(i));
    const std::string name = asString(c, list[i], ip);
    if (!findJoint(setup, name))
      fail(c, list[i], ip, "setup '" + std::string(setup.kind) + "' has no joint '" + name + "' (joints: " +
                               jointList(setup) + ")");
    if (only && std::find(only->begin(), only->end(), name) == only->end())
      fail(c, list[i], ip, "joint '" + name + "' cannot be locked on setup '" + std::string(setup.kind) + "'");
    if (std::find(out.begin(), out.end(), name) != out.end()) fail(c, list[i], ip, "joint '" + name + "' listed twice");
    out.push_back(name);
  }
  return out;
}

void parseSetup(const Ctx& c, const YAML::Node& n, Scenario& s) {
  std::string kind;
  YAML::Node map;
  if (n.IsScalar()) {
    kind = n.Scalar();
  } else {
    requireMap(c, n, "setup");
    checkKeys(c, n, "setup", {"kind", "wedge_deg", "start", "locked", "control"});
    map = n;
    kind = asString(c, required(c, n, "kind", "setup"), "setup.kind");
  }
  const SetupInfo* info = findSetup(kind);
  if (!info) {
    std::string list;
    for (const auto& st : setups()) list += (list.empty() ? "" : ", ") + std::string(st.kind);
    fail(c, n.IsScalar() ? n : n["kind"], n.IsScalar() ? "setup" : "setup.kind",
         "unknown setup '" + kind + "' (expected one of: " + list + ")");
  }
  s.setup = kind;
  for (const auto& j : info->joints)
    s.control.emplace_back(j.name, std::find(info->default_velocity.begin(), info->default_velocity.end(), j.name) !=
                                           info->default_velocity.end()
                                       ? "velocity"
                                       : "position");
  if (kind == "wedge") {
    if (!map || !map["wedge_deg"])
      fail(c, n, "setup.wedge_deg", "missing: setup 'wedge' needs wedge_deg (45, 60, 75 or 90)");
  }
  if (!map) return;
  if (const YAML::Node w = map["wedge_deg"]) {
    if (kind != "wedge") fail(c, w, "setup.wedge_deg", "only setup 'wedge' has a wedge angle");
    const long long deg = asInteger(c, w, "setup.wedge_deg", 0, 90);
    if (std::find(std::begin(kWedgeAngles), std::end(kWedgeAngles), deg) == std::end(kWedgeAngles))
      fail(c, w, "setup.wedge_deg", "the wedges have faces at 45, 60, 75 and 90 degrees, not " + w.Scalar());
    s.wedge_deg = static_cast<int>(deg);
  }
  if (const YAML::Node st = map["start"]) s.start = jointValues(c, st, "setup.start", *info, kPositionUnits, 3600, 0.4);
  if (const YAML::Node l = map["locked"]) s.locked = jointNames(c, l, "setup.locked", *info, &info->lockable);
  if (const YAML::Node ctl = map["control"]) {
    requireMap(c, ctl, "setup.control");
    std::set<std::string> seen;
    for (auto it = ctl.begin(); it != ctl.end(); ++it) {
      const std::string joint = it->first.Scalar();
      const std::string kp = joinPath("setup.control", joint);
      if (!seen.insert(joint).second) fail(c, it->first, kp, "duplicate key");
      if (!findJoint(*info, joint))
        fail(c, it->first, kp, "setup '" + kind + "' has no joint '" + joint + "' (joints: " + jointList(*info) + ")");
      const std::string mode = asString(c, it->second, kp);
      if (mode != "position" && mode != "velocity")
        fail(c, it->second, kp, "expected 'position' or 'velocity', got '" + mode + "'");
      for (auto& pc : s.control)
        if (pc.first == joint) pc.second = mode;
    }
  }
}

// { trajectory: { file: F, from_s: 0, cutoff_hz: 15, frame: nwu, lever_arm_m: [x, y, z] }, for_s: S }: the file is read
// here (errors name it, its line and column), relative to the scenario file's folder; for_s defaults to the rest of it.
MotionSpec parseTrajectory(const Ctx& c, const YAML::Node& n, const std::string& path) {
  checkKeys(c, n, path, {"trajectory", "for_s"});
  const std::string kp = joinPath(path, "trajectory");
  const YAML::Node t = requireMap(c, n["trajectory"], kp);
  checkKeys(c, t, kp, {"file", "from_s", "cutoff_hz", "frame", "lever_arm_m"});
  MotionSpec m;
  m.kind = "trajectory";
  const YAML::Node file = required(c, t, "file", kp);
  if (!file.IsScalar() || file.Scalar().empty()) fail(c, file, joinPath(kp, "file"), "expected a file name");
  std::string f = file.Scalar();
  if (f[0] != '/') {
    const size_t slash = c.file.rfind('/');
    f = (slash == std::string::npos ? std::string(".") : c.file.substr(0, slash)) + "/" + f;
  }
  m.trajectory.file = f;
  if (t["cutoff_hz"]) m.trajectory.cutoff_hz = asNumber(c, t["cutoff_hz"], joinPath(kp, "cutoff_hz"), 0, 1000);
  if (const YAML::Node fr = t["frame"]) {
    if (!fr.IsScalar() || (fr.Scalar() != "nwu" && fr.Scalar() != "enu"))
      fail(c, fr, joinPath(kp, "frame"), "expected nwu (the bench's frame) or enu (east-north-up), got " + describe(fr));
    m.trajectory.frame = fr.Scalar();
  }
  if (const YAML::Node l = t["lever_arm_m"]) {
    if (!l.IsSequence() || l.size() != 3) fail(c, l, joinPath(kp, "lever_arm_m"), "expected [x, y, z] in metres");
    for (size_t k = 0; k < 3; ++k)
      m.trajectory.lever_arm_m[k] = asNumber(c, l[k], joinPath(kp, "lever_arm_m." + std::to_string(k)), -1, 1);
  }
  TrajectoryInfo info;
  try {
    m.track = loadTrajectory(m.trajectory, &info);
  } catch (const TrajectoryError& e) {
    fail(c, file, joinPath(kp, "file"), e.what());
  }
  m.from_s = info.start_s;
  if (t["from_s"]) m.from_s = asNumber(c, t["from_s"], joinPath(kp, "from_s"), info.start_s, info.end_s);
  if (n["for_s"])
    m.duration_s = asNumber(c, n["for_s"], joinPath(path, "for_s"), 0, info.end_s - m.from_s, true);
  else
    m.duration_s = info.end_s - m.from_s;
  if (!(m.duration_s > 0)) fail(c, n["trajectory"], kp, "nothing of the file is left after from_s");
  return m;
}

// { hand: { rate_rms_dps: 60, acc_rms_g: 0.1, bandwidth_hz: 1.5, rest_every_s: 0, rest_s: 2, taps_per_s: 0, tap_g: 4,
//           vibration_hz: 0, vibration_g: 1.5, motion_seed: 1 }, for_s: S }: seeded synthetic hand motion.
MotionSpec parseHandMotion(const Ctx& c, const YAML::Node& n, const std::string& path) {
  checkKeys(c, n, path, {"hand", "for_s"});
  const std::string kp = joinPath(path, "hand");
  const YAML::Node h = requireMap(c, n["hand"], kp);
  checkKeys(c, h, kp, {"rate_rms_dps", "acc_rms_g", "bandwidth_hz", "rest_every_s", "rest_s", "taps_per_s", "tap_g",
                       "vibration_hz", "vibration_g", "motion_seed"});
  MotionSpec m;
  m.kind = "hand";
  m.duration_s = asNumber(c, required(c, n, "for_s", path), joinPath(path, "for_s"), 2, 86400);
  HandMotionSpec& s = m.hand;
  s.duration_s = m.duration_s;
  auto number = [&](const char* key, double& out, double lo, double hi) {
    if (h[key]) out = asNumber(c, h[key], joinPath(kp, key), lo, hi);
  };
  number("rate_rms_dps", s.rate_rms_dps, 0, 2000);
  number("acc_rms_g", s.acc_rms_g, 0, 10);
  number("bandwidth_hz", s.bandwidth_hz, 0.1, 20);
  number("rest_every_s", s.rest_every_s, 0, 3600);
  number("rest_s", s.rest_s, 0.5, 3600);
  number("taps_per_s", s.taps_per_s, 0, 10);
  number("tap_g", s.tap_g, 0, 16);
  number("vibration_hz", s.vibration_hz, 0, 500);
  number("vibration_g", s.vibration_g, 0, 16);
  if (h["motion_seed"]) s.motion_seed = static_cast<uint64_t>(asInteger(c, h["motion_seed"], joinPath(kp, "motion_seed"), 0, 4294967295LL));
  if (s.rest_every_s > 0 && s.rest_every_s <= s.rest_s + 1)
    fail(c, h["rest_every_s"], joinPath(kp, "rest_every_s"), "a rest every rest_every_s must leave time to move: more than rest_s + 1 s");
  m.track = makeHandMotion(s);
  m.from_s = 0;
  return m;
}

MotionSpec parseSegment(const Ctx& c, const YAML::Node& n, const std::string& path, const SetupInfo& setup) {
  requireMap(c, n, path);
  static const std::vector<std::string> kinds = {"hold_s", "move", "rate", "sine", "free", "trajectory", "hand"};
  std::string kind;
  for (const auto& k : kinds)
    if (n[k]) {
      if (!kind.empty())
        fail(c, n, path, "a segment is one of hold_s, move, rate, sine, free, trajectory, hand; this one has " + kind + " and " + k);
      kind = k;
    }
  if (kind.empty()) fail(c, n, path, "a segment needs one of hold_s, move, rate, sine, free, trajectory, hand");
  const bool hand = std::string(setup.kind) == "hand";
  if (hand && kind != "hold_s" && kind != "trajectory" && kind != "hand")
    fail(c, n[kind], joinPath(path, kind), "the hand setup has no joints: its segments are hold_s, trajectory and hand");
  if (!hand && (kind == "trajectory" || kind == "hand"))
    fail(c, n[kind], joinPath(path, kind), "a " + kind + " segment is a pose to follow: only the hand setup follows one");
  MotionSpec m;
  const double kMaxDuration = 1e6;
  if (kind == "hold_s") {
    checkKeys(c, n, path, {"hold_s"});
    m.kind = "hold";
    m.duration_s = asNumber(c, n["hold_s"], joinPath(path, "hold_s"), 0, kMaxDuration, true);
    return m;
  }
  m.kind = kind;
  if (kind == "trajectory") return parseTrajectory(c, n, path);
  if (kind == "hand") return parseHandMotion(c, n, path);
  if (kind == "sine")
    checkKeys(c, n, path, {"sine", "freq_hz", "for_s"});
  else
    checkKeys(c, n, path, {kind, "for_s"});
  m.duration_s = asNumber(c, required(c, n, "for_s", path), joinPath(path, "for_s"), 0, kMaxDuration, true);
  const std::string kp = joinPath(path, kind);
  if (kind == "move") m.values = jointValues(c, n["move"], kp, setup, kPositionUnits, 3600, 0.4);
  if (kind == "rate") m.values = jointValues(c, n["rate"], kp, setup, kRateUnits, 10000, 5);
  if (kind == "sine") {
    m.values = jointValues(c, n["sine"], kp, setup, kPositionUnits, 180, 0.25);
    m.freq_hz = asNumber(c, required(c, n, "freq_hz", path), joinPath(path, "freq_hz"), 0, 100, true);
  }
  if (kind == "free") m.free = jointNames(c, n["free"], kp, setup);
  return m;
}

// A register value: an integer 0..255, decimal, 0x hex or 0b binary as the course writes them (the number rule).
int registerValue(const Ctx& c, const YAML::Node& n, const std::string& path) {
  return static_cast<int>(asInteger(c, n, path, 0, 255));
}

int i2cAddress(const Ctx& c, const YAML::Node& n, const std::string& path) {
  const int a = static_cast<int>(asInteger(c, n, path, 0, 127));
  if (a != 0x6A && a != 0x6B) fail(c, n, path, "the LSM6DS3 answers at 0x6A (SA0 low) or 0x6B (SA0 high)");
  return a;
}

void parseChip(const Ctx& c, const YAML::Node& n, Scenario& s) {
  requireMap(c, n, "chip");
  checkKeys(c, n, "chip", {"variant", "address", "clock_ppm", "errors"});
  if (n["variant"]) {
    s.chip_variant = asString(c, n["variant"], "chip.variant");
    if (s.chip_variant != "lsm6ds3" && s.chip_variant != "lsm6ds3trc")
      fail(c, n["variant"], "chip.variant", "expected 'lsm6ds3' or 'lsm6ds3trc', got '" + s.chip_variant + "'");
  }
  if (n["address"]) s.chip_address = i2cAddress(c, n["address"], "chip.address");
  if (n["clock_ppm"]) s.clock_ppm = asNumber(c, n["clock_ppm"], "chip.clock_ppm", -10000, 10000);
  const YAML::Node e = n["errors"];
  if (!e) return;
  requireMap(c, e, "chip.errors");
  std::vector<std::string> allowed = {"ideal"};
  for (const auto& k : errorKeys()) allowed.push_back(k.key);
  checkKeys(c, e, "chip.errors", allowed);
  if (const YAML::Node ideal = e["ideal"]) {
    bool v = false;
    if (!ideal.IsScalar() || !YAML::convert<bool>::decode(ideal, v))
      fail(c, ideal, "chip.errors.ideal", "expected true or false, got " + describe(ideal));
    if (v)
      for (auto& kv : s.chip_errors)
        if (kv.first.find("_corr_s") == std::string::npos) kv.second = 0;
  }
  for (const auto& k : errorKeys()) {
    const YAML::Node v = e[k.key];
    if (!v) continue;
    const std::string kp = std::string("chip.errors.") + k.key;
    const bool positive = std::string(k.key).find("_corr_s") != std::string::npos;
    for (auto& kv : s.chip_errors)
      if (kv.first == k.key) kv.second = asNumber(c, v, kp, 0, k.max, positive);
  }
}

void parseFirmware(const Ctx& c, const YAML::Node& n, Scenario& s) {
  requireMap(c, n, "firmware");
  checkKeys(c, n, "firmware",
            {"preset", "address", "registers", "loop_hz", "clock", "calibration_samples", "calibrate_accel",
             "loop_cost_us", "boot_s", "mode", "serial_every", "press"});
  if (const YAML::Node pr = n["press"]) {  // pil: push buttons to ground, a map or a list of maps
    std::vector<YAML::Node> items;
    if (pr.IsSequence()) for (const auto& i : pr) items.push_back(i);
    else items.push_back(pr);
    for (const auto& i : items) {
      requireMap(c, i, "firmware.press");
      checkKeys(c, i, "firmware.press", {"pin", "at_s", "hold_s"});
      if (!i["pin"] || !i["at_s"]) fail(c, i, "firmware.press", "expected { pin: 2..13, at_s: ..., hold_s: ... }");
      Scenario::Press p;
      p.pin = static_cast<int>(asInteger(c, i["pin"], "firmware.press.pin", 2, 13));
      p.at_s = asNumber(c, i["at_s"], "firmware.press.at_s", 0, 1e6);
      if (i["hold_s"]) p.hold_s = asNumber(c, i["hold_s"], "firmware.press.hold_s", 0.001, 1e6);
      s.presses.push_back(p);
    }
  }
  if (n["mode"]) {
    s.firmware_mode = asString(c, n["mode"], "firmware.mode");
    if (s.firmware_mode != "host" && s.firmware_mode != "pil")
      fail(c, n["mode"], "firmware.mode", "expected host or pil, got '" + s.firmware_mode + "'");
  }
  if (n["serial_every"]) {
    s.serial_every = static_cast<int>(asInteger(c, n["serial_every"], "firmware.serial_every", 1, 255));
  }
  if (n["boot_s"]) s.boot_s = asNumber(c, n["boot_s"], "firmware.boot_s", 0, 3600);
  if (n["loop_cost_us"]) s.loop_cost_us = asNumber(c, n["loop_cost_us"], "firmware.loop_cost_us", 0, 1e6);
  if (const YAML::Node ca = n["calibrate_accel"]) {
    if (!ca.IsScalar() || !YAML::convert<bool>::decode(ca, s.calibrate_accel))
      fail(c, ca, "firmware.calibrate_accel", "expected true or false, got " + describe(ca));
  }
  if (n["loop_hz"]) s.loop_hz = asNumber(c, n["loop_hz"], "firmware.loop_hz", 1, 1000);
  if (n["clock"]) {
    const std::string clock = asString(c, n["clock"], "firmware.clock");
    if (!parseLoopClock(clock, &s.clock))
      fail(c, n["clock"], "firmware.clock", "expected millis, micros or exact, got '" + clock + "'");
  }
  if (n["calibration_samples"])
    s.calibration_samples = static_cast<int>(asInteger(c, n["calibration_samples"], "firmware.calibration_samples", 0, 65535));
  if (n["preset"]) {
    s.firmware_preset = asString(c, n["preset"], "firmware.preset");
    bool found = false;
    std::string list;
    for (const auto& p : registerPresets()) {
      list += (list.empty() ? "" : ", ") + p.first;
      if (p.first == s.firmware_preset) {
        s.registers = p.second;
        found = true;
      }
    }
    if (!found) fail(c, n["preset"], "firmware.preset", "unknown preset '" + s.firmware_preset + "' (expected one of: " + list + ")");
  }
  if (n["address"]) s.firmware_address = i2cAddress(c, n["address"], "firmware.address");
  if (const YAML::Node r = n["registers"]) {
    requireMap(c, r, "firmware.registers");
    std::vector<std::string> allowed;
    for (const auto& kv : s.registers) allowed.push_back(kv.first);
    checkKeys(c, r, "firmware.registers", allowed);
    for (auto& kv : s.registers) {
      const YAML::Node v = r[kv.first];
      if (!v) continue;
      const std::string kp = "firmware.registers." + kv.first;
      kv.second = registerValue(c, v, kp);
      const int address = registerAddress(kv.first);
      const uint8_t reserved = reservedBits(static_cast<uint8_t>(address)) & static_cast<uint8_t>(kv.second);
      char msg[200];
      if (reserved) {
        std::snprintf(msg, sizeof(msg), "value 0x%02X sets reserved bits 0x%02X (they must be 0, datasheet §9)", kv.second,
                      reserved);
        fail(c, v, kp, msg);
      }
      // ODR fields the datasheet does not list: ODR_XL 1011..1111, ODR_G 1001..1111.
      if (kv.first == "CTRL1_XL" && (kv.second >> 4) > 10) {
        std::snprintf(msg, sizeof(msg), "ODR_XL %d is not in the datasheet's list (0 power-down, 1..10 = 13..6660 Hz)",
                      kv.second >> 4);
        fail(c, v, kp, msg);
      }
      if (kv.first == "CTRL2_G" && (kv.second >> 4) > 8) {
        std::snprintf(msg, sizeof(msg), "ODR_G %d is not in the datasheet's list (0 power-down, 1..8 = 13..1660 Hz)",
                      kv.second >> 4);
        fail(c, v, kp, msg);
      }
    }
  }
}

EstimatorSpec parseEstimator(const Ctx& c, const YAML::Node& key, const YAML::Node& params, const std::string& path) {
  const std::string name = asString(c, key, path);
  const EstimatorInfo* info = findEstimator(name);
  if (!info) {
    std::string list;
    for (const auto& e : estimatorCatalogue()) list += (list.empty() ? "" : ", ") + std::string(e.name);
    fail(c, key, path, "unknown estimator '" + name + "' (expected one of: " + list + ")");
  }
  EstimatorSpec spec = defaultSpec(*info);
  if (!params || params.IsNull()) return spec;
  const std::string pp = joinPath("estimators", name);
  requireMap(c, params, pp);
  std::vector<std::string> allowed;
  for (const auto& p : info->params) allowed.push_back(p.key);
  checkKeys(c, params, pp, allowed);
  for (const auto& p : info->params) {
    const YAML::Node v = params[p.key];
    if (!v) continue;
    const std::string kp = joinPath(pp, p.key);
    double value = 0;
    if (p.is_bool) {
      bool bv = false;
      if (!v.IsScalar() || !YAML::convert<bool>::decode(v, bv)) fail(c, v, kp, "expected true or false, got " + describe(v));
      value = bv ? 1 : 0;
    } else if (p.is_int) {
      value = static_cast<double>(asInteger(c, v, kp, static_cast<long long>(p.min), static_cast<long long>(p.max)));
    } else {
      value = asNumber(c, v, kp, p.min, p.max);
    }
    for (auto& kv : spec.params)
      if (kv.first == p.key) kv.second = value;
  }
  return spec;
}

void parseEstimators(const Ctx& c, const YAML::Node& n, Scenario& s) {
  s.estimators.clear();
  auto add = [&](EstimatorSpec spec, const YAML::Node& at, const std::string& path) {
    for (const auto& e : s.estimators)
      if (e.name == spec.name) fail(c, at, path, "estimator '" + spec.name + "' listed twice");
    s.estimators.push_back(std::move(spec));
  };
  if (n.IsSequence()) {
    for (size_t i = 0; i < n.size(); ++i) {
      const std::string ip = "estimators." + std::to_string(i);
      add(parseEstimator(c, n[i], YAML::Node(), ip), n[i], ip);
    }
  } else if (n.IsMap()) {
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string ip = joinPath("estimators", it->first.Scalar());
      add(parseEstimator(c, it->first, it->second, ip), it->first, ip);
    }
  } else {
    fail(c, n, "estimators", "expected a list of names or a mapping name -> parameters, got " + describe(n));
  }
  if (s.estimators.empty()) fail(c, n, "estimators", "names no estimator");
}

void parseRoot(const Ctx& c, const YAML::Node& root, Scenario& s) {
  if (!root.IsMap()) fail(c, root, "(top level)", "a scenario is a mapping, got " + describe(root));
  checkKeys(c, root, "", {"name", "description", "duration_s", "seed", "setup", "temperature", "physics", "motion",
                          "chip", "firmware", "estimators", "outputs"});
  for (const auto& e : estimatorCatalogue()) s.estimators.push_back(defaultSpec(e));
  for (const auto& k : errorKeys()) s.chip_errors.emplace_back(k.key, k.datasheet);
  s.registers = registerPresets().front().second;
  s.name = asString(c, required(c, root, "name", ""), "name");
  if (s.name.empty() || s.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.-") !=
                            std::string::npos)
    fail(c, root["name"], "name", "use letters, digits, '_', '-' and '.' only (it names the run directory)");
  s.description = asString(c, required(c, root, "description", ""), "description");
  s.duration_s = asNumber(c, required(c, root, "duration_s", ""), "duration_s", 0, 86400, true);
  if (const YAML::Node n = root["seed"])
    s.seed = static_cast<uint64_t>(asInteger(c, n, "seed", 0, std::numeric_limits<long long>::max()));
  parseSetup(c, required(c, root, "setup", ""), s);
  const SetupInfo& setup = *findSetup(s.setup);

  if (const YAML::Node t = root["temperature"]) {
    requireMap(c, t, "temperature");
    checkKeys(c, t, "temperature", {"start_c", "end_c"});
    if (t["start_c"]) s.temp_start_c = asNumber(c, t["start_c"], "temperature.start_c", -40, 85);
    s.temp_end_c = t["end_c"] ? asNumber(c, t["end_c"], "temperature.end_c", -40, 85) : s.temp_start_c;
  }
  if (const YAML::Node p = root["physics"]) {
    requireMap(c, p, "physics");
    checkKeys(c, p, "physics", {"timestep_s", "blend_s"});
    if (p["timestep_s"]) s.timestep_s = asNumber(c, p["timestep_s"], "physics.timestep_s", 1e-4, 5e-3);
    if (p["blend_s"]) s.blend_s = asNumber(c, p["blend_s"], "physics.blend_s", 0, 2);
  }
  const YAML::Node motion = required(c, root, "motion", "");
  if (!motion.IsSequence()) fail(c, motion, "motion", "expected a list of segments, got " + describe(motion));
  // Where each joint's reference will be (SI; unknown after a free segment), to check what the servos can follow: a
  // move or a sine whose reference peaks above the rate limit (10000 deg/s, 5 m/s) would leave the integrator behind.
  std::map<std::string, double> planned;
  for (const auto& v : s.start) planned[v.joint] = v.si;
  std::set<std::string> unknown;
  for (size_t i = 0; i < motion.size(); ++i) {
    MotionSpec m = parseSegment(c, motion[i], "motion." + std::to_string(i), setup);
    for (const auto& v : m.values) {
      const bool slide = v.key.size() > 2 && (v.key.compare(v.key.size() - 2, 2, "_m") == 0 ||
                                              v.key.compare(v.key.size() - 4, 4, "_mps") == 0);
      const double limit = slide ? 5.0 : 10000 * kPi / 180;
      double peak = 0;
      std::string how;
      char buf[200];
      const double unit = slide ? 1.0 : 180 / kPi;
      if (m.kind == "move" && !unknown.count(v.joint)) {
        peak = 1.875 * std::fabs(v.si - planned[v.joint]) / m.duration_s;  // minimum jerk: 15/8 of the mean speed
        std::snprintf(buf, sizeof(buf), "this move's speed peaks at %.6g %s (15/8 of %.6g %s in %.4g s)", peak * unit,
                      slide ? "m/s" : "deg/s", std::fabs(v.si - planned[v.joint]) * unit, slide ? "m" : "deg",
                      m.duration_s);
        char need[64];
        std::snprintf(need, sizeof(need), "; give it for_s >= %.3g", 1.875 * std::fabs(v.si - planned[v.joint]) / limit);
        how = need;
      }
      if (m.kind == "sine") {
        peak = std::fabs(v.si) * 2 * kPi * m.freq_hz;
        std::snprintf(buf, sizeof(buf), "this sine's speed peaks at %.6g %s (amplitude x 2 pi f)", peak * unit,
                      slide ? "m/s" : "deg/s");
        how = "; lower its amplitude or frequency";
      }
      if (peak > limit * (1 + 1e-9))
        fail(c, motion[i][m.kind][v.key], "motion." + std::to_string(i) + "." + m.kind + "." + v.key,
             std::string(buf) + ", above the " + (slide ? "5 m/s" : "10000 deg/s") + " the servos follow" + how);
      if (m.kind == "move") planned[v.joint] = v.si, unknown.erase(v.joint);
      if (m.kind == "rate") planned[v.joint] += v.si * m.duration_s;
    }
    for (const auto& j : m.free) unknown.insert(j);
    auto moves = [&](const std::string& j) {
      for (const auto& v : m.values)
        if (v.joint == j) return true;
      return std::find(m.free.begin(), m.free.end(), j) != m.free.end();
    };
    for (const auto& l : s.locked)
      if (moves(l)) fail(c, motion[i], "motion." + std::to_string(i), "joint '" + l + "' is locked (setup.locked)");
    s.motion.push_back(m);
  }
  if (const YAML::Node ch = root["chip"]) parseChip(c, ch, s);
  if (const YAML::Node fw = root["firmware"]) parseFirmware(c, fw, s);
  if (const YAML::Node es = root["estimators"]) parseEstimators(c, es, s);
  if (const YAML::Node o = root["outputs"]) {
    requireMap(c, o, "outputs");
    checkKeys(c, o, "outputs", {"truth_every", "lang", "plots", "report", "video"});
    if (o["truth_every"]) s.truth_every = static_cast<int>(asInteger(c, o["truth_every"], "outputs.truth_every", 1, 1000000));
    auto boolean = [&](const YAML::Node& n, const std::string& path, bool& out) {
      if (!n) return;
      if (!n.IsScalar() || !YAML::convert<bool>::decode(n, out)) fail(c, n, path, "expected true or false, got " + describe(n));
    };
    boolean(o["plots"], "outputs.plots", s.plots);
    boolean(o["report"], "outputs.report", s.report);
    if (o["lang"]) {
      const std::string l = asString(c, o["lang"], "outputs.lang");
      if (!parseLang(l, s.lang)) fail(c, o["lang"], "outputs.lang", "expected en or fr, got '" + l + "'");
      s.lang_given = true;
    }
    if (const YAML::Node v = o["video"]) {
      if (v.IsScalar()) {
        boolean(v, "outputs.video", s.video.enabled);
      } else {
        requireMap(c, v, "outputs.video");
        checkKeys(c, v, "outputs.video", {"enabled", "width", "height", "fps", "camera", "azimuth_deg", "elevation_deg",
                                          "distance_m", "track", "ghost", "quality"});
        boolean(v["enabled"], "outputs.video.enabled", s.video.enabled);
        if (v["width"]) s.video.width = static_cast<int>(asInteger(c, v["width"], "outputs.video.width", 16, 1920));
        if (v["height"]) s.video.height = static_cast<int>(asInteger(c, v["height"], "outputs.video.height", 16, 1080));
        if (s.video.width % 2 || s.video.height % 2)
          fail(c, v, "outputs.video", "width and height must be even (H.264 with yuv420p)");
        if (v["fps"]) s.video.fps = static_cast<int>(asInteger(c, v["fps"], "outputs.video.fps", 1, 120));
        if (v["camera"]) s.video.camera = asString(c, v["camera"], "outputs.video.camera");
        if (v["azimuth_deg"]) s.video.azimuth_deg = asNumber(c, v["azimuth_deg"], "outputs.video.azimuth_deg", -360, 360);
        if (v["elevation_deg"]) s.video.elevation_deg = asNumber(c, v["elevation_deg"], "outputs.video.elevation_deg", -90, 90);
        if (v["distance_m"]) s.video.distance_m = asNumber(c, v["distance_m"], "outputs.video.distance_m", 0.01, 10, true);
        boolean(v["track"], "outputs.video.track", s.video.track);
        if (v["ghost"]) s.video.ghost = asString(c, v["ghost"], "outputs.video.ghost");
        if (v["quality"]) {
          s.video.quality = asString(c, v["quality"], "outputs.video.quality");
          if (s.video.quality != "fast" && s.video.quality != "high")
            fail(c, v["quality"], "outputs.video.quality", "expected fast or high, got '" + s.video.quality + "'");
        }
      }
    }
  }
  if (s.video.ghost != "none") {
    bool found = false;
    for (const auto& e : s.estimators) found |= e.name == s.video.ghost;
    if (!found) {
      if (root["outputs"] && root["outputs"]["video"] && root["outputs"]["video"].IsMap() && root["outputs"]["video"]["ghost"])
        fail(c, root["outputs"]["video"]["ghost"], "outputs.video.ghost",
             "estimator '" + s.video.ghost + "' does not run in this scenario (estimators)");
      s.video.ghost = s.estimators.back().name;  // the default's estimator is not run: pose the ghost by the last one
    }
  }
  const double steps = s.duration_s / s.timestep_s;
  if (steps < 1) fail(c, root["duration_s"], "duration_s", "shorter than one physics step");
  if (steps > 2e9) fail(c, root["duration_s"], "duration_s", "too many physics steps for this timestep");
}

// Applies "a.b.0.c=value" to the tree. Intermediate mappings are created as needed (validation then judges the keys).
void applySet(YAML::Node root, const std::string& arg, Ctx& c) {
  const auto eq = arg.find('=');
  if (eq == std::string::npos || eq == 0) throw ScenarioError("--set " + arg + ": expected key.path=value");
  const std::string path = arg.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(arg.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw ScenarioError("--set " + arg + ": the value is not valid YAML: " + e.msg);
  }
  std::vector<std::string> keys;
  for (size_t from = 0;;) {
    const size_t dot = path.find('.', from);
    const std::string k = path.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
    if (k.empty()) throw ScenarioError("--set " + arg + ": empty key in '" + path + "'");
    keys.push_back(k);
    if (dot == std::string::npos) break;
    from = dot + 1;
  }
  YAML::Node cur = root;
  std::string walked;
  for (size_t i = 0; i < keys.size(); ++i) {
    const std::string& k = keys[i];
    const bool last = i + 1 == keys.size();
    if (cur.IsSequence()) {
      const bool digits = k.size() <= 9 && k.find_first_not_of("0123456789") == std::string::npos;
      const size_t idx = digits ? std::stoul(k) : cur.size();
      if (!digits || idx >= cur.size())
        throw ScenarioError("--set " + arg + ": '" + walked + "' is a list of " + std::to_string(cur.size()) +
                            " items; '" + k + "' is not an index into it");
      if (last) {
        cur[idx] = value;
      } else {
        YAML::Node next = cur[idx];
        cur.reset(next);
      }
    } else {
      if (!cur.IsMap() && !cur.IsNull())
        throw ScenarioError("--set " + arg + ": '" + walked + "' is a single value, it has no key '" + k + "'");
      if (last) {
        cur[k] = value;
      } else {
        if (!cur[k]) cur[k] = YAML::Node(YAML::NodeType::Map);
        YAML::Node next = cur[k];
        cur.reset(next);
      }
    }
    walked = joinPath(walked, k);
  }
  c.sets.push_back({path, "--set " + arg, true});
}

// "estimators: [a, b]" is short for "estimators: { a: {}, b: {} }", and no estimators key for every estimator of the
// catalogue: a --set of one parameter or an --estimators selection needs the long form, which keeps the others.
void estimatorsAsMap(YAML::Node root) {
  const YAML::Node list = root["estimators"];
  if (!list) {
    YAML::Node map(YAML::NodeType::Map);
    for (const auto& e : estimatorCatalogue()) map[std::string(e.name)] = YAML::Node(YAML::NodeType::Map);
    root["estimators"] = map;
  } else if (list.IsSequence()) {
    YAML::Node map(YAML::NodeType::Map);
    for (size_t i = 0; i < list.size(); ++i)
      if (list[i].IsScalar()) map[list[i].Scalar()] = YAML::Node(YAML::NodeType::Map);
    if (map.size() == list.size()) root["estimators"] = map;
  }
}

// --estimators a,b: those estimators, in that order, each with its parameters from the file if it has any.
void selectEstimators(YAML::Node root, const std::string& list, Ctx& c) {
  const std::string label = "--estimators " + list;
  estimatorsAsMap(root);
  const YAML::Node old = root["estimators"];
  YAML::Node map(YAML::NodeType::Map);
  std::set<std::string> seen;
  for (size_t from = 0;;) {
    const size_t comma = list.find(',', from);
    std::string name = list.substr(from, comma == std::string::npos ? std::string::npos : comma - from);
    const auto a = name.find_first_not_of(" \t"), b = name.find_last_not_of(" \t");
    name = a == std::string::npos ? "" : name.substr(a, b - a + 1);
    if (name.empty()) throw ScenarioError(label + ": an empty estimator name (expected names separated by commas)");
    if (!seen.insert(name).second) throw ScenarioError(label + ": estimator '" + name + "' listed twice");
    YAML::Node params;
    if (old.IsMap())
      for (auto it = old.begin(); it != old.end(); ++it)
        if (it->first.IsScalar() && it->first.Scalar() == name) params = it->second;
    map[name] = params && !params.IsNull() ? params : YAML::Node(YAML::NodeType::Map);
    if (comma == std::string::npos) break;
    from = comma + 1;
  }
  root["estimators"] = map;
  c.sets.push_back({"estimators", label, false});
}

Scenario parse(const std::string& text, const std::string& source, const std::vector<std::string>& sets,
               const std::string& estimators) {
  Ctx c;
  c.file = source;
  YAML::Node root;
  try {
    root = YAML::Load(text);  // the first document
    // A second one is an error, found by the parser's events alone (stopped at its start: nothing of it is built).
    struct SecondDocument {
      YAML::Mark mark;
    };
    struct Counter : YAML::EventHandler {
      int docs = 0;
      void OnDocumentStart(const YAML::Mark& m) override {
        if (++docs == 2) throw SecondDocument{m};
      }
      void OnDocumentEnd() override {}
      void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
      void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
      void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
      void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
      void OnSequenceEnd() override {}
      void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
      void OnMapEnd() override {}
    } counter;
    std::istringstream in(text);
    YAML::Parser parser(in);
    try {
      while (parser.HandleNextDocument(counter)) {
      }
    } catch (const SecondDocument& d) {
      throw ScenarioError(source + ":" + std::to_string(d.mark.line + 1) +
                          ": a second YAML document starts here (a scenario file holds one; no '---' or '...' inside it)");
    }
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(source + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                        ": not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw ScenarioError(source + ": a scenario is a YAML mapping of keys (name, description, ...)");
  if (!estimators.empty()) selectEstimators(root, estimators, c);
  for (const auto& arg : sets) {
    // "setup: rig" is short for "setup: { kind: rig }"; a --set below setup needs the long form.
    if (arg.rfind("setup.", 0) == 0 && root["setup"] && root["setup"].IsScalar()) {
      YAML::Node kind = root["setup"];
      YAML::Node map(YAML::NodeType::Map);
      map["kind"] = kind;
      root["setup"] = map;
    }
    if (arg.rfind("estimators.", 0) == 0) estimatorsAsMap(root);
    applySet(root, arg, c);
  }
  Scenario s;
  s.source = source;
  parseRoot(c, root, s);
  if (!s.lang_given) s.lang = langFromEnvironment();
  if (s.firmware_mode == "pil")  // the sketch's ELF runs its own filters (app/pipeline/pil_run.h): those are the estimates
    s.estimators = {defaultSpec(*findEstimator("complementary")), defaultSpec(*findEstimator("madgwick")),
                    defaultSpec(*findEstimator("kalman"))};
  if (s.firmware_mode == "pil" && s.video.ghost != "none" && s.video.ghost != "madgwick" && s.video.ghost != "kalman")
    s.video.ghost = "complementary";
  return s;
}

}  // namespace

NumberParse parseInteger(const std::string& text, long long& out) {
  size_t i = 0;
  const bool negative = !text.empty() && text[0] == '-';
  if (!text.empty() && (text[0] == '-' || text[0] == '+')) i = 1;
  int base = 10;
  if (text.size() > i + 1 && text[i] == '0' && (text[i + 1] == 'x' || text[i + 1] == 'X')) base = 16;
  if (text.size() > i + 1 && text[i] == '0' && (text[i + 1] == 'b' || text[i + 1] == 'B')) base = 2;
  if (base != 10) i += 2;
  if (i >= text.size()) return NumberParse::Bad;
  unsigned long long v = 0;
  bool overflow = false;
  for (; i < text.size(); ++i) {
    const char ch = text[i];
    int d = -1;
    if (ch >= '0' && ch <= '9') d = ch - '0';
    else if (base == 16 && ch >= 'a' && ch <= 'f') d = ch - 'a' + 10;
    else if (base == 16 && ch >= 'A' && ch <= 'F') d = ch - 'A' + 10;
    if (d < 0 || d >= base) return NumberParse::Bad;
    if (v > (std::numeric_limits<unsigned long long>::max() - static_cast<unsigned>(d)) / static_cast<unsigned>(base))
      overflow = true;
    else
      v = v * static_cast<unsigned>(base) + static_cast<unsigned>(d);
  }
  const unsigned long long limit = static_cast<unsigned long long>(std::numeric_limits<long long>::max()) + (negative ? 1 : 0);
  if (overflow || v > limit) return NumberParse::Range;
  out = negative ? static_cast<long long>(0ULL - v) : static_cast<long long>(v);
  return NumberParse::Ok;
}

NumberParse parseNumber(const std::string& text, double& out) {
  size_t i = 0;
  if (!text.empty() && (text[0] == '-' || text[0] == '+')) i = 1;
  if (text.size() > i + 1 && text[i] == '0' && std::strchr("xXbB", text[i + 1])) {
    long long v = 0;
    const NumberParse r = parseInteger(text, v);
    if (r == NumberParse::Ok) out = static_cast<double>(v);
    return r;
  }
  // Decimal: digits with an optional point and an optional exponent, at least one digit before the exponent.
  size_t digits = 0, j = i;
  for (; j < text.size() && std::isdigit(static_cast<unsigned char>(text[j])); ++j) ++digits;
  if (j < text.size() && text[j] == '.')
    for (++j; j < text.size() && std::isdigit(static_cast<unsigned char>(text[j])); ++j) ++digits;
  if (digits == 0) return NumberParse::Bad;
  if (j < text.size() && (text[j] == 'e' || text[j] == 'E')) {
    ++j;
    if (j < text.size() && (text[j] == '-' || text[j] == '+')) ++j;
    size_t e = 0;
    for (; j < text.size() && std::isdigit(static_cast<unsigned char>(text[j])); ++j) ++e;
    if (e == 0) return NumberParse::Bad;
  }
  if (j != text.size()) return NumberParse::Bad;
  errno = 0;
  const double v = std::strtod(text.c_str(), nullptr);
  // ERANGE for an underflow (1e-320 is subnormal, 1e-400 rounds to 0) is a finite result and accepted; an overflow is not.
  if (!std::isfinite(v)) return NumberParse::Range;
  out = v;
  return NumberParse::Ok;
}

Scenario parseScenario(const std::string& text, const std::string& source, const std::vector<std::string>& sets,
                       const std::string& estimators) {
  try {
    return parse(text, source, sets, estimators);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source + ": " + e.what());
  }
}

std::string readScenarioFile(const std::string& path) {
  // A scenario is a regular file or a pipe (`run <(...)`) of at most 1 MiB; never a directory or a device (/dev/zero).
  const size_t kMax = 1 << 20;
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw ScenarioError(path + ": cannot read scenario file: " + std::strerror(errno));
  if (S_ISDIR(st.st_mode))
    throw ScenarioError(path + ": is a directory, not a scenario file (e.g. scenarios/spin_36dps.yaml; `list` shows them)");
  if (!S_ISREG(st.st_mode) && !S_ISFIFO(st.st_mode))
    throw ScenarioError(path + ": not a regular file (a scenario is a YAML file)");
  if (S_ISREG(st.st_mode) && static_cast<unsigned long long>(st.st_size) > kMax)
    throw ScenarioError(path + ": " + std::to_string(st.st_size) + " bytes; a scenario file is at most 1 MiB of YAML");
  int fd = -1;
  while ((fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC)) < 0 && errno == EINTR)  // a FIFO's open waits for a writer
    if (stopRequested()) throw Interrupted("interrupted");
  if (fd < 0) throw ScenarioError(path + ": cannot read scenario file: " + std::strerror(errno));
  std::string text;
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof(buf));
    if (n < 0 && errno == EINTR) {
      if (stopRequested()) {
        ::close(fd);
        throw Interrupted("interrupted");
      }
      continue;
    }
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      throw ScenarioError(path + ": error reading scenario file: " + std::strerror(err));
    }
    if (n == 0) break;
    text.append(buf, static_cast<size_t>(n));
    if (text.size() > kMax) {
      ::close(fd);
      throw ScenarioError(path + ": more than 1 MiB; a scenario file is at most 1 MiB of YAML");
    }
  }
  ::close(fd);
  return text;
}

Scenario loadScenario(const std::string& path, const std::vector<std::string>& sets, const std::string& estimators) {
  return parseScenario(readScenarioFile(path), path, sets, estimators);
}

std::vector<Segment> Scenario::segments() const {
  std::vector<Segment> out;
  for (const auto& m : motion) {
    Segment seg;
    seg.duration = m.duration_s;
    seg.freq_hz = m.freq_hz;
    const PieceKind kind = m.kind == "move"   ? PieceKind::Move
                           : m.kind == "rate" ? PieceKind::Rate
                           : m.kind == "sine" ? PieceKind::Sine
                           : m.kind == "free" ? PieceKind::Free
                                              : PieceKind::Hold;
    for (const auto& v : m.values) seg.commands.push_back({v.joint, kind, v.si});
    for (const auto& j : m.free) seg.commands.push_back({j, PieceKind::Free, 0});
    seg.pose = m.track;
    seg.pose_from = m.from_s;
    out.push_back(seg);
  }
  return out;
}

std::vector<std::string> Scenario::velocityJoints() const {
  std::vector<std::string> out;
  for (const auto& c : control)
    if (c.second == "velocity") out.push_back(c.first);
  return out;
}

double Scenario::motionDuration() const {
  double t = 0;
  for (const auto& m : motion) t += m.duration_s;
  return t;
}

double Scenario::temperatureAt(double t) const {
  const double f = std::clamp(t / duration_s, 0.0, 1.0);
  return temp_start_c + (temp_end_c - temp_start_c) * f;
}

std::string toYaml(const Scenario& s) {
  YAML::Emitter e;
  e.SetDoublePrecision(12);
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << s.name;
  e << YAML::Key << "description" << YAML::Value << s.description;
  e << YAML::Key << "duration_s" << YAML::Value << s.duration_s;
  e << YAML::Key << "seed" << YAML::Value << s.seed;
  e << YAML::Key << "setup" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "kind" << YAML::Value << s.setup;
  if (s.setup == "wedge") e << YAML::Key << "wedge_deg" << YAML::Value << s.wedge_deg;
  const SetupInfo& info = *findSetup(s.setup);
  if (!info.joints.empty()) {
    e << YAML::Key << "start" << YAML::Value << YAML::Flow << YAML::BeginMap;
    for (const auto& j : info.joints) {
      JointValue v{std::string(j.name) + (j.hinge ? "_deg" : "_m"), j.name, 0, 0};
      for (const auto& sv : s.start)
        if (sv.joint == j.name) v = sv;
      e << YAML::Key << v.key << YAML::Value << v.value;
    }
    e << YAML::EndMap;
    e << YAML::Key << "locked" << YAML::Value << YAML::Flow << s.locked;
    e << YAML::Key << "control" << YAML::Value << YAML::Flow << YAML::BeginMap;
    for (const auto& c : s.control) e << YAML::Key << c.first << YAML::Value << c.second;
    e << YAML::EndMap;
  }
  e << YAML::EndMap;
  e << YAML::Key << "temperature" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "start_c" << YAML::Value
    << s.temp_start_c << YAML::Key << "end_c" << YAML::Value << s.temp_end_c << YAML::EndMap;
  e << YAML::Key << "physics" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "timestep_s" << YAML::Value
    << s.timestep_s << YAML::Key << "blend_s" << YAML::Value << s.blend_s << YAML::EndMap;
  e << YAML::Key << "motion" << YAML::Value << YAML::BeginSeq;
  for (const auto& m : s.motion) {
    e << YAML::Flow << YAML::BeginMap;
    if (m.kind == "hold") {
      e << YAML::Key << "hold_s" << YAML::Value << m.duration_s;
    } else {
      e << YAML::Key << m.kind << YAML::Value;
      if (m.kind == "hand") {
        const HandMotionSpec& h = m.hand;
        e << YAML::Flow << YAML::BeginMap << YAML::Key << "rate_rms_dps" << YAML::Value << h.rate_rms_dps << YAML::Key
          << "acc_rms_g" << YAML::Value << h.acc_rms_g << YAML::Key << "bandwidth_hz" << YAML::Value << h.bandwidth_hz
          << YAML::Key << "rest_every_s" << YAML::Value << h.rest_every_s << YAML::Key << "rest_s" << YAML::Value << h.rest_s
          << YAML::Key << "taps_per_s" << YAML::Value << h.taps_per_s << YAML::Key << "tap_g" << YAML::Value << h.tap_g
          << YAML::Key << "vibration_hz" << YAML::Value << h.vibration_hz << YAML::Key << "vibration_g" << YAML::Value
          << h.vibration_g << YAML::Key << "motion_seed" << YAML::Value << h.motion_seed << YAML::EndMap;
      } else if (m.kind == "trajectory") {
        const TrajectorySpec& t = m.trajectory;
        e << YAML::Flow << YAML::BeginMap << YAML::Key << "file" << YAML::Value << t.file << YAML::Key << "from_s"
          << YAML::Value << m.from_s << YAML::Key << "cutoff_hz" << YAML::Value << t.cutoff_hz << YAML::Key << "frame"
          << YAML::Value << t.frame << YAML::Key << "lever_arm_m" << YAML::Value << YAML::Flow
          << std::vector<double>(t.lever_arm_m.begin(), t.lever_arm_m.end()) << YAML::EndMap;
      } else if (m.kind == "free") {
        e << YAML::Flow << m.free;
      } else {
        e << YAML::Flow << YAML::BeginMap;
        for (const auto& v : m.values) e << YAML::Key << v.key << YAML::Value << v.value;
        e << YAML::EndMap;
      }
      if (m.kind == "sine") e << YAML::Key << "freq_hz" << YAML::Value << m.freq_hz;
      e << YAML::Key << "for_s" << YAML::Value << m.duration_s;
    }
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "chip" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "variant" << YAML::Value << s.chip_variant;
  e << YAML::Key << "address" << YAML::Value << YAML::Hex << s.chip_address << YAML::Dec;
  e << YAML::Key << "clock_ppm" << YAML::Value << s.clock_ppm;
  e << YAML::Key << "errors" << YAML::Value << YAML::BeginMap;
  for (const auto& kv : s.chip_errors) e << YAML::Key << kv.first << YAML::Value << kv.second;
  e << YAML::EndMap << YAML::EndMap;
  e << YAML::Key << "firmware" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "preset" << YAML::Value << s.firmware_preset;
  e << YAML::Key << "address" << YAML::Value << YAML::Hex << s.firmware_address << YAML::Dec;
  e << YAML::Key << "registers" << YAML::Value << YAML::Flow << YAML::BeginMap;
  for (const auto& kv : s.registers) e << YAML::Key << kv.first << YAML::Value << YAML::Hex << kv.second << YAML::Dec;
  e << YAML::EndMap;
  e << YAML::Key << "loop_hz" << YAML::Value << s.loop_hz;
  e << YAML::Key << "clock" << YAML::Value << loopClockName(s.clock);
  e << YAML::Key << "calibration_samples" << YAML::Value << s.calibration_samples;
  e << YAML::Key << "calibrate_accel" << YAML::Value << s.calibrate_accel;
  e << YAML::Key << "loop_cost_us" << YAML::Value << s.loop_cost_us;
  e << YAML::Key << "boot_s" << YAML::Value << s.boot_s;
  e << YAML::Key << "mode" << YAML::Value << s.firmware_mode;
  e << YAML::Key << "serial_every" << YAML::Value << s.serial_every;
  e << YAML::Key << "press" << YAML::Value << YAML::BeginSeq;
  for (const auto& p : s.presses)
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "pin" << YAML::Value << p.pin << YAML::Key << "at_s" << YAML::Value
      << p.at_s << YAML::Key << "hold_s" << YAML::Value << p.hold_s << YAML::EndMap;
  e << YAML::EndSeq;
  e << YAML::EndMap;
  e << YAML::Key << "estimators" << YAML::Value << YAML::BeginMap;
  for (const auto& est : s.estimators) {
    e << YAML::Key << est.name << YAML::Value << YAML::Flow << YAML::BeginMap;
    const EstimatorInfo* info = findEstimator(est.name);
    for (size_t i = 0; i < est.params.size(); ++i) {
      e << YAML::Key << est.params[i].first << YAML::Value;
      if (info->params[i].is_bool)
        e << (est.params[i].second != 0);
      else if (info->params[i].is_int)
        e << static_cast<long long>(est.params[i].second);
      else
        e << est.params[i].second;
    }
    e << YAML::EndMap;
  }
  e << YAML::EndMap;
  e << YAML::Key << "outputs" << YAML::Value << YAML::BeginMap << YAML::Key << "truth_every" << YAML::Value
    << s.truth_every << YAML::Key << "lang" << YAML::Value << langName(s.lang) << YAML::Key << "plots" << YAML::Value << s.plots << YAML::Key << "report" << YAML::Value << s.report;
  e << YAML::Key << "video" << YAML::Value << YAML::Flow << YAML::BeginMap;
  e << YAML::Key << "enabled" << YAML::Value << s.video.enabled << YAML::Key << "width" << YAML::Value << s.video.width
    << YAML::Key << "height" << YAML::Value << s.video.height << YAML::Key << "fps" << YAML::Value << s.video.fps
    << YAML::Key << "camera" << YAML::Value << s.video.camera << YAML::Key << "azimuth_deg" << YAML::Value
    << s.video.azimuth_deg << YAML::Key << "elevation_deg" << YAML::Value << s.video.elevation_deg << YAML::Key
    << "distance_m" << YAML::Value << s.video.distance_m << YAML::Key << "track" << YAML::Value << s.video.track
    << YAML::Key << "ghost" << YAML::Value << s.video.ghost << YAML::Key << "quality" << YAML::Value << s.video.quality;
  e << YAML::EndMap << YAML::EndMap;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace imubench
