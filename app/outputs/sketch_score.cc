#include "app/outputs/sketch_score.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "app/util/lang.h"
#include "estimators/accel_tilt.h"
#include "sim/attitude.h"

namespace imubench {

SerialTable serialTable(const SimStats& st) {
  SerialTable t;
  for (const auto& l : st.serial_lines) t.addLine(l.t, l.text);
  return t;
}

double trueSketchAngle(const Eigen::Quaterniond& qin, const std::string& convention, int axis) {
  const Eigen::Quaterniond q = qin.normalized();
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  if (convention == "zyx" || convention == "madgwick") {
    double a = 0;
    if (axis == 0) a = std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
    if (axis == 1) a = std::asin(std::clamp(-2 * (x * z - w * y), -1.0, 1.0));
    if (axis == 2) a = std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
    return a / kDeg + (axis == 2 && convention == "madgwick" ? 180.0 : 0.0);
  }
  if (axis != 2 && convention.compare(0, 6, "choice") == 0) {
    // What a perfect accelerometer at rest reads [g]: the world's up in the body frame.
    const Eigen::Vector3d up = q.conjugate() * Eigen::Vector3d::UnitZ();
    float roll = 0, pitch = 0;
    accelTiltAngles(static_cast<uint8_t>(convention[6] - '0'),
                    ImuVector{static_cast<float>(up.x()), static_cast<float>(up.y()), static_cast<float>(up.z())}, &roll,
                    &pitch);
    return axis == 0 ? roll : pitch;
  }
  const Euler e = eulerFromQuat(q);
  return (axis == 0 ? e.roll : axis == 1 ? e.pitch : e.yaw) / kDeg;
}

bool sketchAngleUndefined(const Eigen::Quaterniond& qin, const std::string& convention, int axis) {
  const Eigen::Quaterniond q = qin.normalized();
  const double sin5 = std::sin(5 * kDeg);
  if (convention.compare(0, 6, "choice") == 0) {
    if (axis == 2) return std::fabs(std::cos(eulerFromQuat(q).roll)) < sin5;
    const Eigen::Vector3d up = q.conjugate() * Eigen::Vector3d::UnitZ();
    const ImuVector a{static_cast<float>(up.x()), static_cast<float>(up.y()), static_cast<float>(up.z())};
    if (!accelTiltSingular(static_cast<uint8_t>(convention[6] - '0'), a)) return false;
    // which of the two is undefined: choice 1's pitch (roll +-90), choice 2's roll (pitch +-90), choice 3 both
    if (convention == "choice1") return axis == 1;
    if (convention == "choice2") return axis == 0;
    return true;
  }
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  if (convention == "zyx" || convention == "madgwick") {  // middle angle: pitch; roll and yaw undefined at +-90
    const double sp = std::clamp(-2 * (x * z - w * y), -1.0, 1.0);
    return axis != 1 && std::sqrt(1 - sp * sp) < sin5;
  }
  return axis != 0 && std::fabs(std::cos(eulerFromQuat(q).roll)) < sin5;  // course: roll the middle angle
}

namespace {

double wrap180(double d) {
  d = std::fmod(d, 360.0);
  if (d > 180) d -= 360;
  if (d <= -180) d += 360;
  return d;
}

}  // namespace

SketchScore scoreSketch(const Scenario& s, const SimStats& st, const SerialTable& table) {
  SketchScore sc;
  sc.convention = s.serial_angles.convention;
  sc.lines = table.lineCount();
  sc.value_lines = table.valueLines();
  sc.labels.assign(table.columns().begin() + 1, table.columns().end());
  sc.mapped = s.serial_angles.any();
  if (!sc.mapped) return sc;
  const std::string* labels[3] = {&s.serial_angles.roll, &s.serial_angles.pitch, &s.serial_angles.yaw};
  const char* axes[3] = {"roll", "pitch", "yaw"};
  for (int k = 0; k < 3; ++k)
    if (!labels[k]->empty()) {
      SketchAngleScore a;
      a.axis = axes[k];
      a.label = *labels[k];
      sc.angles.push_back(a);
    }
  for (const auto& line : st.serial_lines) {
    if (line.unterminated) continue;  // in serial.csv, not scored: its values span the run, its instant is its end
    const std::vector<SerialValue> v = parseSerialLine(line.text);
    if (v.empty()) continue;
    for (auto& a : sc.angles) {
      const int axis = a.axis == "roll" ? 0 : a.axis == "pitch" ? 1 : 2;
      for (const auto& sv : v)
        if (sv.label == a.label) {  // the first value of the label in the line, as serial.csv keeps it
          a.t.push_back(line.t);
          a.printed.push_back(sv.value);
          a.truth.push_back(trueSketchAngle(line.q_true, sc.convention, axis));
          a.truth_course.push_back(trueSketchAngle(line.q_true, "course", axis));
          a.still.push_back(line.still);
          const bool undefined = sketchAngleUndefined(line.q_true, sc.convention, axis);
          a.early_samples += line.before_data;
          a.undefined_samples += !line.before_data && undefined;
          a.scored.push_back(!line.before_data && !undefined);
          break;
        }
    }
  }
  for (auto& a : sc.angles) {
    double sum2 = 0, max = 0, ssum2 = 0, smax = 0, sum = 0;
    size_t n = 0, ns = 0;
    for (size_t k = 0; k < a.t.size(); ++k) {
      const double e = wrap180(a.printed[k] - a.truth[k]);
      if (!a.scored[k] || !std::isfinite(e)) continue;  // early, undefined, nan / inf: counted, not in the error
      sum += e;
      sum2 += e * e;
      max = std::max(max, std::fabs(e));
      ++n;
      if (a.still[k]) {
        ssum2 += e * e;
        smax = std::max(smax, std::fabs(e));
        ++ns;
      }
    }
    a.samples = a.t.size();
    a.still_samples = ns;
    if (n) {
      a.rms_deg = std::sqrt(sum2 / static_cast<double>(n));
      a.max_deg = max;
      a.mean_deg = sum / static_cast<double>(n);
    }
    if (ns) {
      a.still_rms_deg = std::sqrt(ssum2 / static_cast<double>(ns));
      a.still_max_deg = smax;
    }
  }
  return sc;
}

std::vector<std::string> sketchWarnings(const SketchScore& sc, const SerialTable& table) {
  std::vector<std::string> w;
  std::string read;
  for (size_t k = 0; k < sc.labels.size() && k < 12; ++k) read += (k ? ", " : "") + std::string("'") + sc.labels[k] + "'";
  if (sc.labels.size() > 12) read += ", ...";
  for (const auto& a : sc.angles)
    if (a.samples == 0 && std::find(sc.labels.begin(), sc.labels.end(), a.label) != sc.labels.end())
      w.push_back("sketch: the label '" + a.label + "' (" + a.axis + ") was printed only in a line never ended " +
                  "(no println): nothing scored for " + a.axis);
    else if (a.samples == 0)
      w.push_back("sketch: the label '" + a.label + "' (" + a.axis + ", outputs.serial.angles) was never printed: " +
                  (read.empty() ? std::string("no line carried a value") : "the labels read were " + read) +
                  "; nothing scored for " + a.axis);
  if (table.droppedLabels() > 0)
    w.push_back("sketch: serial.csv keeps the first " + std::to_string(SerialTable::kMaxLabels) + " labels; " +
                std::to_string(table.droppedLabels()) + " values of later labels are only in serial.txt (the mapped " +
                "angles are scored from every line all the same)");
  return w;
}

nlohmann::ordered_json sketchJson(const Scenario& s, const SimStats& st, const SketchScore& sc) {
  auto r = [](double v) -> nlohmann::ordered_json {
    if (!std::isfinite(v)) return nullptr;
    return std::round(v * 1e6) / 1e6;
  };
  nlohmann::ordered_json j;
  j["sketch"] = s.sketch;
  j["name"] = st.sketch_name;
  j["flash_bytes"] = st.sketch_flash_bytes;
  j["ram_bytes"] = st.sketch_ram_bytes;
  j["serial_bytes"] = st.pil_uart_bytes;
  j["lines"] = sc.lines;
  j["value_lines"] = sc.value_lines;
  j["labels"] = sc.labels;
  j["loop_hz"] = st.pil_period_s > 0 ? r(1.0 / st.pil_period_s) : nlohmann::ordered_json(nullptr);
  j["convention"] = sc.convention;
  j["angles"] = nlohmann::ordered_json::object();
  for (const auto& a : sc.angles) {
    nlohmann::ordered_json o;
    o["label"] = a.label;
    o["samples"] = a.samples;
    o["rms_deg"] = r(a.rms_deg);
    o["max_deg"] = r(a.max_deg);
    o["mean_deg"] = r(a.mean_deg);
    o["still_samples"] = a.still_samples;
    o["still_rms_deg"] = r(a.still_rms_deg);
    o["still_max_deg"] = r(a.still_max_deg);
    o["early_samples"] = a.early_samples;          // before the chip's first sample: not scored
    o["undefined_samples"] = a.undefined_samples;  // the angle undefined there: not scored
    j["angles"][a.axis] = o;
  }
  return j;
}

std::string sketchReport(const Scenario& s, const SimStats& st, const SketchScore& sc) {
  const Lang L = s.lang;
  std::ostringstream r;
  auto num = [L](double v, int d) { return std::isfinite(v) ? number(L, v, d) : std::string("—"); };
  r << tr(L, "\n## Your sketch\n\n", "\n## Votre programme\n\n");
  r << "`" << s.sketch << "`: " << st.sketch_flash_bytes << tr(L, " bytes of flash, ", " octets de flash, ")
    << st.sketch_ram_bytes << tr(L, " bytes of RAM (global variables). ", " octets de RAM (variables globales). ")
    << tr(L, "It printed ", "Il a affiché ") << sc.lines << tr(L, " lines (", " lignes (") << sc.value_lines
    << tr(L, " with values) on the serial port: serial.txt, serial.csv", " avec des valeurs) sur le port série : "
                                                                        "serial.txt, serial.csv")
    << (st.lcd_states.empty() ? "" : tr(L, "; the LCD: lcd.csv", " ; l'écran LCD : lcd.csv")) << ".\n\n";
  if (st.pil_period_s > 0)
    r << tr(L, "Its loop: a pass that read the chip every ", "Sa boucle : un passage qui lit la puce toutes les ")
      << num(st.pil_period_s * 1e3, 2) << " ms (" << num(1 / st.pil_period_s, 1) << " Hz), "
      << tr(L, "as its code costs on the 16 MHz ATmega328p (the reads at the I2C rate, the prints at the baud rate, "
               "its delays).\n\n",
            "ce que coûte son code sur l'ATmega328p à 16 MHz (les lectures au débit de l'I2C, les affichages au débit "
            "du port série, ses delay).\n\n");
  for (const auto& w : st.warnings)
    if (w.rfind("sketch: ", 0) == 0) r << "- **" << tr(L, "Warning", "Avertissement") << "**: " << w.substr(8) << "\n";
  r << "\n";
  if (!sc.labels.empty()) {
    r << tr(L, "Labels read from its lines: ", "Étiquettes lues dans ses lignes : ");
    for (size_t k = 0; k < sc.labels.size(); ++k) r << (k ? ", " : "") << "`" << sc.labels[k] << "`";
    r << ".\n\n";
  }
  if (!sc.mapped) {
    r << tr(L, "No label is mapped to an angle (outputs.serial.angles): nothing scored.\n",
            "Aucune étiquette n'est associée à un angle (outputs.serial.angles) : rien n'est évalué.\n");
    return r.str();
  }
  r << tr(L, "Printed angles against the truth (convention ", "Angles affichés comparés aux vrais (convention ")
    << sc.convention << tr(L, "; at the instant each line left the serial port):\n\n",
                           " ; à l'instant où chaque ligne a quitté le port série) :\n\n");
  r << tr(L, "| angle | label | lines | not scored: before data / undefined | RMS error | max error | mean error | "
             "at rest: lines | at rest: RMS |\n",
          "| angle | étiquette | lignes | non notées : avant les données / indéfini | erreur RMS | erreur max | "
          "erreur moyenne | au repos : lignes | au repos : RMS |\n");
  r << "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& a : sc.angles) {
    const char* name = a.axis == "roll" ? tr(L, "roll", "roulis") : a.axis == "pitch" ? tr(L, "pitch", "tangage")
                                                                                      : tr(L, "yaw", "lacet");
    r << "| " << name << " | `" << a.label << "` | " << a.samples << " | " << a.early_samples << " / "
      << a.undefined_samples << " | " << num(a.rms_deg, 2) << "° | "
      << num(a.max_deg, 2) << "° | " << num(a.mean_deg, 2) << "° | " << a.still_samples << " | "
      << num(a.still_rms_deg, 2) << "° |\n";
  }
  r << "\n"
    << tr(L, "Not scored: the lines printed before the sketch's first read of the chip after its first sample (the "
             "output registers read 0 until then, on a real board too), and those where the angle is undefined in "
             "the convention (within 5° of its singularity, e.g. choice 1's TANGAGE at ROULIS ±90°).\n",
          "Non notées : les lignes affichées avant la première lecture de la centrale qui suit son premier "
          "échantillon (les registres de sortie valent 0 jusque-là, sur une vraie carte aussi), et celles où l'angle "
          "n'est pas défini dans la convention (à moins de 5° de sa singularité, par ex. le TANGAGE du choix n°1 à "
          "ROULIS ±90°).\n");
  return r.str();
}

}  // namespace imubench
