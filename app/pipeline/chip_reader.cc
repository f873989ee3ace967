#include "app/pipeline/chip_reader.h"

#include <cstdio>
#include <string>

#include "app/pipeline/pil_run.h"
#include "sensors/config.h"
#include "sim/attitude.h"

namespace imubench {

ChipReader::ChipReader(const Scenario& s, Lsm6ds3& dev, const PilFirmware* pil)
    : dev_(dev),
      pil_(pil),
      rig_(s.setup == SetupKind::rig),
      pot_roll_(PotentiometerParams::rigRoll(), s.seed, "roll"),
      pot_pitch_(PotentiometerParams::rigPitch(), s.seed, "pitch") {}

const ImuRow& ChipReader::read(const ChipEvent& ev, const TruthSample& truth) {
  if (pil_) {
    pil_->imuRow(ev, row_);
    return row_;
  }
  uint8_t status = 0;
  bus_ok_ &= lsm6ds3ReadStatus(&dev_, &status) == LSM6DS3_OK;
  bus_ok_ &= lsm6ds3ReadGyroRaw(&dev_, row_.raw_g) == LSM6DS3_OK;
  bus_ok_ &= lsm6ds3ReadAccelRaw(&dev_, row_.raw_a) == LSM6DS3_OK;
  bus_ok_ &= lsm6ds3ReadTempRaw(&dev_, &row_.raw_temp) == LSM6DS3_OK;
  row_.t = ev.t;
  row_.new_g = status & LSM6DS3_STATUS_GDA;
  row_.new_xl = status & LSM6DS3_STATUS_XLDA;
  for (int k = 0; k < 3; ++k) {
    row_.g_dps[k] = lsm6ds3GyroDps(&dev_, row_.raw_g[k]);
    row_.a_g[k] = lsm6ds3AccelG(&dev_, row_.raw_a[k]);
  }
  row_.temp_c = lsm6ds3TempC(&dev_, row_.raw_temp);
  row_.has_pots = rig_;
  if (rig_) {
    row_.pot_roll = pot_roll_.read(truth.joints[1] / kDeg);
    row_.pot_pitch = pot_pitch_.read(truth.joints[2] / kDeg);
  }
  return row_;
}

namespace {

// IF_INC off: every burst returned its first register repeated. The run says so first, and is not scored.
void burstWarning(const Lsm6ds3Chip& chip, const ImuRow& last, const Lsm6ds3* dev, Lang L, SimStats& stats) {
  const Lsm6ds3Registers& r = chip.registers();
  stats.bursts_without_increment = r.burstsWithoutIncrement();
  if (stats.bursts_without_increment == 0) return;
  std::string which;
  for (int a = 0; a < 128; ++a) {
    const long long k = r.burstsWithoutIncrement(static_cast<uint8_t>(a));
    if (k == 0) continue;
    char part[160];
    std::snprintf(part, sizeof(part), tr(L, "%s%s (0x%02X) %d times in each of %lld", "%s%s (0x%02X) répété %d fois dans chacune de ses %lld lectures"),
                  which.empty() ? "" : ", ", registerName(static_cast<uint8_t>(a)), a,
                  r.burstLengthWithoutIncrement(static_cast<uint8_t>(a)), k);
    which += part;
  }
  std::string temp_note;
  if (chip.samplesGyro() + chip.samplesAccel() > 0)  // the data-ready reads happened: `last` is the last
    temp_note = tr(L, " (the last temperature read ", " (la dernière température lue vaut ") +
                number(L, static_cast<double>(last.temp_c), 0) + tr(L, " degC)", " °C)");
  char reg3[8];
  std::snprintf(reg3, sizeof reg3, "0x%02X", r.value(reg::CTRL3_C));
  const std::string bursts = std::to_string(stats.bursts_without_increment);
  const std::string seen = std::to_string(dev ? static_cast<unsigned long>(dev->identicalBursts) : 0ul);
  const std::string all = std::to_string(dev ? static_cast<unsigned long>(dev->bursts) : 0ul);
  if (L == Lang::fr)
    stats.warnings.insert(
        stats.warnings.begin(),
        "IF_INC est à 0 (CTRL3_C = " + std::string(reg3) + ") : " + bursts +
            " lectures de plusieurs octets ont rendu leur premier registre répété au lieu des registres consécutifs (" +
            which + "), si bien que chaque int16 est le même octet deux fois et que les trois axes lisent la même "
            "valeur" + temp_note + " ; le pilote du firmware a vu des octets identiques dans " + seen + " lectures groupées sur " +
            all + ". Les estimations n'ont pas de sens et ne sont pas notées : mettre IF_INC à 1 (bit 2 "
            "de CTRL3_C)");
  else
    stats.warnings.insert(
        stats.warnings.begin(),
        "IF_INC is off (CTRL3_C " + std::string(reg3) + "): " + bursts +
            " multi-byte reads returned their first register repeated instead of consecutive registers (" + which +
            "), so every int16 is one byte twice and the three axes read equal" + temp_note +
            "; the firmware's driver saw identical bytes in " + seen + " of its " + all +
            " bursts. The estimates are meaningless and are not scored: set IF_INC (CTRL3_C bit 2)");
  stats.unscored = "IF_INC is off: every burst read returned one register repeated";
  stats.unscored_fr = "IF_INC est à 0 : chaque lecture groupée a rendu un seul registre répété";
}

// A register write the datasheet does not allow, in the reader's language.
std::string misuseText(const Lsm6ds3Registers::Misuse& m, Lang L) {
  if (L == Lang::en) return m.what;
  char hex[8], bits[8];
  std::snprintf(hex, sizeof hex, "0x%02X", m.address);
  std::snprintf(bits, sizeof bits, "0x%02X", m.bits);
  const char* name = registerName(m.address);
  switch (m.kind) {
    case Lsm6ds3Registers::Misuse::reserved_address: return std::string("écriture à l'adresse réservée ") + hex;
    case Lsm6ds3Registers::Misuse::read_only:
      return std::string("écriture dans le registre en lecture seule ") + name + " (" + hex + ")";
    case Lsm6ds3Registers::Misuse::reserved_bits:
      return std::string("écriture des bits réservés ") + bits + " dans " + name + " (" + hex + ")";
  }
  return m.what;
}

}  // namespace

void summariseChip(const Lsm6ds3Chip& chip, const ImuRow& last, const Lsm6ds3* dev, Lang L, SimStats& stats) {
  const ChipConfig& c = chip.config();
  stats.chip = summariseConfig(chip.registers(), c);
  stats.chip.gyro = chip.gyroErrors().draw();
  stats.chip.accel = chip.accelErrors().draw();
  stats.chip.temp_offset_c = chip.tempOffset();
  stats.gyro_fs_dps = c.fs_g_dps;
  stats.accel_fs_g = c.fs_xl_g;
  stats.odr_xl_hz = c.odr_xl_hz;
  stats.gyro_samples = chip.samplesGyro();
  stats.accel_samples = chip.samplesAccel();
  stats.gyro_clipped = chip.clippedGyro();
  stats.accel_clipped = chip.clippedAccel();
  burstWarning(chip, last, dev, L, stats);
  const std::string misuse = tr(L, "register misuse: ", "registre mal utilisé : ");
  for (const auto& m : chip.registers().misuse()) stats.warnings.push_back(misuse + misuseText(m, L));
  if (chip.registers().misuseCount() > static_cast<long long>(chip.registers().misuse().size()))
    stats.warnings.push_back(misuse + std::to_string(chip.registers().misuseCount()) + tr(L, " in all", " en tout"));
  const std::string of = tr(L, " of ", " des ");
  if (stats.gyro_clipped)
    stats.warnings.push_back(tr(L, "gyro saturated (+-", "gyromètre saturé (±") +
                             std::to_string(static_cast<int>(c.fs_g_dps)) + tr(L, " dps) in ", " °/s) sur ") +
                             std::to_string(stats.gyro_clipped) + of + std::to_string(stats.gyro_samples) +
                             tr(L, " samples", " échantillons"));
  if (stats.accel_clipped)
    stats.warnings.push_back(tr(L, "accelerometer saturated (+-", "accéléromètre saturé (±") +
                             std::to_string(static_cast<int>(c.fs_xl_g)) + tr(L, " g) in ", " g) sur ") +
                             std::to_string(stats.accel_clipped) + of + std::to_string(stats.accel_samples) +
                             tr(L, " samples", " échantillons"));
  if (stats.gyro_samples == 0 && stats.accel_samples == 0)
    stats.warnings.push_back(tr(L, "the chip produced no sample: both sensors are in power-down (ODR 0000)",
                                "la puce n'a produit aucun échantillon : les deux capteurs sont à l'arrêt (power-down, "
                                "ODR 0000)"));
  else if (stats.gyro_samples == 0)
    stats.warnings.push_back(std::string(tr(L, "the gyro produced no sample (", "le gyromètre n'a produit aucun échantillon (")) +
                             (c.g_sleep ? tr(L, "SLEEP_G set in CTRL4_C", "SLEEP_G à 1 dans CTRL4_C")
                                        : tr(L, "ODR_G 0000: power-down", "ODR_G 0000 : arrêt, power-down")) +
                             tr(L, "): its outputs read 0 all run", ") : ses sorties valent 0 pendant toute la simulation"));
  else if (stats.accel_samples == 0)
    stats.warnings.push_back(tr(L, "the accelerometer produced no sample (ODR_XL 0000: power-down): its outputs read 0 all run",
                                "l'accéléromètre n'a produit aucun échantillon (ODR_XL 0000 : arrêt, power-down) : ses "
                                "sorties valent 0 pendant toute la simulation"));
}

namespace {

// The numbers of the chip's text: printf's "%.Nf" (or "%+.Nf" with sign) in English, the same with a decimal comma in
// French.
std::string num(Lang l, double v, int decimals, bool sign = false) {
  char buf[64];
  std::snprintf(buf, sizeof buf, sign ? "%+.*f" : "%.*f", decimals, v);
  std::string s = buf;
  if (l == Lang::fr)
    for (char& ch : s)
      if (ch == '.') ch = ',';
  return s;
}

// Three values: "+1.000, -2.000, +3.000" (en), "+1,000 ; -2,000 ; +3,000" (fr: the comma is the decimal separator).
std::string triple(Lang l, double a, double b, double c, int decimals) {
  const char* sep = tr(l, ", ", " ; ");
  return num(l, a, decimals, true) + sep + num(l, b, decimals, true) + sep + num(l, c, decimals, true);
}

}  // namespace

std::string describeConfig(const ChipSummary& s, Lang l) {
  if (!s.known) return "";
  const ChipConfig& c = s.config;
  char regs[256];
  std::snprintf(regs, sizeof(regs),
                "CTRL1_XL 0x%02X, CTRL2_G 0x%02X, CTRL3_C 0x%02X, CTRL4_C 0x%02X, CTRL6_C 0x%02X, CTRL7_G 0x%02X, "
                "CTRL8_XL 0x%02X, CTRL9_XL 0x%02X, CTRL10_C 0x%02X, ORIENT_CFG_G 0x%02X\n",
                s.ctrl[0], s.ctrl[1], s.ctrl[2], s.ctrl[3], s.ctrl[4], s.ctrl[5], s.ctrl[6], s.ctrl[7], s.ctrl[8],
                s.ctrl[9]);
  const char* pm = tr(l, "+-", "±");
  const std::string perf_xl = c.xl_high_performance ? tr(l, "high-performance mode", "mode haute performance")
                                                    : tr(l, "normal/low-power mode", "mode normal/basse consommation");
  const std::string perf_g = c.g_high_performance ? tr(l, "high-performance mode", "mode haute performance")
                                                  : tr(l, "normal/low-power mode", "mode normal/basse consommation");
  std::string out = regs;
  out += tr(l, "accel: ", "accéléromètre : ");
  if (c.odr_xl_hz == 0) out += tr(l, "power-down, ", "arrêt (power-down), ");
  out += num(l, c.odr_xl_hz, 0) + " Hz, " + pm + num(l, c.fs_xl_g, 0) + " g (" + num(l, c.sens_xl_g * 1e3, 3) +
         " mg/LSB), " + perf_xl + tr(l, ", anti-alias ", ", filtre anti-repliement ") + num(l, c.aa_xl_hz, 0) + " Hz";
  if (c.lpf2_xl) out += tr(l, ", LPF2 on", ", LPF2 activé");
  if (c.hp_xl) out += tr(l, ", high-pass on", ", passe-haut activé");
  out += tr(l, "\ngyro:  ", "\ngyromètre : ");
  if (c.odr_g_hz == 0) out += tr(l, "power-down, ", "arrêt (power-down), ");
  else if (c.g_sleep)
    out += tr(l, "sleep (CTRL4_C SLEEP_G: no samples, outputs frozen), ODR_G set to ",
              "veille (CTRL4_C SLEEP_G : aucun échantillon, sorties figées), ODR_G réglé à ");
  out += num(l, c.odr_g_hz, 0) + " Hz, " + pm + num(l, c.fs_g_dps, 0) + tr(l, " dps (", " °/s (") +
         num(l, c.sens_g_dps * 1e3, 3) + " mdps/LSB), " + perf_g + tr(l, ", low-pass ", ", filtre passe-bas ") +
         num(l, c.lpf_g_hz, 1) + " Hz";
  if (c.hp_g) out += tr(l, ", high-pass on", ", passe-haut activé");
  out += tr(l, "\ninterface: ", "\ninterface : ");
  out += "IF_INC " + std::to_string(c.if_inc ? 1 : 0) + ", BLE " + std::to_string(c.ble ? 1 : 0) + ", BDU " +
         std::to_string(c.bdu ? 1 : 0) + "\n";
  return out;
}

std::string describeDraw(const ChipSummary& s, Lang l) {
  if (!s.known) return "";
  const TriadDraw &g = s.gyro, &a = s.accel;
  std::string out;
  out += tr(l, "gyro turn-on bias (X, Y, Z): ", "biais à la mise sous tension du gyromètre (X ; Y ; Z) : ");
  out += triple(l, g.bias[0] / kDeg, g.bias[1] / kDeg, g.bias[2] / kDeg, 3);
  out += tr(l, " dps; sensitivity error ", " °/s — erreur de sensibilité : ");
  out += triple(l, 100 * (g.gain(0, 0) - 1), 100 * (g.gain(1, 1) - 1), 100 * (g.gain(2, 2) - 1), 3) + " %\n";
  out += tr(l, "accel turn-on bias (X, Y, Z): ",
            "biais à la mise sous tension de l'accéléromètre (X ; Y ; Z) : ");
  out += triple(l, a.bias[0] / kStandardGravity * 1e3, a.bias[1] / kStandardGravity * 1e3,
              a.bias[2] / kStandardGravity * 1e3, 2);
  out += tr(l, " mg; sensitivity error ", " mg — erreur de sensibilité : ");
  out += triple(l, 100 * (a.gain(0, 0) - 1), 100 * (a.gain(1, 1) - 1), 100 * (a.gain(2, 2) - 1), 3) + " %\n";
  out += tr(l, "gyro bias drift ", "dérive du biais du gyromètre : ");
  out += triple(l, g.bias_tempco[0] / kDeg, g.bias_tempco[1] / kDeg, g.bias_tempco[2] / kDeg, 4);
  out += tr(l, " dps/degC; accel bias drift ",
            " °/s/°C — dérive du biais de l'accéléromètre : ");
  out += triple(l, a.bias_tempco[0] / kStandardGravity * 1e3,
              a.bias_tempco[1] / kStandardGravity * 1e3, a.bias_tempco[2] / kStandardGravity * 1e3, 3);
  out += tr(l, " mg/degC\n", " mg/°C\n");
  out += tr(l, "temperature sensor offset ", "décalage du capteur de température : ");
  out += num(l, s.temp_offset_c, 2, true) + tr(l, " degC\n", " °C\n");
  return out;
}

}  // namespace imubench
