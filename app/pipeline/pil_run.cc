#include "app/pipeline/pil_run.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <iterator>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "avr/devices.h"
#include "avr/uno.h"
#include "app/pipeline/serial_table.h"
#include "app/pipeline/sketch_build.h"
#include "estimators/calibration.h"
#include "sim/attitude.h"
#include "app/util/lang.h"

namespace imubench {

Scenario pilScenario(const Scenario& s) {
  Scenario p = s;
  if (p.firmware_mode == FirmwareMode::pil && p.sketch.empty()) p.estimators = exampleSketchEstimators(p.madgwick_fixed_step);
  return p;
}

namespace {

std::string buildDir() { return firmwareBuildDir(); }

bool exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

// Runs argv[0] with argv (no shell); its stdout and stderr go to `log`. True on exit status 0.
bool run(const std::vector<std::string>& argv, const std::string& log) {
  std::vector<char*> a;
  for (const auto& s : argv) a.push_back(const_cast<char*>(s.c_str()));
  a.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
    }
    ::execv(a[0], a.data());
    ::_exit(127);
  }
  int status = 0;
  if (pid < 0 || ::waitpid(pid, &status, 0) < 0) return false;
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace

std::string pilElf(const Scenario& s) {
  if (!s.sketch.empty()) return buildSketch(s.sketch, s.libraries).elf;
  const std::string dir = buildDir() + "/firmware/arduino";
  const std::string prebuilt = dir + "/ImubenchRig" + (s.serial_every == 1 ? "_every1" : "") + ".elf";
  const int f_ech = static_cast<int>(std::lround(s.loop_hz));
  const bool fr = s.lang == Lang::fr;  // -DLANG_FR: its serial and LCD words in French
  const bool defaults = !fr && f_ech == kExampleSketchLoopHz && s.calibration_samples == kExampleSketchCalibrationSamples &&
                        s.calibrate_accel && !s.madgwick_fixed_step &&
                        (s.serial_every == kExampleSketchSerialEvery || s.serial_every == 1);
  if (defaults) {
    if (!exists(prebuilt))
      throw SimError(prebuilt +
                     msgText(": the sketch's ELF is missing (./imubench builds it with the firmware target)",
                             ": l'ELF du sketch est absent (./imubench le construit avec la cible firmware)"));
    return prebuilt;
  }
  // The scenario's own build: F_ECH, CAL_SAMPLES, CAL_ACCEL and PRINT_EVERY on the command line, the rest as the
  // build's recipe (tests/firmware/CMakeLists.txt), cached by those values.
  const std::string key = "f" + std::to_string(f_ech) + "_c" + std::to_string(s.calibration_samples) + "_a" +
                          (s.calibrate_accel ? "1" : "0") + "_p" + std::to_string(s.serial_every) +
                          (s.madgwick_fixed_step ? "_m1" : "") + (fr ? "_fr" : "");
  const std::string cache = buildDir() + "/firmware/pil";
  const std::string elf = cache + "/ImubenchRig_" + key + ".elf";
  struct stat e {}, r {};
  const std::string recipe_path = dir + "/pil_recipe.txt";
  if (::stat(recipe_path.c_str(), &r) != 0)
    throw SimError(recipe_path + msgText(": missing (./imubench builds it)", ": absent (./imubench le construit)"));
  if (::stat(elf.c_str(), &e) == 0 && e.st_mtime >= r.st_mtime) {
    struct stat p {};
    if (::stat(prebuilt.c_str(), &p) != 0 || e.st_mtime >= p.st_mtime) return elf;  // newer than the sketch's build
  }
  std::ifstream in(recipe_path);
  std::string line, cxx, sketch;
  std::vector<std::string> cflags, objects;
  std::getline(in, cxx);
  while (std::getline(in, line)) {
    if (line.size() < 3) continue;
    const std::string v = line.substr(2);
    if (line[0] == 'C') cflags.push_back(v);
    else if (line[0] == 'L') objects.push_back(v);
    else if (line[0] == 'S') sketch = v;
  }
  ::mkdir(cache.c_str(), 0755);
  const std::string tmp = elf + "." + std::to_string(::getpid()), log = tmp + ".log";
  std::vector<std::string> cc = {cxx};
  cc.insert(cc.end(), cflags.begin(), cflags.end());
  for (const std::string& d : {"-DF_ECH=" + std::to_string(f_ech), "-DCAL_SAMPLES=" + std::to_string(s.calibration_samples) + "u",
                               std::string("-DCAL_ACCEL=") + (s.calibrate_accel ? "1" : "0"),
                               "-DPRINT_EVERY=" + std::to_string(s.serial_every),
                               std::string("-DMADGWICK_FIXED_STEP=") + (s.madgwick_fixed_step ? "1" : "0")})
    cc.push_back(d);
  if (fr) cc.push_back("-DLANG_FR");
  for (const std::string& a : {std::string("-x"), std::string("c++"), std::string("-include"), std::string("Arduino.h"),
                               std::string("-c"), sketch, std::string("-o"), tmp + ".o"})
    cc.push_back(a);
  std::vector<std::string> ld = {cxx, "-mmcu=atmega328p", "-Os", "-Wl,--gc-sections", tmp + ".o"};
  ld.insert(ld.end(), objects.begin(), objects.end());
  for (const std::string& a : {std::string("-o"), tmp, std::string("-lm")}) ld.push_back(a);
  const bool ok = run(cc, log) && run(ld, log) && ::rename(tmp.c_str(), elf.c_str()) == 0;
  std::string msg;
  if (!ok) {
    std::ifstream l(log);
    msg.assign(std::istreambuf_iterator<char>(l), std::istreambuf_iterator<char>());
  }
  ::unlink((tmp + ".o").c_str());
  ::unlink(log.c_str());
  ::unlink(tmp.c_str());
  if (!ok)
    throw SimError(msgText("building the sketch for PIL (", "la construction du sketch pour le PIL (") + key +
                   msgText(") failed:\n", ") a échoué :\n") + msg);
  return elf;
}

PilFirmware::PilFirmware(const Scenario& s, Lsm6ds3Chip& chip, const SimHooks& hooks)
    : s_(s),
      chip_(chip),
      hooks_(hooks),
      pot_roll_(PotentiometerParams::rigRoll(), s.seed, "roll"),
      pot_pitch_(PotentiometerParams::rigPitch(), s.seed, "pitch") {
  if (!s.sketch.empty()) {
    const SketchBuild b = buildSketch(s.sketch, s.libraries);
    sketch_ = b;
    uno_ = std::make_unique<avr::Uno>(b.elf);
  } else {
    uno_ = std::make_unique<avr::Uno>(pilElf(s));
  }
  bus_ = std::make_unique<avr::Lsm6ds3I2c>(chip.registers());
  lcd_ = std::make_unique<avr::GroveLcd>();
  uno_->attach(static_cast<uint8_t>(s.chip_address), bus_.get());
  uno_->attach(0x3E, lcd_->text());
  uno_->attach(0x62, lcd_->rgb());
  uno_->on_line = [this](const std::string& l, uint64_t c) { onLine(l, c); };
  bus_->on_read = [this](uint8_t first, const uint8_t* bytes, int n) {
    const double t = s_.boot_s + uno_->seconds();
    // A pass: its read of the gyro's X (and on), or of the accelerometer's when the sketch never reads the gyro.
    if (first == reg::OUTX_L_G && n >= 2) pass_t_.push_back(t);
    if (first == reg::OUTX_L_XL && n >= 2) accel_t_.push_back(t);
    // A read of the outputs before the chip's first sample was published (its power-on zeros).
    if ((first_gyro_t_ < 0 && first >= reg::OUTX_L_G && first < reg::OUTX_L_XL) ||
        (first_accel_t_ < 0 && first >= reg::OUTX_L_XL && first <= reg::OUTX_L_XL + 5))
      last_zero_read_t_ = t;
    if (hooks_.pil_read) hooks_.pil_read(first, bytes, n, t);
  };
  for (const auto& p : s.presses) press(p);
  // The pots at rest until the first sample (0 deg).
  uno_->setAnalogMillivolts(0, (PotentiometerParams::rigRoll().counts_0 + 0.5) * 5000.0 / 1024.0);
  uno_->setAnalogMillivolts(1, (PotentiometerParams::rigPitch().counts_0 + 0.5) * 5000.0 / 1024.0);
}

PilFirmware::~PilFirmware() = default;

void PilFirmware::press(const Scenario::Press& p) {
  // A button to ground: low while held (the sketch's INPUT_PULLUP reads high else).
  auto cycle = [&](double t) { return static_cast<uint64_t>(std::llround(std::max(0.0, t - s_.boot_s) * avr::kUnoHz)); };
  uno_->setDigitalPin(p.pin, false, std::max<uint64_t>(1, cycle(p.at_s)));
  uno_->setDigitalPin(p.pin, true, cycle(p.at_s + p.hold_s));
}

void PilFirmware::step(const TruthSample& sample) {
  recent_.push_back(sample);
  while (recent_.size() > 2 && recent_.front().t < sample.t - 0.5) recent_.pop_front();
  if (sample.t + 1e-12 > s_.boot_s && halted_.empty()) {
    try {
      uno_->advanceTo(static_cast<uint64_t>(std::llround((sample.t - s_.boot_s) * avr::kUnoHz)));
    } catch (const std::runtime_error& e) {  // the sketch crashed the AVR: the run goes on without it (a warning)
      halted_ = e.what();
      halted_t_ = sample.t;
    }
  }
  if (s_.setup == SetupKind::rig) {  // the Grove rotary sensors: counts -> the mV that converts to them
    const double roll = pot_roll_.read(sample.joints[1] / kDeg), pitch = pot_pitch_.read(sample.joints[2] / kDeg);
    uno_->setAnalogMillivolts(0, (roll + 0.5) * 5000.0 / 1024.0);
    uno_->setAnalogMillivolts(1, (pitch + 0.5) * 5000.0 / 1024.0);
  }
  if (lcd_->writes() != lcd_writes_) {
    lcd_writes_ = lcd_->writes();
    char rgb[40];
    std::snprintf(rgb, sizeof(rgb), "\nrgb %d,%d,%d", lcd_->red(), lcd_->green(), lcd_->blue());
    // The video's panel draws UTF-8: the controller's ROM characters (0xDF, the degree sign) as the module shows them.
    lcd_text_ = (lcd_->on() ? lcd_->lineUtf8(0) + "\n" + lcd_->lineUtf8(1) : std::string()) + rgb;
    if (hooks_.lcd) hooks_.lcd(lcd_text_);
    SimStats::LcdState st{sample.t, lcd_->on() ? lcd_->lineUtf8(0) : "", lcd_->on() ? lcd_->lineUtf8(1) : "", lcd_->red(),
                          lcd_->green(), lcd_->blue()};
    if (lcd_states_.empty() || lcd_states_.back().line0 != st.line0 || lcd_states_.back().line1 != st.line1 ||
        lcd_states_.back().r != st.r || lcd_states_.back().g != st.g || lcd_states_.back().b != st.b)
      lcd_states_.push_back(st);
  }
}

void PilFirmware::imuRow(const ChipEvent& ev, ImuRow& row) const {
  if (first_gyro_t_ < 0 && ev.gyro) first_gyro_t_ = ev.t;
  if (first_accel_t_ < 0 && ev.accel) first_accel_t_ = ev.t;
  const Lsm6ds3Registers& r = chip_.registers();
  row.t = ev.t;
  for (int k = 0; k < 3; ++k) {
    row.raw_g[k] = r.output(1 + k);
    row.raw_a[k] = r.output(4 + k);
    row.g_dps[k] = static_cast<float>(row.raw_g[k] * chip_.config().sens_g_dps);
    row.a_g[k] = static_cast<float>(row.raw_a[k] * chip_.config().sens_xl_g);
  }
  row.raw_temp = r.output(0);
  row.temp_c = static_cast<float>(row.raw_temp / (s_.chip_variant == ChipVariant::lsm6ds3trc ? 256.0 : 16.0) + 25.0);
  row.has_pots = false;
}

namespace {
bool hexFloat(const std::string& f, float* out) {
  if (f.size() != 8) return false;
  uint32_t bits = 0;
  for (char c : f) {
    const int v = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
    if (v < 0) return false;
    bits = bits << 4 | static_cast<uint32_t>(v);
  }
  std::memcpy(out, &bits, sizeof(bits));
  return true;
}
}  // namespace

void PilFirmware::onLine(const std::string& line, uint64_t cycle) {
  if (hooks_.live && hooks_.serial) {  // imubench live keeps the lines it shows: none piles up here for hours
    const double t = s_.boot_s + static_cast<double>(cycle) / avr::kUnoHz;
    SimStats::SerialLine l{t, line, truthAt(t).q, false, false, false};
    hooks_.serial(l);
  } else if (serial_lines_.size() < kMaxSerialLines) {
    const double t = s_.boot_s + static_cast<double>(cycle) / avr::kUnoHz;
    const TruthSample& tr = truthAt(t);
    const bool still = tr.omega_body.norm() < 1.0 * kDeg && std::fabs(tr.f_body.norm() / kStandardGravity - 1) < 0.01;
    // Early: a read of the zeros happened since the previous line with values ended (this line's values may be those
    // zeros; a line of text alone, "Centrale prête", still draining from the UART's buffer, does not count).
    const bool values = !parseSerialLine(line).empty();
    serial_lines_.push_back(
        {t, line, tr.q, still, values && last_zero_read_t_ >= 0 && prev_line_t_ < last_zero_read_t_, false});
    if (values) prev_line_t_ = t;
    if (hooks_.serial) hooks_.serial(serial_lines_.back());
  }
  if (!s_.sketch.empty() || line.compare(0, 2, "E,") != 0) return;  // E lines: the example sketch's estimates
  std::vector<std::string> f;
  size_t a = 2;
  while (a <= line.size()) {
    const size_t b = line.find(',', a);
    f.push_back(line.substr(a, b == std::string::npos ? std::string::npos : b - a));
    if (b == std::string::npos) break;
    a = b + 1;
  }
  if (f.size() != 14) return void(++bad_lines_);
  char* end = nullptr;
  const unsigned long ms = std::strtoul(f[0].c_str(), &end, 10);
  if (*end || f[0].empty()) return void(++bad_lines_);
  std::strtoul(f[1].c_str(), &end, 10);
  if (*end || f[1].empty()) return void(++bad_lines_);
  EstimateRow row;
  row.t = s_.boot_s + ms / 1000.0;
  for (int k = 0; k < 3; ++k) {
    float q[4];
    for (int i = 0; i < 4; ++i)
      if (!hexFloat(f[2 + 4 * k + i], &q[i])) return void(++bad_lines_);
    row.q.push_back(ImuQuaternion{q[0], q[1], q[2], q[3]});
  }
  row.truth = truthAt(row.t);
  if (first_estimate_t_ < 0) first_estimate_t_ = row.t;
  if (hooks_.estimate) hooks_.estimate(row);
}

// The truth at an instant of the AVR's: the nearest physics step of the last 0.5 s.
const TruthSample& PilFirmware::truthAt(double t) const {
  const TruthSample* best = &recent_.back();
  for (const auto& r : recent_)
    if (std::fabs(r.t - t) < std::fabs(best->t - t)) best = &r;
  return *best;
}

std::string pilReport(const SimStats& st) {
  // The example sketch's loop; a student's is in its own section (app/outputs/sketch_score.h).
  if (!st.pil || st.pil_passes < 3 || !st.sketch_name.empty()) return "";
  char b[1400];
  const double sim_s = static_cast<double>(st.pil_cycles) / avr::kUnoHz;
  std::snprintf(b, sizeof(b),
                "\n## Processor in the loop\n\n"
                "The sketch's own ELF ran on simavr's ATmega328p at 16 MHz: %llu cycles (%.3f s of AVR time), %lld loop "
                "passes after the calibration (one 6-byte gyro burst each), %lld bytes on the I2C bus, %lld on the UART "
                "(serial.txt).\n\n"
                "| loop period (mean) | jitter (1 sigma) | shortest | longest | rate | CPU load |\n"
                "|---|---|---|---|---|---|\n"
                "| %.3f ms | %.3f ms | %.3f ms | %.3f ms | %.1f Hz | %.1f %% |\n\n"
                "The period is measured at the chip (the instants of the gyro reads): it is what the code costs "
                "(reads at the bus rate, the estimators in software float, the prints at the baud rate), with no "
                "loop_cost_us. CPU load: the share of the time since the first loop() call spent in the calls of loop() "
                "that used the I2C bus (%lld calls in all; the others only checked millis() and returned).\n",
                st.pil_cycles, sim_s, st.pil_passes, st.pil_twi_bytes, st.pil_uart_bytes, st.pil_period_s * 1e3,
                st.pil_jitter_s * 1e3, st.pil_period_min_s * 1e3, st.pil_period_max_s * 1e3,
                st.pil_period_s > 0 ? 1.0 / st.pil_period_s : 0.0, 100 * st.pil_cpu_load, st.pil_loop_calls);
  return b;
}

// What went wrong with a student's sketch, as warnings: the run itself is complete (emulated time bounds it).
void PilFirmware::sketchWarnings(SimStats& stats) const {
  const avr::UnoStats& u = uno_->stats();
  const double end = s_.boot_s + uno_->seconds();
  const Lang L = s_.lang;
  auto w = [&](const std::string& m) { stats.warnings.push_back(tr(L, "sketch: ", "programme : ") + m); };
  auto at = [L](double t) { return number(L, t, 3) + " s"; };
  if (!halted_.empty())
    w(tr(L, "the AVR stopped at ", "l'AVR s'est arrêté à ") + at(halted_t_) + " (" + halted_.substr(halted_.rfind(": ") + 2) +
      tr(L, "): a jump outside the program, a stack that overflowed into the registers, or a sleep with interrupts off; the "
            "run went on without it",
         ") : un saut hors du programme, une pile qui a débordé sur les registres, ou une mise en sommeil avec les "
         "interruptions coupées ; la simulation a continué sans lui"));
  if (u.resets)
    w(tr(L, "the program jumped back to address 0 ", "le programme est revenu à l'adresse 0 ") + std::to_string(u.resets) +
      tr(L, " time(s) (a null function pointer, a return through a corrupted stack, or jmp 0): setup() ran again each time",
         " fois (un pointeur de fonction nul, un retour par une pile corrompue, ou jmp 0) : setup() s'est exécuté de "
         "nouveau à chaque fois"));
  if (u.loop_calls == 0)
    w(tr(L, "loop() was never called: setup() did not return (a while loop, or a wait for something that never comes)",
         "loop() n'a jamais été appelée : setup() ne s'est pas terminé (une boucle while, ou l'attente de quelque chose "
         "qui n'arrive jamais)"));
  else if (end - static_cast<double>(u.loop_last_cycle) / avr::kUnoHz - s_.boot_s > 2.0)
    w(tr(L, "loop() was last called at ", "loop() a été appelée pour la dernière fois à ") +
      at(s_.boot_s + static_cast<double>(u.loop_last_cycle) / avr::kUnoHz) +
      tr(L, " and never returned after (stuck in a loop, with interrupts off if millis() stopped too)",
         " et ne s'est jamais terminée ensuite (bloquée dans une boucle, interruptions coupées si millis() s'est "
         "arrêté aussi)"));
  if (u.uart_bytes == 0)
    w(tr(L, "the sketch printed nothing on the serial port (no Serial.begin(), or no print reached)",
         "le programme n'a rien affiché sur le port série (pas de Serial.begin(), ou aucun print atteint)"));
  const double baud = uno_->baud(), active = end - s_.boot_s;
  if (baud > 0 && active > 1 && static_cast<double>(u.uart_bytes) > 0.9 * baud / 10 * active)
    w(tr(L, "the serial port was full for the whole run (", "le port série a été plein pendant toute la simulation (") +
      std::to_string(u.uart_bytes) + tr(L, " bytes at ", " octets à ") + std::to_string(static_cast<long>(baud)) +
      tr(L, " baud): every print waited for the UART, so the loop ran at the serial port's pace",
         " bauds) : chaque print a attendu l'UART, si bien que la boucle a tourné au rythme du port série"));
  if (serial_lines_.size() >= kMaxSerialLines)
    w(tr(L, "more than ", "plus de ") + std::to_string(kMaxSerialLines) +
      tr(L, " lines printed: serial.csv keeps the first ones, serial.txt all",
         " lignes affichées : serial.csv garde les premières, serial.txt toutes"));
  std::string nacked;
  for (int a = 0; a < 128; ++a)
    if (u.nacked[a >> 6] >> (a & 63) & 1) {
      char b[8];
      std::snprintf(b, sizeof(b), "0x%02X", a);
      nacked += (nacked.empty() ? "" : ", ") + std::string(b);
    }
  if (!nacked.empty()) {
    char b[16];
    std::snprintf(b, sizeof(b), "0x%02X", s_.chip_address);
    w(std::to_string(u.twi_nacks) + tr(L, " I2C transfer(s) to ", " transfert(s) I2C vers ") + nacked +
      tr(L, " were not acknowledged: nothing answers there (the LSM6DS3 is at ",
         " sans acquittement : rien ne répond à cette adresse (le LSM6DS3 est en ") +
      b + tr(L, ", the LCD at 0x3E and 0x62)", ", l'écran LCD en 0x3E et 0x62)"));
  }
}

void PilFirmware::finish(SimStats& stats) {
  stats.serial = uno_->serial();
  stats.serial_lines = serial_lines_;
  const std::string& all = uno_->serial();
  const size_t nl = all.rfind('\n');
  const std::string tail = all.substr(nl == std::string::npos ? 0 : nl + 1);
  // A line never ended (no println): parsed too, and said. A short tail is the line the run's end cut (not parsed).
  if (!s_.sketch.empty() && (tail.size() > 512 || (nl == std::string::npos && !tail.empty()))) {
    std::string text = tail;
    text.erase(std::remove(text.begin(), text.end(), '\r'), text.end());
    const double t = s_.boot_s + uno_->seconds();
    const TruthSample& truth = truthAt(t);
    stats.serial_lines.push_back({t, text, truth.q, false, false, true});
    stats.warnings.push_back(tr(s_.lang, "sketch: ", "programme : ") + std::to_string(tail.size()) +
                             tr(s_.lang,
                                " bytes after its last line break were never ended by a println (or '\\n'): kept as "
                                "one last line in serial.csv, not scored",
                                " octets après son dernier saut de ligne n'ont jamais été terminés par un println (ou "
                                "'\\n') : gardés comme une dernière ligne dans serial.csv, non notés"));
  }
  stats.lcd_states = lcd_states_;
  if (!s_.sketch.empty()) {
    stats.sketch_name = sketch_.name;
    stats.sketch_flash_bytes = sketch_.flash_bytes;
    stats.sketch_ram_bytes = sketch_.ram_bytes;
    stats.sketch_cached = sketch_.cached;
    stats.sketch_build_s = sketch_.seconds;
    sketchWarnings(stats);
  } else if (!halted_.empty()) {
    stats.warnings.push_back("PIL: " + halted_);
  }
  stats.pil = true;
  stats.pil_cycles = uno_->cycle();
  // The sketch's calibration (firmware.calibration_samples passes) ended at its last sample's read.
  const size_t cal_n = static_cast<size_t>(s_.calibration_samples);
  if (first_estimate_t_ >= 0 && pass_t_.size() >= cal_n) stats.calibration_end_s = cal_n ? pass_t_[cal_n - 1] : 0;
  if (pass_t_.empty()) pass_t_.swap(accel_t_);
  // The loop after the calibration (its passes are the cheap ones): from the first pass that printed an estimate.
  if (first_estimate_t_ >= 0)
    pass_t_.erase(pass_t_.begin(), std::lower_bound(pass_t_.begin(), pass_t_.end(), first_estimate_t_ - 1e-4));
  const size_t n = pass_t_.size();
  stats.pil_passes = static_cast<long long>(n);
  if (n >= 3) {
    double sum = 0, sum2 = 0, lo = 1e9, hi = 0;
    for (size_t i = 1; i < n; ++i) {
      const double d = pass_t_[i] - pass_t_[i - 1];
      sum += d;
      sum2 += d * d;
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
    const double m = sum / (n - 1);
    stats.pil_period_s = m;
    stats.pil_jitter_s = std::sqrt(std::max(0.0, sum2 / (n - 1) - m * m));
    stats.pil_period_min_s = lo;
    stats.pil_period_max_s = hi;
  }
  if (!s_.sketch.empty()) {
    // A student's loop: its passes are the calls of loop() that used the I2C bus (a call that only checks millis()
    // and returns is not one); one pass may read the chip several times.
    const avr::UnoStats& u = uno_->stats();
    if (u.loop_busy_calls >= 3)
      stats.pil_period_s = static_cast<double>(u.loop_busy_last - u.loop_busy_first) / avr::kUnoHz /
                           static_cast<double>(u.loop_busy_calls - 1);
    fillLoopStats(stats);
    return;
  }
  // The ELF has its own configuration: say which of host mode's settings it ignores.
  std::string ignored;
  auto note = [&](bool differs, const char* key) {
    if (differs) ignored += std::string(ignored.empty() ? "" : ", ") + key;
  };
  note(s_.loop_hz != std::round(s_.loop_hz), "firmware.loop_hz (rounded to an integer F_ECH)");
  note(s_.clock != LoopClock::millis, "firmware.clock");
  note(s_.loop_cost_us != 0, "firmware.loop_cost_us");
  note(s_.firmware_preset != "rig_sketch", "firmware.preset");
  note(s_.gyro_sensitivity_mdps_lsb != 0, "firmware.gyro_sensitivity_mdps_lsb");
  for (const auto& p : registerPresets())
    if (p.first == "rig_sketch") note(s_.registers != p.second, "firmware.registers");
  if (!ignored.empty())
    stats.warnings.push_back(tr(s_.lang,
                                "PIL: the sketch runs on millis() with lsm6ds3DefaultSettings (its build takes F_ECH, "
                                "CAL_SAMPLES, CAL_ACCEL, PRINT_EVERY from the scenario); ignored: ",
                                "PIL : le programme tourne sur millis() avec lsm6ds3DefaultSettings (sa compilation prend "
                                "F_ECH, CAL_SAMPLES, CAL_ACCEL, PRINT_EVERY dans le scénario) ; ignorés : ") +
                             ignored);
  const double want = 1.0 / std::lround(s_.loop_hz);
  if (stats.pil_period_s > 1.05 * std::max(want, 1e-3 * std::floor(1000 * want)))
  {
    const Lang L = s_.lang;
    std::string period = std::to_string(stats.pil_period_s * 1e3).substr(0, 5);
    if (L == Lang::fr) std::replace(period.begin(), period.end(), '.', ',');
    stats.warnings.push_back(
        tr(L, "PIL: the loop ran every ", "PIL : la boucle a tourné toutes les ") + period +
        tr(L, " ms after calibration, not the ", " ms après l'étalonnage, et non toutes les ") +
        std::to_string(1000 / std::lround(s_.loop_hz)) +
        tr(L, " ms the sketch asks for: its passes cost more", " ms que demande le programme : ses passages durent plus") +
        (s_.madgwick_fixed_step ? tr(L, "; Madgwick's fixed begin(F_ECH) step then under-integrates",
                                     " ; le pas fixe de begin(F_ECH) de Madgwick intègre alors trop peu")
                                : tr(L, " (every filter steps the measured dt)", " (chaque filtre avance du dt mesuré)")));
  }
  if (bad_lines_)
    stats.warnings.push_back(tr(s_.lang, "PIL: ", "PIL : ") + std::to_string(bad_lines_) +
                             tr(s_.lang, " malformed E lines on the serial port", " lignes E mal formées sur le port série"));
  if (uno_->serial().find("not found") != std::string::npos)
    stats.warnings.push_back(tr(s_.lang, "PIL: the sketch did not find the LSM6DS3 (see serial.txt)",
                                "PIL : le programme n'a pas trouvé le LSM6DS3 (voir serial.txt)"));
  fillLoopStats(stats);
}

void PilFirmware::fillLoopStats(SimStats& stats) const {
  stats.pil_uart_bytes = static_cast<long long>(uno_->stats().uart_bytes);
  const avr::UnoStats& u = uno_->stats();
  if (u.loop_calls > 1 && uno_->cycle() > u.loop_first_cycle)
    stats.pil_cpu_load = static_cast<double>(u.loop_busy_cycles) / static_cast<double>(uno_->cycle() - u.loop_first_cycle);
  stats.pil_loop_calls = static_cast<long long>(u.loop_calls);
  stats.pil_twi_bytes = static_cast<long long>(uno_->stats().twi_bytes);
}

}  // namespace imubench
