// setup: and motion: of a scenario: joints named with their units (roll_deg, yaw_rpm, x_m), checked against the setup's
// joints, its locks and what the servos can follow; the synthetic hand motion's keys as a table.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "app/config/scenario_parse.h"
#include "app/config/schema.h"
#include "sim/attitude.h"

namespace imubench {

const std::vector<Field<HandMotionSpec>>& handRows() {
  using H = HandMotionSpec;
  static const std::vector<Field<H>> rows = {
      number("rate_rms_dps", &H::rate_rms_dps, 0, 2000, "RMS angular rate of the wandering attitude [deg/s]"),
      number("acc_rms_g", &H::acc_rms_g, 0, 10, "RMS acceleration of the wandering position [g]"),
      number("bandwidth_hz", &H::bandwidth_hz, 0.1, 20, "bandwidth of the wandering motion [Hz]"),
      number("rest_every_s", &H::rest_every_s, 0, 3600, "a rest every this many seconds (0: none)"),
      number("rest_s", &H::rest_s, 0.5, 3600, "each rest's length [s]"),
      number("taps_per_s", &H::taps_per_s, 0, 10, "mean rate of taps (shocks) [1/s]"),
      number("tap_g", &H::tap_g, 0, 16, "a tap's peak acceleration [g]"),
      number("vibration_hz", &H::vibration_hz, 0, 500, "frequency of a steady vibration (0: none) [Hz]"),
      number("vibration_g", &H::vibration_g, 0, 16, "its acceleration amplitude [g]"),
      integer("motion_seed", &H::motion_seed, 0, 4294967295LL, "the motion's own seed (the chip's is `seed`)"),
  };
  return rows;
}

namespace {

constexpr int kWedgeAngles[] = {45, 60, 75, 90};

const SetupJoint* findJoint(const SetupInfo& s, const std::string& name) {
  for (const auto& j : s.joints)
    if (name == j.name) return &j;
  return nullptr;
}

std::string jointList(const SetupInfo& s) {
  std::string out;
  for (const auto& j : s.joints) out += (out.empty() ? "" : ", ") + std::string(j.name);
  return out.empty() ? msgText("none", "aucune") : out;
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
  if (map.size() == 0)
    fail(c, map, path,
         msgText("names no joint (joints of setup '", "ne nomme aucune articulation (articulations du montage « ") +
             std::string(setup.name) + msgText("': ", " » : ") + jointList(setup) + ")");
  std::vector<JointValue> out;
  std::set<std::string> seen;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string key = it->first.Scalar();
    const std::string kp = joinPath(path, key);
    const auto us = key.rfind('_');
    std::string expected;
    for (const auto& u : units) expected += (expected.empty() ? "" : ", ") + std::string(u.suffix);
    if (us == std::string::npos)
      fail(c, it->first, kp,
           msgText("expected <joint>_<unit> (units: ", "forme attendue : <articulation>_<unité> (unités : ") +
               expected + ")");
    const std::string joint = key.substr(0, us), unit = key.substr(us + 1);
    const SetupJoint* sj = findJoint(setup, joint);
    if (!sj)
      fail(c, it->first, kp,
           msgText("setup '", "le montage « ") + std::string(setup.name) +
               msgText("' has no joint '", " » n'a pas d'articulation « ") + joint +
               msgText("' (joints: ", " » (articulations : ") + jointList(setup) + ")");
    const Unit* found = nullptr;
    for (const auto& u : units)
      if (unit == u.suffix && u.hinge == sj->hinge) found = &u;
    if (!found) {
      std::string ok;
      for (const auto& u : units)
        if (u.hinge == sj->hinge) ok += (ok.empty() ? "" : ", ") + std::string(u.suffix);
      fail(c, it->first, kp,
           msgText("unit '", "l'unité « ") + unit +
               (sj->hinge
                    ? msgText("' does not fit hinge joint '", " » ne convient pas à l'articulation pivot « ")
                    : msgText("' does not fit slide joint '", " » ne convient pas à l'articulation glissière « ")) +
               joint + msgText("' (use ", " » (utilisez ") + ok + ")");
    }
    if (!seen.insert(joint).second)
      fail(c, it->first, kp,
           msgText("joint '", "l'articulation « ") + joint + msgText("' given twice", " » est donnée deux fois"));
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
  if (!list.IsSequence())
    fail(c, list, path,
         msgText("expected a list of joint names, got ", "une liste de noms d'articulations est attendue, pas ") +
             describe(list));
  std::vector<std::string> out;
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string ip = joinPath(path, std::to_string(i));
    const std::string name = asString(c, list[i], ip);
    if (!findJoint(setup, name))
      fail(c, list[i], ip,
           msgText("setup '", "le montage « ") + std::string(setup.name) +
               msgText("' has no joint '", " » n'a pas d'articulation « ") + name +
               msgText("' (joints: ", " » (articulations : ") + jointList(setup) + ")");
    if (only && std::find(only->begin(), only->end(), name) == only->end())
      fail(c, list[i], ip,
           msgText("joint '", "l'articulation « ") + name +
               msgText("' cannot be locked on setup '", " » ne peut pas être bloquée sur le montage « ") +
               std::string(setup.name) + msgText("'", " »"));
    if (std::find(out.begin(), out.end(), name) != out.end())
      fail(c, list[i], ip,
           msgText("joint '", "l'articulation « ") + name + msgText("' listed twice", " » figure deux fois"));
    out.push_back(name);
  }
  return out;
}

// { trajectory: { file: F, from_s: 0, cutoff_hz: 15, frame: nwu, lever_arm_m: [x, y, z] }, for_s: S }: the file is read
// here (errors name it, its line and column), relative to the scenario file's folder; for_s defaults to the rest of it.
MotionSpec parseTrajectory(const Ctx& c, const YAML::Node& n, const std::string& path) {
  checkKeys(c, n, path, {"trajectory", "for_s"});
  const std::string kp = joinPath(path, "trajectory");
  const YAML::Node t = requireMap(c, n["trajectory"], kp);
  checkKeys(c, t, kp, {"file", "from_s", "cutoff_hz", "frame", "lever_arm_m"});
  MotionSpec m;
  m.kind = MotionKind::trajectory;
  const YAML::Node file = required(c, t, "file", kp);
  if (!file.IsScalar() || file.Scalar().empty())
    fail(c, file, joinPath(kp, "file"), msgText("expected a file name", "un nom de fichier est attendu"));
  std::string f = file.Scalar();
  if (f[0] != '/') {
    const size_t slash = c.file.rfind('/');
    f = (slash == std::string::npos ? std::string(".") : c.file.substr(0, slash)) + "/" + f;
  }
  m.trajectory.file = f;
  if (t["cutoff_hz"]) m.trajectory.cutoff_hz = asNumber(c, t["cutoff_hz"], joinPath(kp, "cutoff_hz"), 0, 1000);
  if (const YAML::Node fr = t["frame"]) {
    if (!fr.IsScalar() || (fr.Scalar() != "nwu" && fr.Scalar() != "enu"))
      fail(c, fr, joinPath(kp, "frame"),
           msgText("expected nwu (the bench's frame) or enu (east-north-up), got ",
                   "nwu (le repère du banc) ou enu (est-nord-haut) est attendu, pas ") +
               describe(fr));
    m.trajectory.frame = fr.Scalar();
  }
  if (const YAML::Node l = t["lever_arm_m"]) {
    if (!l.IsSequence() || l.size() != 3)
      fail(c, l, joinPath(kp, "lever_arm_m"),
           msgText("expected [x, y, z] in metres", "[x, y, z] en mètres est attendu"));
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
  if (!(m.duration_s > 0))
    fail(c, n["trajectory"], kp,
         msgText("nothing of the file is left after from_s", "il ne reste rien du fichier après from_s"));
  return m;
}

MotionSpec parseHandMotion(const Ctx& c, const YAML::Node& n, const std::string& path) {
  checkKeys(c, n, path, {"hand", "for_s"});
  const std::string kp = joinPath(path, "hand");
  MotionSpec m;
  m.kind = MotionKind::hand;
  m.duration_s = asNumber(c, required(c, n, "for_s", path), joinPath(path, "for_s"), 2, 86400);
  HandMotionSpec& s = m.hand;
  s.duration_s = m.duration_s;
  parseRows(c, handRows(), n["hand"], kp, s);
  const YAML::Node h = n["hand"];
  if (s.rest_every_s > 0 && s.rest_every_s <= s.rest_s + 1)
    fail(c, h["rest_every_s"] ? h["rest_every_s"] : h, joinPath(kp, "rest_every_s"),
         msgText("a rest every rest_every_s must leave time to move: more than rest_s + 1 s",
                 "une pause toutes les rest_every_s doit laisser le temps de bouger : plus de rest_s + 1 s"));
  m.track = makeHandMotion(s, &m.hand_info);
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
        fail(c, n, path,
             msgText(
                 "a segment is one of hold_s, move, rate, sine, free, trajectory, hand; this one has ",
                 "un segment est d'un seul type parmi hold_s, move, rate, sine, free, trajectory, hand ; celui-ci a ") +
                 kind + msgText(" and ", " et ") + k);
      kind = k;
    }
  if (kind.empty())
    fail(c, n, path,
         msgText("a segment needs one of hold_s, move, rate, sine, free, trajectory, hand",
                 "un segment demande l'un de hold_s, move, rate, sine, free, trajectory, hand"));
  const bool hand = setup.kind == SetupKind::hand;
  if (hand && kind != "hold_s" && kind != "trajectory" && kind != "hand")
    fail(c, n[kind], joinPath(path, kind),
         msgText("the hand setup has no joints: its segments are hold_s, trajectory and hand",
                 "le montage hand n'a pas d'articulation : ses segments sont hold_s, trajectory et hand"));
  if (!hand && (kind == "trajectory" || kind == "hand"))
    fail(c, n[kind], joinPath(path, kind),
         msgText("a ", "un segment ") + kind +
             msgText(" segment is a pose to follow: only the hand setup follows one",
                     " est une pose à suivre : seul le montage hand en suit une"));
  MotionSpec m;
  const double kMaxDuration = 1e6;
  if (kind == "hold_s") {
    checkKeys(c, n, path, {"hold_s"});
    m.kind = MotionKind::hold;
    m.duration_s = asNumber(c, n["hold_s"], joinPath(path, "hold_s"), 0, kMaxDuration, true);
    return m;
  }
  if (kind == "trajectory") return parseTrajectory(c, n, path);
  if (kind == "hand") return parseHandMotion(c, n, path);
  if (kind == "sine")
    checkKeys(c, n, path, {"sine", "freq_hz", "for_s", "fade_s"});
  else
    checkKeys(c, n, path, {kind, "for_s"});
  m.duration_s = asNumber(c, required(c, n, "for_s", path), joinPath(path, "for_s"), 0, kMaxDuration, true);
  const std::string kp = joinPath(path, kind);
  m.kind = kind == "move" ? MotionKind::move : kind == "rate" ? MotionKind::rate : kind == "sine" ? MotionKind::sine : MotionKind::free;
  if (kind == "move") m.values = jointValues(c, n["move"], kp, setup, kPositionUnits, 3600, 0.4);
  if (kind == "rate") m.values = jointValues(c, n["rate"], kp, setup, kRateUnits, 10000, 5);
  if (kind == "sine") {
    m.values = jointValues(c, n["sine"], kp, setup, kPositionUnits, 180, 0.25);
    m.freq_hz = asNumber(c, required(c, n, "freq_hz", path), joinPath(path, "freq_hz"), 0, 100, true);
    // The fade in and out: a quarter period by default (every crest at full amplitude), longer on request; never a
    // velocity step (0 is refused) and never more than half the segment.
    m.fade_s = n["fade_s"] ? asNumber(c, n["fade_s"], joinPath(path, "fade_s"), 0, m.duration_s / 2, true)
                           : defaultSineFade(m.freq_hz, m.duration_s);
  }
  if (kind == "free") m.free = jointNames(c, n["free"], kp, setup);
  return m;
}

}  // namespace

void parseSetup(const Ctx& c, const YAML::Node& n, const std::string&, Scenario& s) {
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
    for (const auto& st : setups()) list += (list.empty() ? "" : ", ") + std::string(st.name);
    fail(c, n.IsScalar() ? n : n["kind"], n.IsScalar() ? "setup" : "setup.kind",
         msgText("unknown setup '", "montage inconnu « ") + kind + msgText("' (expected one of: ", " » (au choix : ") +
             list + ")");
  }
  s.setup = info->kind;
  for (const auto& j : info->joints)
    s.control.emplace_back(j.name, std::find(info->default_velocity.begin(), info->default_velocity.end(), j.name) !=
                                           info->default_velocity.end()
                                       ? JointControl::velocity
                                       : JointControl::position);
  if (info->kind == SetupKind::wedge) {
    if (!map || !map["wedge_deg"])
      fail(c, n, "setup.wedge_deg",
           msgText("missing: setup 'wedge' needs wedge_deg (45, 60, 75 or 90)",
                   "manquante : le montage wedge demande wedge_deg (45, 60, 75 ou 90)"));
  }
  if (!map) return;
  if (const YAML::Node w = map["wedge_deg"]) {
    if (info->kind != SetupKind::wedge)
      fail(c, w, "setup.wedge_deg",
           msgText("only setup 'wedge' has a wedge angle", "seul le montage wedge a un angle de cale"));
    const long long deg = asInteger(c, w, "setup.wedge_deg", 0, 90);
    if (std::find(std::begin(kWedgeAngles), std::end(kWedgeAngles), deg) == std::end(kWedgeAngles))
      fail(c, w, "setup.wedge_deg",
           msgText("the wedges have faces at 45, 60, 75 and 90 degrees, not ",
                   "les cales ont des faces à 45, 60, 75 et 90 degrés, pas ") +
               w.Scalar());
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
      if (!seen.insert(joint).second) fail(c, it->first, kp, msgText("duplicate key", "clé en double"));
      if (!findJoint(*info, joint))
        fail(c, it->first, kp,
             msgText("setup '", "le montage « ") + kind + msgText("' has no joint '", " » n'a pas d'articulation « ") +
                 joint + msgText("' (joints: ", " » (articulations : ") + jointList(*info) + ")");
      const JointControl mode = static_cast<JointControl>(asChoice(c, it->second, kp, {"position", "velocity"}));
      for (auto& pc : s.control)
        if (pc.first == joint) pc.second = mode;
    }
  }
}

void parseMotion(const Ctx& c, const YAML::Node& n, const std::string&, Scenario& s) {
  const YAML::Node& motion = n;
  const SetupInfo& setup = setupInfo(s.setup);
  if (!motion.IsSequence())
    fail(c, motion, "motion",
         msgText("expected a list of segments, got ", "une liste de segments est attendue, pas ") + describe(motion));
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
      if (m.kind == MotionKind::move && !unknown.count(v.joint)) {
        peak = 1.875 * std::fabs(v.si - planned[v.joint]) / m.duration_s;  // minimum jerk: 15/8 of the mean speed
        std::snprintf(buf, sizeof(buf),
                      msgText("this move's speed peaks at %.6g %s (15/8 of %.6g %s in %.4g s)",
                              "la vitesse de ce segment move culmine à %.6g %s (15/8 de %.6g %s en %.4g s)"),
                      peak * unit, slide ? "m/s" : "deg/s", std::fabs(v.si - planned[v.joint]) * unit,
                      slide ? "m" : "deg", m.duration_s);
        char need[64];
        std::snprintf(need, sizeof(need), msgText("; give it for_s >= %.3g", " ; donnez-lui for_s >= %.3g"),
                      1.875 * std::fabs(v.si - planned[v.joint]) / limit);
        how = need;
      }
      if (m.kind == MotionKind::sine) {
        const double k = sinePeaks(m.freq_hz, m.duration_s, m.fade_s).speed;  // the fades' own peak (1.29 at T/4)
        peak = std::fabs(v.si) * 2 * kPi * m.freq_hz * k;
        std::snprintf(
            buf, sizeof(buf),
            msgText("this sine's speed peaks at %.6g %s (amplitude x 2 pi f x %.3f in its fades)",
                    "la vitesse de ce segment sine culmine à %.6g %s (amplitude x 2 pi f x %.3f dans ses fondus)"),
            peak * unit, slide ? "m/s" : "deg/s", k);
        how = msgText("; lower its amplitude or frequency, or give it a longer fade_s",
                      " ; baissez son amplitude ou sa fréquence, ou donnez-lui un fade_s plus long");
      }
      if (peak > limit * (1 + 1e-9))
        fail(c, motion[i][motionKindName(m.kind)][v.key],
             "motion." + std::to_string(i) + "." + motionKindName(m.kind) + "." + v.key,
             std::string(buf) + msgText(", above the ", ", au-delà des ") + (slide ? "5 m/s" : "10000 deg/s") +
                 msgText(" the servos follow", " que suivent les asservissements") + how);
      if (m.kind == MotionKind::move) planned[v.joint] = v.si, unknown.erase(v.joint);
      if (m.kind == MotionKind::rate) planned[v.joint] += v.si * m.duration_s;
    }
    for (const auto& j : m.free) unknown.insert(j);
    auto moves = [&](const std::string& j) {
      for (const auto& v : m.values)
        if (v.joint == j) return true;
      return std::find(m.free.begin(), m.free.end(), j) != m.free.end();
    };
    for (const auto& l : s.locked)
      if (moves(l))
        fail(c, motion[i], "motion." + std::to_string(i),
             msgText("joint '", "l'articulation « ") + l +
                 msgText("' is locked (setup.locked)", " » est bloquée (setup.locked)"));
    s.motion.push_back(m);
  }
}

void emitSetup(YAML::Emitter& e, const Scenario& s) {
  e << YAML::BeginMap;
  e << YAML::Key << "kind" << YAML::Value << setupName(s.setup);
  if (s.setup == SetupKind::wedge) e << YAML::Key << "wedge_deg" << YAML::Value << s.wedge_deg;
  const SetupInfo& info = setupInfo(s.setup);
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
    for (const auto& c : s.control)
      e << YAML::Key << c.first << YAML::Value << (c.second == JointControl::velocity ? "velocity" : "position");
    e << YAML::EndMap;
  }
  e << YAML::EndMap;
}

void emitMotion(YAML::Emitter& e, const Scenario& s) {
  e << YAML::BeginSeq;
  for (const auto& m : s.motion) {
    e << YAML::Flow << YAML::BeginMap;
    if (m.kind == MotionKind::hold) {
      e << YAML::Key << "hold_s" << YAML::Value << m.duration_s;
    } else {
      e << YAML::Key << motionKindName(m.kind) << YAML::Value;
      if (m.kind == MotionKind::hand) {
        e << YAML::Flow << YAML::BeginMap;
        emitRows(e, handRows(), m.hand);
        e << YAML::EndMap;
      } else if (m.kind == MotionKind::trajectory) {
        const TrajectorySpec& t = m.trajectory;
        e << YAML::Flow << YAML::BeginMap << YAML::Key << "file" << YAML::Value << t.file << YAML::Key << "from_s"
          << YAML::Value << m.from_s << YAML::Key << "cutoff_hz" << YAML::Value << t.cutoff_hz << YAML::Key << "frame"
          << YAML::Value << t.frame << YAML::Key << "lever_arm_m" << YAML::Value << YAML::Flow
          << std::vector<double>(t.lever_arm_m.begin(), t.lever_arm_m.end()) << YAML::EndMap;
      } else if (m.kind == MotionKind::free) {
        e << YAML::Flow << m.free;
      } else {
        e << YAML::Flow << YAML::BeginMap;
        for (const auto& v : m.values) e << YAML::Key << v.key << YAML::Value << v.value;
        e << YAML::EndMap;
      }
      if (m.kind == MotionKind::sine)
        e << YAML::Key << "freq_hz" << YAML::Value << m.freq_hz << YAML::Key << "fade_s" << YAML::Value << m.fade_s;
      e << YAML::Key << "for_s" << YAML::Value << m.duration_s;
    }
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
}

}  // namespace imubench
