// The scenario schema's tables (app/config/schema.h): one per section, in the order a run's scenario.yaml writes them.
// Each row parses its key, writes it back and documents it; the Custom rows and `after` rules are the rules across keys.
#include <limits>
#include <sstream>

#include "app/config/scenario_parse.h"
#include "app/config/schema.h"
#include "sensors/chip_errors.h"
#include "sensors/registers.h"

namespace imubench {

namespace {

using S = Scenario;

std::string i2cRule(double a) {
  return a == 0x6A || a == 0x6B ? "" : "the LSM6DS3 answers at 0x6A (SA0 low) or 0x6B (SA0 high)";
}

// chip.errors: { ideal: true, <key>: value, ... } over chipErrorKeys(); `ideal` zeroes every term but the correlation
// times, then the keys given set theirs.
void parseChipErrors(const Ctx& c, const YAML::Node& e, const std::string& path, S& s) {
  requireMap(c, e, path);
  std::vector<std::string> allowed = {"ideal"};
  for (const auto& k : chipErrorKeys()) allowed.push_back(k.key);
  checkKeys(c, e, path, allowed);
  if (const YAML::Node ideal = e["ideal"])
    if (asBool(c, ideal, joinPath(path, "ideal")))
      for (auto& kv : s.chip_errors)
        if (kv.first.find("_corr_s") == std::string::npos) kv.second = 0;
  for (const auto& k : chipErrorKeys()) {
    const YAML::Node v = e[k.key];
    if (!v) continue;
    const bool positive = std::string(k.key).find("_corr_s") != std::string::npos;
    for (auto& kv : s.chip_errors)
      if (kv.first == k.key) kv.second = asNumber(c, v, joinPath(path, k.key), 0, k.max, positive);
  }
}

void emitChipErrors(YAML::Emitter& e, const S& s) {
  e << YAML::BeginMap;
  for (const auto& kv : s.chip_errors) e << YAML::Key << kv.first << YAML::Value << kv.second;
  e << YAML::EndMap;
}

void parsePreset(const Ctx& c, const YAML::Node& n, const std::string& path, S& s) {
  const std::string name = asString(c, n, path);
  std::vector<std::string> names;
  for (const auto& p : registerPresets()) {
    names.push_back(p.first);
    if (p.first == name) {
      s.firmware_preset = name;
      s.registers = p.second;
      return;
    }
  }
  fail(c, n, path, "unknown preset '" + name + "' (expected one of: " + joinNames(names) + ")");
}

// firmware.registers: { CTRL2_G: 0x4C, ... } over the writable CTRL registers; reserved bits and ODR codes the datasheet
// does not list are refused.
void parseRegisters(const Ctx& c, const YAML::Node& r, const std::string& path, S& s) {
  requireMap(c, r, path);
  std::vector<std::string> allowed;
  for (const auto& kv : s.registers) allowed.push_back(kv.first);
  checkKeys(c, r, path, allowed);
  for (auto& kv : s.registers) {
    const YAML::Node v = r[kv.first];
    if (!v) continue;
    const std::string kp = joinPath(path, kv.first);
    kv.second = static_cast<int>(asInteger(c, v, kp, 0, 255));  // decimal, 0x hex or 0b binary as the course writes them
    const uint8_t reserved = reservedBits(static_cast<uint8_t>(registerAddress(kv.first))) & static_cast<uint8_t>(kv.second);
    char msg[200];
    if (reserved) {
      std::snprintf(msg, sizeof(msg), "value 0x%02X sets reserved bits 0x%02X (they must be 0, datasheet §9)", kv.second,
                    reserved);
      fail(c, v, kp, msg);
    }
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

void emitRegisters(YAML::Emitter& e, const S& s) {
  e << YAML::Flow << YAML::BeginMap;
  for (const auto& kv : s.registers) e << YAML::Key << kv.first << YAML::Value << YAML::Hex << kv.second << YAML::Dec;
  e << YAML::EndMap;
}

const std::vector<Field<S::Press>>& pressRows() {
  using P = S::Press;
  static const std::vector<Field<P>> rows = {
      require(integer("pin", &P::pin, 2, 13, "Arduino pin pulled to ground (D4 recalibrates, D5 picks the filter shown)")),
      require(number("at_s", &P::at_s, 0, 1e6, "when the button goes down [s]")),
      number("hold_s", &P::hold_s, 0.001, 1e6, "how long it stays down [s]", false),
  };
  return rows;
}

// firmware.press: one { pin, at_s, hold_s } or a list of them.
void parsePresses(const Ctx& c, const YAML::Node& pr, const std::string& path, S& s) {
  std::vector<YAML::Node> items;
  if (pr.IsSequence())
    for (const auto& i : pr) items.push_back(i);
  else
    items.push_back(pr);
  for (const auto& i : items) {
    requireMap(c, i, path);
    checkKeys(c, i, path, keysOf(pressRows()));
    if (!i["pin"] || !i["at_s"]) fail(c, i, path, "expected { pin: 2..13, at_s: ..., hold_s: ... }");
    S::Press p;
    parseRows(c, pressRows(), i, path, p);
    s.presses.push_back(p);
  }
}

void emitPresses(YAML::Emitter& e, const S& s) {
  e << YAML::BeginSeq;
  for (const auto& p : s.presses) {
    e << YAML::Flow << YAML::BeginMap;
    emitRows(e, pressRows(), p);
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
}

EstimatorSpec parseEstimator(const Ctx& c, const YAML::Node& key, const YAML::Node& params, const std::string& path) {
  const std::string name = asString(c, key, path);
  const EstimatorInfo* info = findEstimator(name);
  if (!info) {
    std::vector<std::string> names;
    for (const auto& e : estimatorCatalogue()) names.push_back(e.name);
    fail(c, key, path, "unknown estimator '" + name + "' (expected one of: " + joinNames(names) + ")");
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
    const double value = p.is_bool  ? (asBool(c, v, kp) ? 1 : 0)
                         : p.is_int ? static_cast<double>(asInteger(c, v, kp, static_cast<long long>(p.min),
                                                                    static_cast<long long>(p.max)))
                                    : asNumber(c, v, kp, p.min, p.max);
    for (auto& kv : spec.params)
      if (kv.first == p.key) kv.second = value;
  }
  return spec;
}

// estimators: a list of names (default parameters) or name -> parameters (app/config/estimators.cc's registry).
void parseEstimators(const Ctx& c, const YAML::Node& n, const std::string& path, S& s) {
  s.estimators.clear();
  auto add = [&](EstimatorSpec spec, const YAML::Node& at, const std::string& ip) {
    for (const auto& e : s.estimators)
      if (e.name == spec.name) fail(c, at, ip, "estimator '" + spec.name + "' listed twice");
    s.estimators.push_back(std::move(spec));
  };
  if (n.IsSequence()) {
    for (size_t i = 0; i < n.size(); ++i) {
      const std::string ip = joinPath(path, std::to_string(i));
      add(parseEstimator(c, n[i], YAML::Node(), ip), n[i], ip);
    }
  } else if (n.IsMap()) {
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string ip = joinPath(path, it->first.Scalar());
      add(parseEstimator(c, it->first, it->second, ip), it->first, ip);
    }
  } else {
    fail(c, n, path, "expected a list of names or a mapping name -> parameters, got " + describe(n));
  }
  if (s.estimators.empty()) fail(c, n, path, "names no estimator");
}

void emitEstimators(YAML::Emitter& e, const S& s) {
  e << YAML::BeginMap;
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
}

const std::vector<Field<S::Video>>& videoRows() {
  using V = S::Video;
  static const std::vector<Field<V>> rows = {
      flag("enabled", &V::enabled, "write video.mp4 (also `video: false`)"),
      integer("width", &V::width, 16, 1920, "frame width, even (H.264 yuv420p) [px]"),
      integer("height", &V::height, 16, 1080, "frame height, even [px]"),
      integer("fps", &V::fps, 1, 120, "frames per second of simulated time: a 12 s scenario gives a 12 s video"),
      text("camera", &V::camera, "a camera of the model (front, top), or free (the three keys below)"),
      number("azimuth_deg", &V::azimuth_deg, -360, 360, "free camera: azimuth [deg]"),
      number("elevation_deg", &V::elevation_deg, -90, 90, "free camera: elevation [deg]"),
      number("distance_m", &V::distance_m, 0.01, 10, "free camera: distance to the chip [m]", true),
      flag("track", &V::track, "the free camera follows the board"),
      text("ghost", &V::ghost, "the estimator posing the translucent ghost board (none: no ghost)"),
      choice("quality", &V::quality, {"fast", "high"}, "fast: no MSAA, no shadows; high: 4x MSAA, shadows, reflections"),
  };
  return rows;
}

// outputs.video: false, or the mapping of videoRows().
void parseVideo(const Ctx& c, const YAML::Node& v, const std::string& path, S& s) {
  if (v.IsScalar()) {
    s.video.enabled = asBool(c, v, path);
    return;
  }
  parseRows(c, videoRows(), v, path, s.video);
  if (s.video.width % 2 || s.video.height % 2) fail(c, v, path, "width and height must be even (H.264 with yuv420p)");
}

void emitVideo(YAML::Emitter& e, const S& s) {
  e << YAML::Flow << YAML::BeginMap;
  emitRows(e, videoRows(), s.video);
  e << YAML::EndMap;
}

// outputs.plots: true | false, or { enabled: true, estimators: [names] } choosing the estimators plotted.
void parsePlots(const Ctx& c, const YAML::Node& n, const std::string& path, S& s) {
  if (n.IsScalar()) {
    s.plots = asBool(c, n, path);
    return;
  }
  requireMap(c, n, path);
  checkKeys(c, n, path, {"enabled", "estimators"});
  if (n["enabled"]) s.plots = asBool(c, n["enabled"], joinPath(path, "enabled"));
  if (const YAML::Node l = n["estimators"]) {
    const std::string lp = joinPath(path, "estimators");
    if (!l.IsSequence()) fail(c, l, lp, "expected a list of estimator names, got " + describe(l));
    for (size_t i = 0; i < l.size(); ++i) {
      const std::string ip = joinPath(lp, std::to_string(i));
      const std::string name = asString(c, l[i], ip);
      if (!findEstimator(name)) fail(c, l[i], ip, "unknown estimator '" + name + "'");
      s.plot_estimators.push_back(name);
    }
  }
}

void emitPlots(YAML::Emitter& e, const S& s) {
  if (s.plot_estimators.empty()) {
    e << s.plots;
    return;
  }
  e << YAML::Flow << YAML::BeginMap << YAML::Key << "enabled" << YAML::Value << s.plots << YAML::Key << "estimators"
    << YAML::Value << s.plot_estimators << YAML::EndMap;
}

void parseName(const Ctx& c, const YAML::Node& n, const std::string& path, S& s) {
  s.name = asString(c, n, path);
  if (s.name.empty() || s.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.-") !=
                            std::string::npos)
    fail(c, n, path, "use letters, digits, '_', '-' and '.' only (it names the run directory)");
}

Field<S> langRow() {
  Field<S> f = defaultDoc(choice("lang", &S::lang, {"en", "fr"},
                      "report, HUD, plots, tables and printed summary in English or French (run --lang); default from "
                      "LC_ALL / LC_MESSAGES / LANG (fr* gives fr). CSV files never change; errors stay English"),
                          "the locale's");
  f.set_number = [](S& s, double v) {
    s.lang = static_cast<Lang>(static_cast<int>(v));
    s.lang_given = true;
  };
  return f;
}

const std::vector<Field<S>>& rootRows() {
  static const std::vector<Field<S>> rows = {
      require(custom<S>("name", "text: letters, digits, _ - .", "names the run directory", parseName,
                        [](YAML::Emitter& e, const S& s) { e << s.name; })),
      require(text("description", &S::description, "one line for `list` and the report")),
      require(number("duration_s", &S::duration_s, 0, 86400, "simulated time [s]", true)),
      integer("seed", &S::seed, 0, std::numeric_limits<long long>::max(),
              "the device's error draw and its noise: the same seed gives the same bytes"),
      require(custom<S>("setup", "rig / table / wedge / motor_bench / hand, or a mapping (kind, wedge_deg, start, locked, control)",
                        "what is simulated (README \"Setups\")", parseSetup, emitSetup)),
      section<S>("temperature",
                 {number("start_c", &S::temp_start_c, -40, 85, "die temperature at t = 0 [degC]"),
                  number("end_c", &S::temp_end_c, -40, 85, "at the end, linear in between (default: start_c) [degC]")},
                 true, "the die's temperature ramp"),
      section<S>("physics",
                 {number("timestep_s", &S::timestep_s, 1e-4, 5e-3, "MuJoCo's timestep [s]"),
                  number("blend_s", &S::blend_s, 0, 2, "a rate's edges are smoothed over this [s]")},
                 true, "the simulation"),
      require(custom<S>("motion", "list of segments", "hold_s, move, rate, sine, free, trajectory, hand (README \"Motion\")",
                        parseMotion, emitMotion)),
      section<S>("chip",
                 {choice("variant", &S::chip_variant, {"lsm6ds3", "lsm6ds3trc"},
                         "lsm6ds3 (WHO_AM_I 0x69) or the LSM6DS3TR-C (0x6A, 256 LSB/degC)"),
                  checked(integer("address", &S::chip_address, 0, 127, "I2C address: 0x6A (SA0 low) or 0x6B", true), i2cRule),
                  number("clock_ppm", &S::clock_ppm, -10000, 10000, "the chip's ODR clock error [ppm]"),
                  custom<S>("errors", "mapping: ideal, and the keys of README \"Error model\"",
                            "the error model's terms (datasheet defaults)", parseChipErrors, emitChipErrors)},
                 false, "the virtual LSM6DS3"),
      section<S>("firmware",
                 {defaultDoc(custom<S>("preset", "rig_sketch / seeed_library", "the registers begin() writes",
                                      parsePreset, [](YAML::Emitter& e, const S& s) { e << s.firmware_preset; }),
                            "rig_sketch"),
                  checked(integer("address", &S::firmware_address, 0, 127, "the address the driver talks to", true), i2cRule),
                  custom<S>("registers", "mapping CTRL register -> 0..255", "changes to the preset's registers",
                            parseRegisters, emitRegisters),
                  number("loop_hz", &S::loop_hz, 1, 1000, "the sketch's f_ech [Hz]"),
                  choice("clock", &S::clock, {"millis", "micros", "exact"}, "how the loop measures its period"),
                  integer("calibration_samples", &S::calibration_samples, 0, 65535, "samples averaged at rest at the start (0: none)"),
                  flag("calibrate_accel", &S::calibrate_accel, "false: gyro offsets only (a board that starts tilted)"),
                  number("loop_cost_us", &S::loop_cost_us, 0, 1e6, "CPU time of one loop pass [us]"),
                  number("gyro_sensitivity_mdps_lsb", &S::gyro_sensitivity_mdps_lsb, 0, 1000,
                         "the driver's gyro sensitivity (0: the datasheet's for FS_G; 61.04: the course's computed one)"),
                  number("boot_s", &S::boot_s, 0, 3600, "when setup() runs; the chip is off before [s]"),
                  choice("mode", &S::firmware_mode, {"host", "pil"}, "host: the library on the host; pil: the sketch's ELF on simavr"),
                  integer("serial_every", &S::serial_every, 1, 255, "pil: the sketch prints every Nth pass"),
                  custom<S>("press", "{ pin, at_s, hold_s } or a list of them", "pil: push buttons to ground",
                            parsePresses, emitPresses)},
                 false, "what the firmware does"),
      custom<S>("estimators", "list of names, or name -> parameters", "which estimators run (README \"Estimators\")",
                parseEstimators, emitEstimators),
      section<S>("outputs",
                 {integer("truth_every", &S::truth_every, 1, 1000000, "write every Nth physics step to truth.csv"),
                  langRow(),
                  defaultDoc(custom<S>("plots", "true / false, or { enabled, estimators: [names] }",
                                       "the PNGs (README \"Output\"); `estimators` chooses those plotted (default all)",
                                       parsePlots, emitPlots),
                             "true"),
                  flag("report", &S::report, "report.md"),
                  choice("angles", &S::own_angles, {"course", "own"},
                         "the angles the report and plots show: the course convention, or each estimator's own"),
                  custom<S>("video", "false, or a mapping", "video.mp4", parseVideo, emitVideo)},
                 false, "what the run directory holds"),
  };
  return rows;
}

}  // namespace

void parseRoot(const Ctx& c, const YAML::Node& root, S& s) {
  if (!root.IsMap()) fail(c, root, "(top level)", "a scenario is a mapping, got " + describe(root));
  for (const auto& e : estimatorCatalogue()) s.estimators.push_back(defaultSpec(e));
  for (const auto& k : chipErrorKeys()) s.chip_errors.emplace_back(k.key, k.datasheet);
  s.registers = registerPresets().front().second;
  parseRows(c, rootRows(), root, "", s);
  if (const YAML::Node t = root["temperature"])
    if (!t["end_c"]) s.temp_end_c = s.temp_start_c;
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

void emitRoot(YAML::Emitter& e, const S& s) {
  e << YAML::BeginMap;
  emitRows(e, rootRows(), s);
  e << YAML::EndMap;
}

std::string schemaNumber(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

std::string schemaMarkdown() {
  const S defaults;
  std::vector<SchemaRow> rows;
  documentRows(rows, rootRows(), "", defaults);
  std::vector<SchemaRow> out;
  for (const auto& r : rows) {
    out.push_back(r);
    if (r.key == "chip.errors")
      for (const auto& k : chipErrorKeys()) {
        const bool corr = std::string(k.key).find("_corr_s") != std::string::npos;
        out.push_back({r.key + "." + k.key, std::string("number, 0 ") + (corr ? "< x ≤ " : "… ") + schemaNumber(k.max),
                       schemaNumber(k.datasheet),
                       corr ? "correlation time of the bias instability [s]" : "1 sigma of the device's draw, in the key's unit"});
      }
    if (r.key == "firmware.registers")
      for (const auto& kv : registerPresets().front().second) {
        char def[8];
        std::snprintf(def, sizeof def, "0x%02X", kv.second);
        out.push_back({r.key + "." + kv.first, "integer, 0 … 255", def, "reserved bits must be 0 (datasheet §9)"});
      }
    if (r.key == "motion") documentRows(out, handRows(), "motion.N.hand", HandMotionSpec{});
    if (r.key == "outputs.video") documentRows(out, videoRows(), r.key, defaults.video);
    if (r.key == "firmware.press") documentRows(out, pressRows(), r.key, S::Press{});
  }
  std::ostringstream md;
  md << "| key | type | default | what it does |\n|---|---|---|---|\n";
  for (const auto& r : out) md << "| `" << r.key << "` | " << r.type << " | " << r.def << " | " << r.doc << " |\n";
  return md.str();
}

}  // namespace imubench
