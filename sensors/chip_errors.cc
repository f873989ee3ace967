#include "sensors/chip_errors.h"

#include "sim/attitude.h"

namespace imubench {

const std::vector<ChipErrorKey>& chipErrorKeys() {
  constexpr double kD = kDeg, kG = kStandardGravity;
  using C = ChipParams;
  using T = TriadParams;
  // Table 3 (typ.): noise density 7 mdps/sqrt(Hz) and 90 ug/sqrt(Hz) (high-performance); zero-rate level +-10 dps,
  // zero-g level +-40 mg; their temperature drift +-0.05 dps/degC, +-0.5 mg/degC; sensitivity change over -40..+85 degC
  // +-1.5 % (gyro) and +-1 % (accel), i.e. per degC over the 65 degC from 25 to the extremes. Not in the datasheet,
  // assumed (docs/chip-model.md): 1 % sensitivity tolerance and 0.5 % cross-axis terms; bias instability and random walk off;
  // temperature sensor offset +-15 degC read as 3 sigma.
  static const std::vector<ChipErrorKey> keys = {
      {"gyro_noise_dps_rthz", &C::gyro, &T::noise_density, nullptr, kD, 0.007, 1},
      {"gyro_bias_dps", &C::gyro, &T::bias_sigma, nullptr, kD, 10, 100},
      {"gyro_bias_instability_dps", &C::gyro, &T::bias_instability, nullptr, kD, 0, 10},
      {"gyro_bias_corr_s", &C::gyro, &T::bias_corr_s, nullptr, 1, 100, 1e6},
      {"gyro_random_walk_dps_rts", &C::gyro, &T::random_walk, nullptr, kD, 0, 10},
      {"gyro_scale", &C::gyro, &T::scale_sigma, nullptr, 1, 0.01, 0.5},
      {"gyro_cross_axis", &C::gyro, &T::cross_axis_sigma, nullptr, 1, 0.005, 0.5},
      {"gyro_bias_tempco_dps_per_c", &C::gyro, &T::bias_tempco_sigma, nullptr, kD, 0.05, 10},
      {"gyro_scale_tempco_per_c", &C::gyro, &T::scale_tempco_sigma, nullptr, 1, 0.015 / 65, 0.01},
      {"accel_noise_g_rthz", &C::accel, &T::noise_density, nullptr, kG, 90e-6, 0.1},
      {"accel_bias_g", &C::accel, &T::bias_sigma, nullptr, kG, 0.040, 1},
      {"accel_bias_instability_g", &C::accel, &T::bias_instability, nullptr, kG, 0, 1},
      {"accel_bias_corr_s", &C::accel, &T::bias_corr_s, nullptr, 1, 100, 1e6},
      {"accel_random_walk_g_rts", &C::accel, &T::random_walk, nullptr, kG, 0, 1},
      {"accel_scale", &C::accel, &T::scale_sigma, nullptr, 1, 0.01, 0.5},
      {"accel_cross_axis", &C::accel, &T::cross_axis_sigma, nullptr, 1, 0.005, 0.5},
      {"accel_bias_tempco_g_per_c", &C::accel, &T::bias_tempco_sigma, nullptr, kG, 0.0005, 0.1},
      {"accel_scale_tempco_per_c", &C::accel, &T::scale_tempco_sigma, nullptr, 1, 0.01 / 65, 0.01},
      {"temp_offset_c", nullptr, nullptr, &C::temp_offset_sigma_c, 1, 5, 50},
  };
  return keys;
}

void setChipError(ChipParams& p, const ChipErrorKey& k, double value) {
  if (k.triad)
    (p.*k.triad).*k.term = value * k.to_si;
  else
    p.*k.own = value * k.to_si;
}

}  // namespace imubench
