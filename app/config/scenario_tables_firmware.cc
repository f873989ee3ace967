// The scenario schema's chip and firmware sections (app/config/schema.h): the chip's address, clock and error model; the
// firmware's registers (reserved bits and ODR codes checked), loop, calibration, mode and push buttons.
#include <sys/stat.h>

#include <cstdio>
#include <filesystem>

#include "app/config/scenario_parse.h"
#include "sensors/chip_errors.h"
#include "sensors/registers.h"

namespace imubench {

namespace {

using S = Scenario;

std::string i2cRule(double a) {
  return a == 0x6A || a == 0x6B ? ""
                                : msgText("the LSM6DS3 answers at 0x6A (SA0 low) or 0x6B (SA0 high)",
                                          "le LSM6DS3 répond à l'adresse 0x6A (SA0 à 0) ou 0x6B (SA0 à 1)");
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
  fail(c, n, path,
       msgText("unknown preset '", "préréglage inconnu « ") + name +
           msgText("' (expected one of: ", " » (au choix : ") + joinNames(names) + ")");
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
      std::snprintf(msg, sizeof(msg),
                    msgText("value 0x%02X sets reserved bits 0x%02X (they must be 0, datasheet §9)",
                            "la valeur 0x%02X met à 1 les bits réservés 0x%02X (ils doivent rester à 0, datasheet §9)"),
                    kv.second, reserved);
      fail(c, v, kp, msg);
    }
    if (kv.first == "CTRL1_XL" && (kv.second >> 4) > 10) {
      std::snprintf(msg, sizeof(msg),
                    msgText("ODR_XL %d is not in the datasheet's list (0 power-down, 1..10 = 13..6660 Hz)",
                            "ODR_XL %d ne figure pas dans la liste de la datasheet (0 : éteint, 1..10 = 13..6660 Hz)"),
                    kv.second >> 4);
      fail(c, v, kp, msg);
    }
    if (kv.first == "CTRL2_G" && (kv.second >> 4) > 8) {
      std::snprintf(msg, sizeof(msg),
                    msgText("ODR_G %d is not in the datasheet's list (0 power-down, 1..8 = 13..1660 Hz)",
                            "ODR_G %d ne figure pas dans la liste de la datasheet (0 : éteint, 1..8 = 13..1660 Hz)"),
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

}  // namespace

const std::vector<Field<Scenario::Press>>& pressRows() {
  using S = Scenario;
  using P = S::Press;
  static const std::vector<Field<P>> rows = {
      require(integer("pin", &P::pin, 2, 13, "Arduino pin pulled to ground (D4 recalibrates, D5 picks the filter shown)")),
      require(number("at_s", &P::at_s, 0, 1e6, "when the button goes down [s]")),
      number("hold_s", &P::hold_s, 0.001, 1e6, "how long it stays down [s]", false),
  };
  return rows;
}

namespace {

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
    if (!i["pin"] || !i["at_s"])
      fail(c, i, path,
           msgText("expected { pin: 2..13, at_s: ..., hold_s: ... }",
                   "forme attendue : { pin: 2..13, at_s: ..., hold_s: ... }"));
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

// A path the scenario names: relative to the scenario file's folder, or to the current folder when a --set (--sketch)
// gave it; made absolute so that the run's scenario.yaml reads back anywhere.
std::string scenarioPath(const Ctx& c, const YAML::Node& n, const std::string& path) {
  const std::string v = asString(c, n, path);
  if (v.empty())
    fail(c, n, path, msgText("expected a path, got an empty string", "un chemin est attendu, pas un texte vide"));
  std::filesystem::path p(v);
  bool from_set = false;  // a --set's own value: relative to the current folder
  for (const auto& o : c.sets)
    from_set |= o.own_values && (path == o.path || path.rfind(o.path + ".", 0) == 0);
  if (p.is_relative() && !from_set) p = std::filesystem::path(c.file).parent_path() / p;
  std::error_code ec;
  const std::filesystem::path a = std::filesystem::absolute(p, ec).lexically_normal();
  return ec ? p.lexically_normal().string() : a.string();
}

// firmware.sketch: an .ino file or a sketch folder (the build checks the rest: app/pipeline/sketch_build.h).
void parseSketch(const Ctx& c, const YAML::Node& n, const std::string& path, S& s) {
  if (n.IsScalar() && n.Scalar().empty()) return void(s.sketch.clear());  // "": the example sketch
  const std::string p = scenarioPath(c, n, path);
  if (p.find_first_of("\n\r") != std::string::npos)
    fail(c, n, path,
         msgText("a sketch path with a line break is not supported (the compiler's #line could not name it)",
                 "un chemin de sketch ne peut pas contenir de saut de ligne (le #line du compilateur ne "
                 "saurait pas le nommer)"));
  struct stat st {};
  if (::stat(p.c_str(), &st) != 0)
    fail(c, n, path,
         msgText("no such sketch: ", "sketch introuvable : ") + p +
             msgText(" (expected an .ino file or a sketch folder)",
                     " (un fichier .ino ou un dossier de sketch est attendu)"));
  if (S_ISREG(st.st_mode) ? p.size() < 4 || p.compare(p.size() - 4, 4, ".ino") != 0 : !S_ISDIR(st.st_mode))
    fail(c, n, path,
         p + msgText(": expected an .ino file or a sketch folder (NAME/NAME.ino)",
                     ": un fichier .ino ou un dossier de sketch (NOM/NOM.ino) est attendu"));
  s.sketch = p;
  s.firmware_mode = FirmwareMode::pil;
}

// firmware.libraries: [DIR, ...]: Arduino library folders (a library, or a folder of them like ~/Arduino/libraries).
void parseLibraries(const Ctx& c, const YAML::Node& n, const std::string& path, S& s) {
  std::vector<YAML::Node> items;
  if (n.IsSequence())
    for (const auto& i : n) items.push_back(i);
  else
    items.push_back(n);
  s.libraries.clear();
  for (size_t k = 0; k < items.size(); ++k) {
    const std::string ip = n.IsSequence() ? joinPath(path, std::to_string(k)) : path;
    const std::string p = scenarioPath(c, items[k], ip);
    struct stat st {};
    if (::stat(p.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
      fail(c, items[k], ip, p + msgText(": not a folder", ": n'est pas un dossier"));
    s.libraries.push_back(p);
  }
}

}  // namespace

Field<S> chipSection() {
  return section<S>(
      "chip",
      {choice("variant", &S::chip_variant, {"lsm6ds3", "lsm6ds3trc"},
              "lsm6ds3 (WHO_AM_I 0x69) or the LSM6DS3TR-C (0x6A, 256 LSB/degC)"),
       checked(integer("address", &S::chip_address, 0, 127, "I2C address: 0x6A (SA0 low) or 0x6B", true), i2cRule),
       number("clock_ppm", &S::clock_ppm, -10000, 10000, "the chip's ODR clock error [ppm]"),
       custom<S>("errors", "mapping: ideal, and the keys of docs/chip-model.md, \"Error model\"",
                 "the error model's terms (datasheet defaults)", parseChipErrors, emitChipErrors)},
      false, "the virtual LSM6DS3");
}

Field<S> firmwareSection() {
  return section<S>(
      "firmware",
      {defaultDoc(custom<S>("preset", "rig_sketch / seeed_library", "the registers begin() writes", parsePreset,
                            [](YAML::Emitter& e, const S& s) { e << s.firmware_preset; }),
                  "rig_sketch"),
       checked(integer("address", &S::firmware_address, 0, 127, "the address the driver talks to", true), i2cRule),
       custom<S>("registers", "mapping CTRL register -> 0..255", "changes to the preset's registers", parseRegisters,
                 emitRegisters),
       number("loop_hz", &S::loop_hz, 1, 1000, "the sketch's f_ech [Hz] (pil, the example sketch: its own 100 unless set)"),
       choice("clock", &S::clock, {"millis", "micros", "exact"}, "how the loop measures its period"),
       integer("calibration_samples", &S::calibration_samples, 0, 65535,
               "samples averaged at rest at the start (0: none; pil, the example sketch: its own 200 unless set)"),
       flag("calibrate_accel", &S::calibrate_accel, "false: gyro offsets only (a board that starts tilted)"),
       number("loop_cost_us", &S::loop_cost_us, 0, 1e6, "CPU time of one loop pass [us]"),
       number("gyro_sensitivity_mdps_lsb", &S::gyro_sensitivity_mdps_lsb, 0, 1000,
              "the driver's gyro sensitivity (0: the datasheet's for FS_G; 61.04: the course's computed one)"),
       number("boot_s", &S::boot_s, 0, 3600, "when setup() runs; the chip is off before [s]"),
       choice("mode", &S::firmware_mode, {"host", "pil"},
              "host: the library on the host; pil: the sketch's ELF on simavr"),
       integer("serial_every", &S::serial_every, 1, 255,
               "pil: the sketch prints every Nth pass (the example sketch: its own 10 unless set)"),
       flag("madgwick_fixed_step", &S::madgwick_fixed_step,
            "pil: the example sketch's Madgwick steps begin(F_ECH)'s fixed 1/F_ECH (the course's mistake) instead of "
            "the measured dt"),
       custom<S>("press", "{ pin, at_s, hold_s } or a list of them", "pil: push buttons to ground", parsePresses,
                 emitPresses),
       custom<S>("sketch", "path", "a student's sketch (.ino or sketch folder) instead of the example; implies mode: pil",
                 parseSketch, [](YAML::Emitter& e, const S& s) { e << s.sketch; }),
       custom<S>("libraries", "list of paths", "more Arduino library folders for the sketch's build", parseLibraries,
                 [](YAML::Emitter& e, const S& s) { e << YAML::Flow << s.libraries; })},
      false, "what the firmware does");
}

}  // namespace imubench
