#include "app/config/scenario.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <sstream>

#include "app/config/scenario_parse.h"
#include "app/util/run_dir.h"
#include "estimators/lsm6ds3_driver.h"
#include "sensors/chip_errors.h"

namespace imubench {

const std::vector<SetupInfo>& setups() {
  static const std::vector<SetupInfo> kSetups = {
      {SetupKind::rig, "rig", "rig.xml", {{"yaw", true}, {"roll", true}, {"pitch", true}}, {"roll"}, {}},
      {SetupKind::table, "table", "table.xml", {{"x", false}, {"y", false}, {"yaw", true}}, {}, {}},
      {SetupKind::wedge, "wedge", "wedge.xml", {}, {}, {}},
      {SetupKind::motor_bench, "motor_bench", "motor_bench.xml", {{"yaw", true}}, {}, {"yaw"}},
      {SetupKind::hand, "hand", "hand.xml", {}, {}, {}},
  };
  return kSetups;
}

const SetupInfo* findSetup(const std::string& name) {
  for (const auto& s : setups())
    if (name == s.name) return &s;
  return nullptr;
}

const SetupInfo& setupInfo(SetupKind kind) { return setups().at(static_cast<size_t>(kind)); }
const char* setupName(SetupKind kind) { return setupInfo(kind).name; }

const char* motionKindName(MotionKind kind) {
  static const char* const names[] = {"hold", "move", "rate", "sine", "free", "trajectory", "hand"};
  return names[static_cast<int>(kind)];
}

const std::vector<std::pair<std::string, std::vector<std::pair<std::string, int>>>>& registerPresets() {
  // The rig's sketch (course annex) is the firmware library's default settings: 416 Hz, +-16 g, +-2000 dps, IF_INC + BLE,
  // anti-alias from BW_XL (400 Hz). In the order begin() writes them (CTRL3_C first).
  const Lsm6ds3Settings& r = lsm6ds3DefaultSettings;
  static const std::vector<std::pair<std::string, std::vector<std::pair<std::string, int>>>> presets = {
      {"rig_sketch",
       {{"CTRL3_C", r.ctrl3_c}, {"CTRL1_XL", r.ctrl1_xl}, {"CTRL2_G", r.ctrl2_g}, {"CTRL4_C", r.ctrl4_c},
        {"CTRL5_C", r.ctrl5_c}, {"CTRL6_C", r.ctrl6_c}, {"CTRL7_G", r.ctrl7_g}, {"CTRL8_XL", r.ctrl8_xl},
        {"CTRL9_XL", r.ctrl9_xl}, {"CTRL10_C", r.ctrl10_c}, {"ORIENT_CFG_G", r.orient_cfg_g}}},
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

ChipParams Scenario::chipParams() const {
  ChipParams p;
  p.trc = chip_variant == ChipVariant::lsm6ds3trc;
  p.clock_ppm = clock_ppm;
  for (const auto& k : chipErrorKeys()) setChipError(p, k, chipError(k.key));
  return p;
}

namespace {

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
      throw ScenarioError(
          source + ":" + std::to_string(d.mark.line + 1) +
          msgText(": a second YAML document starts here (a scenario file holds one; no '---' or '...' "
                  "inside it)",
                  ": un second document YAML commence ici (un fichier de scénario n'en contient qu'un ; "
                  "pas de « --- » ni de « ... » à l'intérieur)"));
    }
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(source + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                        msgText(": not valid YAML: ", ": YAML invalide : ") + e.msg);
  }
  if (!root.IsMap())
    throw ScenarioError(source + msgText(": a scenario is a YAML mapping of keys (name, description, ...)",
                                         ": un scénario est un dictionnaire YAML de clés (name, "
                                         "description, ...)"));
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
  checkCommandLine(c);
  Scenario s;
  s.source = source;
  parseRoot(c, root, s);
  if (!s.lang_given) s.lang = langFromEnvironment();
  // The example sketch's ELF runs its own filters (app/pipeline/pil_run.h): those are the estimates. A student's sketch
  // has none of the bench's: what it prints is scored (outputs.serial.angles).
  if (s.firmware_mode == FirmwareMode::pil && s.sketch.empty()) {
    // The example sketch keeps its own rate, calibration time and print rate unless the scenario names them.
    const YAML::Node& croot = root;  // const: looking a key up adds nothing to the document
    const YAML::Node fw = croot["firmware"];
    auto given = [&](const char* key) { return fw && fw.IsMap() && fw[key]; };
    if (!given("loop_hz")) s.loop_hz = kExampleSketchLoopHz;
    if (!given("calibration_samples")) s.calibration_samples = kExampleSketchCalibrationSamples;
    if (!given("serial_every")) s.serial_every = kExampleSketchSerialEvery;
    s.estimators = exampleSketchEstimators(s.madgwick_fixed_step);
  }
  if (!s.sketch.empty()) {
    s.estimators.clear();
    s.video.ghost = "none";
  } else if (s.estimators_none) {
    throw ScenarioError(source +
                        msgText(": key 'estimators': none is for a student's sketch (firmware.sketch), which "
                                "prints its own estimates; name the bench's estimators to run",
                                ": clé 'estimators' : none est réservé au sketch d'un élève (firmware.sketch), "
                                "qui imprime ses propres estimations ; nommez les estimateurs du banc à faire "
                                "tourner"));
  }
  s.estimators_none = false;
  // The example sketch's ghost: one of its own estimators (else its first).
  const EstimatorInfo* ghost = findEstimator(s.video.ghost);
  if (s.firmware_mode == FirmwareMode::pil && s.sketch.empty() && s.video.ghost != "none" &&
      !(ghost && ghost->in_example_sketch))
    s.video.ghost = s.estimators.front().name;
  return s;
}

}  // namespace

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
  if (::stat(path.c_str(), &st) != 0)
    throw ScenarioError(path +
                        msgText(": cannot read scenario file: ", ": impossible de lire le fichier de scénario : ") +
                        std::strerror(errno));
  if (S_ISDIR(st.st_mode))
    throw ScenarioError(path + msgText(": is a directory, not a scenario file (e.g. scenarios/spin_36dps.yaml; `list` "
                                       "shows them)",
                                       ": c'est un dossier, pas un fichier de scénario (par ex. "
                                       "scenarios/spin_36dps.yaml ; `list` les énumère)"));
  if (!S_ISREG(st.st_mode) && !S_ISFIFO(st.st_mode))
    throw ScenarioError(path + msgText(": not a regular file (a scenario is a YAML file)",
                                       ": n'est pas un fichier ordinaire (un scénario est un fichier YAML)"));
  if (S_ISREG(st.st_mode) && static_cast<unsigned long long>(st.st_size) > kMax)
    throw ScenarioError(path + msgText(": ", ": ") + std::to_string(st.st_size) +
                        msgText(" bytes; a scenario file is at most 1 MiB of YAML",
                                " octets ; un fichier de scénario fait au plus 1 MiB de YAML"));
  int fd = -1;
  while ((fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC)) < 0 && errno == EINTR)  // a FIFO's open waits for a writer
    if (stopRequested()) throw Interrupted("interrupted");
  if (fd < 0)
    throw ScenarioError(path +
                        msgText(": cannot read scenario file: ", ": impossible de lire le fichier de scénario : ") +
                        std::strerror(errno));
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
      throw ScenarioError(path +
                          msgText(": error reading scenario file: ", ": erreur de lecture du fichier de scénario : ") +
                          std::strerror(err));
    }
    if (n == 0) break;
    text.append(buf, static_cast<size_t>(n));
    if (text.size() > kMax) {
      ::close(fd);
      throw ScenarioError(path + msgText(": more than 1 MiB; a scenario file is at most 1 MiB of YAML",
                                         ": plus de 1 MiB ; un fichier de scénario fait au plus 1 MiB de YAML"));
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
    seg.fade_s = m.fade_s;
    const PieceKind kind = m.kind == MotionKind::move   ? PieceKind::Move
                           : m.kind == MotionKind::rate ? PieceKind::Rate
                           : m.kind == MotionKind::sine ? PieceKind::Sine
                           : m.kind == MotionKind::free ? PieceKind::Free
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
    if (c.second == JointControl::velocity) out.push_back(c.first);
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
  emitRoot(e, s);
  return std::string(e.c_str()) + "\n";
}

}  // namespace imubench
