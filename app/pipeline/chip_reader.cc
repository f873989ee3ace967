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
void burstWarning(const Lsm6ds3Chip& chip, const ImuRow& last, const Lsm6ds3* dev, SimStats& stats) {
  const Lsm6ds3Registers& r = chip.registers();
  stats.bursts_without_increment = r.burstsWithoutIncrement();
  if (stats.bursts_without_increment == 0) return;
  std::string which;
  for (int a = 0; a < 128; ++a) {
    const long long k = r.burstsWithoutIncrement(static_cast<uint8_t>(a));
    if (k == 0) continue;
    char part[120];
    std::snprintf(part, sizeof(part), "%s%s (0x%02X) %d times in each of %lld", which.empty() ? "" : ", ",
                  registerName(static_cast<uint8_t>(a)), a, r.burstLengthWithoutIncrement(static_cast<uint8_t>(a)), k);
    which += part;
  }
  char temp_note[64] = "";
  if (chip.samplesGyro() + chip.samplesAccel() > 0)  // the data-ready reads happened: `last` is the last
    std::snprintf(temp_note, sizeof(temp_note), " (the last temperature read %.0f degC)",
                  static_cast<double>(last.temp_c));
  char msg[900];
  std::snprintf(msg, sizeof(msg),
                "IF_INC is off (CTRL3_C 0x%02X): %lld multi-byte reads returned their first register repeated "
                "instead of consecutive registers (%s), so every int16 is one byte twice and the three axes read "
                "equal%s; the firmware's driver saw identical bytes in %lu of its %lu bursts. The estimates are "
                "meaningless and are not scored: set IF_INC (CTRL3_C bit 2)",
                r.value(reg::CTRL3_C), stats.bursts_without_increment, which.c_str(), temp_note,
                dev ? static_cast<unsigned long>(dev->identicalBursts) : 0ul,
                dev ? static_cast<unsigned long>(dev->bursts) : 0ul);
  stats.warnings.insert(stats.warnings.begin(), msg);
  stats.unscored = "IF_INC is off: every burst read returned one register repeated";
}

}  // namespace

void summariseChip(const Lsm6ds3Chip& chip, const ImuRow& last, const Lsm6ds3* dev, SimStats& stats) {
  const ChipConfig& c = chip.config();
  stats.chip_config = describeConfig(chip.registers(), c);
  stats.gyro_fs_dps = c.fs_g_dps;
  stats.accel_fs_g = c.fs_xl_g;
  stats.odr_xl_hz = c.odr_xl_hz;
  stats.chip_draw = describeDraw(chip.gyroErrors().draw(), chip.accelErrors().draw(), chip.tempOffset());
  stats.gyro_samples = chip.samplesGyro();
  stats.accel_samples = chip.samplesAccel();
  stats.gyro_clipped = chip.clippedGyro();
  stats.accel_clipped = chip.clippedAccel();
  burstWarning(chip, last, dev, stats);
  for (const auto& m : chip.registers().misuse()) stats.warnings.push_back("register misuse: " + m.what);
  if (chip.registers().misuseCount() > static_cast<long long>(chip.registers().misuse().size()))
    stats.warnings.push_back("register misuse: " + std::to_string(chip.registers().misuseCount()) + " in all");
  if (stats.gyro_clipped)
    stats.warnings.push_back("gyro saturated (+-" + std::to_string(static_cast<int>(c.fs_g_dps)) + " dps) in " +
                             std::to_string(stats.gyro_clipped) + " of " + std::to_string(stats.gyro_samples) +
                             " samples");
  if (stats.accel_clipped)
    stats.warnings.push_back("accelerometer saturated (+-" + std::to_string(static_cast<int>(c.fs_xl_g)) + " g) in " +
                             std::to_string(stats.accel_clipped) + " of " + std::to_string(stats.accel_samples) +
                             " samples");
  if (stats.gyro_samples == 0 && stats.accel_samples == 0)
    stats.warnings.push_back("the chip produced no sample: both sensors are in power-down (ODR 0000)");
  else if (stats.gyro_samples == 0)
    stats.warnings.push_back(std::string("the gyro produced no sample (") +
                             (c.g_sleep ? "SLEEP_G set in CTRL4_C" : "ODR_G 0000: power-down") +
                             "): its outputs read 0 all run");
  else if (stats.accel_samples == 0)
    stats.warnings.push_back(
        "the accelerometer produced no sample (ODR_XL 0000: power-down): its outputs read 0 all run");
}

}  // namespace imubench
