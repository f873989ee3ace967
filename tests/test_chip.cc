// The virtual LSM6DS3's signal chain against the datasheet and analytic results: sensitivities and rounding,
// saturation, ODR sample counts, the gyro low-pass, white-noise Allan deviation N / sqrt(tau), per-device draws.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "sensors/allan.h"
#include "sensors/error_model.h"
#include "sensors/lsm6ds3.h"
#include "sensors/potentiometer.h"
#include "sensors/random.h"
#include "sim/attitude.h"

using namespace imubench;

namespace {

struct Bench {
  Lsm6ds3Chip chip;
  double fs;
  double t = 0;
  long long events = 0;
  explicit Bench(const ChipParams& p, double physics_hz = 1000, uint64_t seed = 1) : chip(p, seed, physics_hz), fs(physics_hz) {}
  void config(uint8_t ctrl1_xl, uint8_t ctrl2_g) {
    chip.registers().write(reg::CTRL1_XL, ctrl1_xl);
    chip.registers().write(reg::CTRL2_G, ctrl2_g);
  }
  // Feeds a constant input for `seconds`.
  void run(const Eigen::Vector3d& omega, const Eigen::Vector3d& f, double seconds,
           const std::function<void(const ChipEvent&)>& on = nullptr) {
    const long long n = std::llround(seconds * fs);
    for (long long i = 0; i < n; ++i) {
      ChipInput in;
      in.t = t;
      in.omega = omega;
      in.f = f;
      chip.feed(in, [&](const ChipEvent& e) {
        ++events;
        if (on) on(e);
      });
      t += 1.0 / fs;
    }
  }
};

const Eigen::Vector3d kFlat(0, 0, kStandardGravity);

}  // namespace

TEST(Chip, OneGQuantisesWithTheDatasheetSensitivity) {
  Bench b16(ChipParams::ideal());
  b16.config(0x64, 0x6C);  // +-16 g: 0.488 mg/LSB
  b16.run(Eigen::Vector3d::Zero(), kFlat, 0.1);
  EXPECT_EQ(b16.chip.registers().output(6), 2049);  // 1 / 0.000488 = 2049.2
  EXPECT_EQ(b16.chip.registers().output(4), 0);
  Bench b2(ChipParams::ideal());
  b2.config(0x60, 0x6C);  // +-2 g: 0.061 mg/LSB
  b2.run(Eigen::Vector3d::Zero(), kFlat, 0.1);
  EXPECT_EQ(b2.chip.registers().output(6), 16393);  // 1 / 0.000061 = 16393.4
  // 100 dps at +-2000 dps (70 mdps/LSB) and at +-245 dps (8.75 mdps/LSB).
  Bench g(ChipParams::ideal());
  g.config(0x64, 0x6C);
  g.run(Eigen::Vector3d(100 * kDeg, -100 * kDeg, 0), kFlat, 0.2);
  EXPECT_EQ(g.chip.registers().output(1), 1429);  // 100 / 0.070 = 1428.6
  EXPECT_EQ(g.chip.registers().output(2), -1429);
  Bench g245(ChipParams::ideal());
  g245.config(0x64, 0x60);
  g245.run(Eigen::Vector3d(100 * kDeg, 0, 0), kFlat, 0.2);
  EXPECT_EQ(g245.chip.registers().output(1), 11429);  // 100 / 0.00875 = 11428.6
}

TEST(Chip, SaturatesAtInt16) {
  Bench b(ChipParams::ideal());
  b.config(0x64, 0x6C);
  b.run(Eigen::Vector3d(3000 * kDeg, -3000 * kDeg, 0), Eigen::Vector3d(20 * kStandardGravity, -20 * kStandardGravity, kStandardGravity), 0.2);
  EXPECT_EQ(b.chip.registers().output(1), 32767);
  EXPECT_EQ(b.chip.registers().output(2), -32768);
  EXPECT_EQ(b.chip.registers().output(4), 32767);
  EXPECT_EQ(b.chip.registers().output(5), -32768);
  EXPECT_GT(b.chip.clippedGyro(), 0);
  EXPECT_GT(b.chip.clippedAccel(), 0);
  EXPECT_EQ(quantize(1e9, 1.0), 32767);
  EXPECT_EQ(quantize(-1e9, 1.0), -32768);
}

TEST(Chip, OdrClockGivesTheSampleCount) {
  Bench b(ChipParams::ideal());
  b.config(0x64, 0x6C);
  long long g = 0, a = 0;
  b.run(Eigen::Vector3d::Zero(), kFlat, 10.0, [&](const ChipEvent& e) {
    g += e.gyro;
    a += e.accel;
  });
  EXPECT_NEAR(g, 4160, 1);
  EXPECT_NEAR(a, 4160, 1);
  // 104 Hz accel with 833 Hz gyro, and a clock 1000 ppm fast.
  ChipParams p = ChipParams::ideal();
  p.clock_ppm = 1000;
  Bench c(p);
  c.config(0x40, 0x70);
  g = a = 0;
  c.run(Eigen::Vector3d::Zero(), kFlat, 10.0, [&](const ChipEvent& e) {
    g += e.gyro;
    a += e.accel;
  });
  EXPECT_NEAR(a, 1041, 1);  // 104 * 10 * 1.001
  EXPECT_NEAR(g, 8338, 1);
}

TEST(Chip, PowerDownFreezesOutputsAndRaisesNoDataReady) {
  Bench b(ChipParams::ideal());
  b.config(0x64, 0x6C);
  b.run(Eigen::Vector3d(10 * kDeg, 0, 0), kFlat, 0.1);
  const int16_t before = b.chip.registers().output(1);
  b.config(0x00, 0x00);
  uint8_t buf[6];
  b.chip.registers().read(reg::OUTX_L_G, 6, buf);
  b.chip.registers().read(reg::OUTX_L_XL, 6, buf);
  const long long events = b.events;
  b.run(Eigen::Vector3d(50 * kDeg, 0, 0), kFlat, 0.5);
  EXPECT_EQ(b.chip.registers().output(1), before);
  uint8_t st = 0;
  b.chip.registers().read(reg::STATUS_REG, 1, &st);
  EXPECT_EQ(st & (kXlda | kGda), 0);
  EXPECT_EQ(b.events, events);
}

TEST(Chip, GyroLowPassAttenuatesA300HzVibrationAsConfigured) {
  // 416 Hz ODR: the gyro's digital low-pass is at 135.9 Hz (AN4650), a 2nd-order Butterworth in imubench:
  // |H(300 Hz)| = 1 / sqrt(1 + (300 / 135.9)^4) = 0.2013. A 300 Hz rate of amplitude A aliases to 116 Hz at the
  // output; its RMS over many samples is |H| A / sqrt(2).
  const double fs = 20000, f = 300, A = 200;  // dps
  Bench b(ChipParams::ideal(), fs);
  b.config(0x64, 0x6C);
  double sum2 = 0;
  long long n = 0;
  const long long steps = static_cast<long long>(4 * fs);
  for (long long i = 0; i < steps; ++i) {
    ChipInput in;
    in.t = i / fs;
    in.omega = Eigen::Vector3d(A * kDeg * std::sin(2 * M_PI * f * in.t), 0, 0);
    in.f = kFlat;
    b.chip.feed(in, [&](const ChipEvent& e) {
      if (!e.gyro || in.t < 0.5) return;  // past the start-up transient
      const double dps = b.chip.registers().output(1) * 0.070;
      sum2 += dps * dps;
      ++n;
    });
  }
  const double gain = std::sqrt(sum2 / n) / (A / std::sqrt(2.0));
  std::printf("[ measured ] gain at 300 Hz %.4f (filter %.4f)\n", gain, 1.0 / std::sqrt(1 + std::pow(f / 135.9, 4)));
  EXPECT_NEAR(gain, 1.0 / std::sqrt(1 + std::pow(f / 135.9, 4)), 0.01);
}

TEST(Chip, WhiteNoiseAllanDeviationIsTheNoiseDensity) {
  // A static hour at the rig sketch's settings. The settled convention (docs/chip-model.md "Noise density", from ST's
  // documents; ST DT0064 Rev 1 p. 5: ARW = noise density): white noise of density N has the Allan deviation N / sqrt(tau),
  // 7 mdps and 90 ug at tau = 1 s, not the one-sided N / sqrt(2 tau) (4.95 mdps, 63.6 ug: 29 % lower). With M clusters
  // of tau the estimate's relative spread is at most 1 / sqrt(2 M): tau = 0.1 s (M = 36000) 0.4 %, 1 s (3600) 1.2 %,
  // 10 s (360) 3.7 %; the quantisation (70 mdps / sqrt(12) per sample at 416 Hz) adds about 1 % to the gyro's. The
  // bounds below (4 %, 5 %, 15 %) are about 4 sigma and all exclude the one-sided reading.
  ChipParams p = ChipParams::ideal();
  p.gyro.noise_density = 7e-3 * kDeg;
  p.accel.noise_density = 90e-6 * kStandardGravity;
  Bench b(p);
  b.config(0x64, 0x6C);
  std::vector<double> g[3], a[3];
  b.run(Eigen::Vector3d::Zero(), kFlat, 3600.0, [&](const ChipEvent& e) {
    const auto& r = b.chip.registers();
    if (e.gyro)
      for (int k = 0; k < 3; ++k) g[k].push_back(r.output(1 + k) * 0.070);  // dps
    if (e.accel)
      for (int k = 0; k < 3; ++k) a[k].push_back(r.output(4 + k) * 0.488e-3);  // g
  });
  const double odr = 416;
  const struct {
    double tau, tol;
  } taus[] = {{0.1, 0.04}, {1.0, 0.05}, {10.0, 0.15}};
  for (int k = 0; k < 3; ++k) {
    for (const auto& c : taus) {
      const double g_want = 7e-3 / std::sqrt(c.tau), a_want = 90e-6 / std::sqrt(c.tau);  // N / sqrt(tau)
      const double gt = allanDeviation(g[k], odr, c.tau), at = allanDeviation(a[k], odr, c.tau);
      EXPECT_NEAR(gt / g_want, 1.0, c.tol) << "gyro axis " << k << " tau " << c.tau << ": " << gt * 1e3 << " mdps";
      EXPECT_NEAR(at / a_want, 1.0, c.tol) << "accel axis " << k << " tau " << c.tau << ": " << at * 1e6 << " ug";
    }
    const double g1 = allanDeviation(g[k], odr, 1.0), a1 = allanDeviation(a[k], odr, 1.0);
    // Slope -1/2 on the log-log plot between 0.1 s and 1 s.
    const double slope_g = std::log10(g1 / allanDeviation(g[k], odr, 0.1));
    const double slope_a = std::log10(a1 / allanDeviation(a[k], odr, 0.1));
    EXPECT_NEAR(slope_g, -0.5, 0.03);
    EXPECT_NEAR(slope_a, -0.5, 0.03);
    std::printf("[ measured ] axis %d: gyro ADEV(0.1/1/10 s) %.2f / %.3f / %.3f mdps, slope %.3f; accel ADEV(1 s) %.2f ug, "
                "slope %.3f\n",
                k, allanDeviation(g[k], odr, 0.1) * 1e3, g1 * 1e3, allanDeviation(g[k], odr, 10.0) * 1e3, slope_g,
                a1 * 1e6, slope_a);
  }
  // The convention's own functions say the same.
  EXPECT_DOUBLE_EQ(whiteNoiseAllanDeviation(7e-3, 4.0), 3.5e-3);
  EXPECT_DOUBLE_EQ(whiteNoiseSampleSigma(7e-3, 400.0), 0.14);
}

TEST(Chip, WhiteNoiseUnfilteredSampleSigmaIsDensityTimesRootOdr) {
  // Where no filter is below Nyquist the per-sample sigma is N sqrt(ODR) under the settled convention (two-sided PSD
  // N^2 over -ODR/2..ODR/2), not the one-sided N sqrt(ODR / 2) that "RMS = density x sqrt(ODR / 2)" would give. Gyro at
  // 1660 Hz (its 1057 Hz low-pass is above 0.45 ODR: left out), +-125 dps (4.375 mdps/LSB, quantisation 0.4 % of the
  // noise): 7 mdps x sqrt(1660) = 285 mdps. Accelerometer at 3330 Hz (no anti-alias above 1660 Hz), +-2 g (0.061 mg/LSB):
  // 90 ug x sqrt(3330) = 5.19 mg. 20 s: 33,200 and 66,600 samples, the sigma estimate's spread 0.4 % and 0.3 %; 2 %.
  ChipParams p = ChipParams::ideal();
  p.gyro.noise_density = 7e-3 * kDeg;
  p.accel.noise_density = 90e-6 * kStandardGravity;
  Bench b(p, 4000);
  b.config(0x90, 0x82);
  std::vector<double> g[3], a[3];
  b.run(Eigen::Vector3d::Zero(), kFlat, 20.0, [&](const ChipEvent& e) {
    const auto& r = b.chip.registers();
    if (e.gyro)
      for (int k = 0; k < 3; ++k) g[k].push_back(r.output(1 + k) * 4.375e-3);  // dps
    if (e.accel)
      for (int k = 0; k < 3; ++k) a[k].push_back(r.output(4 + k) * 0.061e-3);  // g
  });
  auto sd = [](const std::vector<double>& x) {
    double m = 0, s2 = 0;
    for (double v : x) m += v;
    m /= static_cast<double>(x.size());
    for (double v : x) s2 += (v - m) * (v - m);
    return std::sqrt(s2 / static_cast<double>(x.size() - 1));
  };
  ASSERT_GT(g[0].size(), 33000u);
  ASSERT_GT(a[0].size(), 66000u);
  for (int k = 0; k < 3; ++k) {
    const double sg = sd(g[k]), sa = sd(a[k]);
    EXPECT_NEAR(sg / (7e-3 * std::sqrt(1660.0)), 1.0, 0.02) << "gyro axis " << k << ": " << sg * 1e3 << " mdps";
    EXPECT_NEAR(sa / (90e-6 * std::sqrt(3330.0)), 1.0, 0.02) << "accel axis " << k << ": " << sa * 1e3 << " mg";
    std::printf("[ measured ] axis %d: per-sample sigma gyro %.1f mdps at 1660 Hz, accel %.3f mg at 3330 Hz\n", k,
                sg * 1e3, sa * 1e3);
  }
}

TEST(Chip, BiasInstabilityShowsAsTheFlatPart) {
  // Gauss-Markov bias of sigma 0.02 dps and 20 s correlation on top of 7 mdps/sqrt(Hz) white noise: around tau = T_c
  // the Allan deviation stops falling as 1/sqrt(tau) and lies well above the white-noise line.
  ChipParams p = ChipParams::ideal();
  p.gyro.noise_density = 7e-3 * kDeg;
  p.gyro.bias_instability = 0.02 * kDeg;
  p.gyro.bias_corr_s = 20;
  // 13 Hz (an hour of samples stays small), +-245 dps: 8.75 mdps/LSB, fine enough for ~0.03 dps of noise per sample.
  Bench f(p);
  f.config(0x14, 0x10);
  std::vector<double> h;
  f.run(Eigen::Vector3d::Zero(), kFlat, 3600.0, [&](const ChipEvent& e) {
    if (e.gyro) h.push_back(f.chip.registers().output(1) * 0.00875);
  });
  const double odr = 13;
  const double white_at_20 = 7e-3 / std::sqrt(20.0);
  const double adev_20 = allanDeviation(h, odr, 20.0), adev_2 = allanDeviation(h, odr, 2.0);
  std::printf("[ measured ] ADEV(2 s) %.2f mdps, ADEV(20 s) %.2f mdps, white line at 20 s %.2f mdps\n", adev_2 * 1e3,
              adev_20 * 1e3, white_at_20 * 1e3);
  EXPECT_GT(adev_20, 3 * white_at_20);
  EXPECT_GT(adev_20, 0.5 * adev_2);  // flat, not falling as 1/sqrt(10) = 0.32
}

TEST(Chip, TurnOnBiasSpreadIsTheDatasheetSigma) {
  // 1000 devices: the sample standard deviation of 3000 axis draws is within 5 % of the configured sigma (its own
  // relative spread is 1/sqrt(2 * 3000) = 1.3 %), and the mean within 4 sigma / sqrt(3000) of zero.
  const ChipParams p = ChipParams::datasheet();
  double sg = 0, sa = 0, mg = 0, ma = 0;
  const int n = 1000;
  for (int d = 0; d < n; ++d) {
    Lsm6ds3Chip chip(p, 1000 + d, 1000);
    for (int k = 0; k < 3; ++k) {
      const double bg = chip.gyroErrors().draw().bias[k] / kDeg, ba = chip.accelErrors().draw().bias[k] / kStandardGravity;
      sg += bg * bg;
      sa += ba * ba;
      mg += bg;
      ma += ba;
    }
  }
  const double N = 3.0 * n;
  std::printf("[ measured ] 1000 devices: gyro bias sigma %.3f dps, accel bias sigma %.2f mg\n", std::sqrt(sg / N),
              std::sqrt(sa / N) * 1e3);
  EXPECT_NEAR(std::sqrt(sg / N), 10.0, 0.5);     // dps
  EXPECT_NEAR(std::sqrt(sa / N), 0.040, 0.002);  // g
  EXPECT_NEAR(mg / N, 0, 4 * 10.0 / std::sqrt(N));
  EXPECT_NEAR(ma / N, 0, 4 * 0.040 / std::sqrt(N));
}

TEST(Chip, GaussMarkovHasItsStationarySigmaAndCorrelation) {
  RandomStream rng(5, "gm");
  GaussMarkov gm;
  gm.sigma = 2.0;
  gm.tau_s = 1.0;
  gm.start(rng);
  const double dt = 0.01;
  double s2 = 0, lag = 0, prev = gm.x;
  const int n = 400000;
  for (int i = 0; i < n; ++i) {
    const double x = gm.step(rng, dt);
    s2 += x * x;
    lag += x * prev;
    prev = x;
  }
  // 4000 correlation times: the variance estimate's relative spread is about sqrt(2 / 2000) ~ 3 %.
  EXPECT_NEAR(std::sqrt(s2 / n), 2.0, 0.15);
  EXPECT_NEAR(lag / s2, std::exp(-dt / 1.0), 0.002);
}

TEST(Chip, TemperatureSensorScaleAndBiasDrift) {
  ChipParams p = ChipParams::ideal();
  p.gyro.bias_tempco_sigma = 0.05 * kDeg;
  Bench b(p);
  b.config(0x64, 0x6C);
  ChipInput in;
  in.f = kFlat;
  in.temp_c = 45;
  for (int i = 0; i < 200; ++i) {
    in.t = i * 1e-3;
    b.chip.feed(in, [](const ChipEvent&) {});
  }
  EXPECT_EQ(b.chip.registers().output(0), 320);  // (45 - 25) * 16
  // The gyro bias moved by its drawn coefficient times 20 degC.
  const double expected = b.chip.gyroErrors().draw().bias_tempco[0] / kDeg * 20 / 0.070;
  EXPECT_NEAR(b.chip.registers().output(1), expected, 0.51);
  ChipParams t = ChipParams::ideal();
  t.trc = true;
  Bench c(t);
  c.config(0x64, 0x6C);
  for (int i = 0; i < 200; ++i) {
    in.t = i * 1e-3;
    c.chip.feed(in, [](const ChipEvent&) {});
  }
  EXPECT_EQ(c.chip.registers().output(0), 5120);  // 256 LSB/degC on the TR-C
}

TEST(Chip, OrientCfgRemapsAndFlipsGyroAxes) {
  Bench b(ChipParams::ideal());
  b.config(0x64, 0x6C);
  b.chip.registers().write(reg::ORIENT_CFG_G, 0x20 | 0x02);  // SignX_G, Orient = YXZ
  b.run(Eigen::Vector3d(70 * kDeg, 140 * kDeg, 210 * kDeg), kFlat, 0.2);
  EXPECT_EQ(b.chip.registers().output(1), -2000);  // -Y
  EXPECT_EQ(b.chip.registers().output(2), 1000);   // X
  EXPECT_EQ(b.chip.registers().output(3), 3000);   // Z
}

TEST(Potentiometer, PassesThroughTheRigsThreeMeasuredPoints) {
  Potentiometer roll(PotentiometerParams::rigRoll(), 1, "roll"), pitch(PotentiometerParams::rigPitch(), 1, "pitch");
  EXPECT_NEAR(roll.curve(-90), 875, 1e-9);
  EXPECT_NEAR(roll.curve(0), 520, 1e-9);
  EXPECT_NEAR(roll.curve(90), 157, 1e-9);
  EXPECT_NEAR(pitch.curve(-90), 153, 1e-9);
  EXPECT_NEAR(pitch.curve(90), 880, 1e-9);
  // Readings are integer counts near the curve, within 10 bits.
  for (int i = 0; i < 1000; ++i) {
    const uint16_t v = roll.read(45);
    EXPECT_NEAR(v, roll.curve(45), 3);
    EXPECT_LE(v, 1023);
  }
}

TEST(Chip, AReadAtAnOdrTickSeesThatSample) {
  // The documented rule: a sample whose tick is at or before the read time is in the registers. From a start at t = 0
  // the k-th 416 Hz tick is at k / 416 s, so a read at step i of a 1 kHz physics (t = i / 1000, accumulated in floating
  // point here) has exactly floor(i * 416 / 1000) samples, ticks that fall on the step (every 0.125 s) included. The
  // same with a 104 Hz gyro, and with the clock 250 ppm fast: floor(i * 416 * 1.00025 / 1000).
  for (const long long ppm_x4 : {0LL, 1000LL}) {
    ChipParams p = ChipParams::ideal();
    p.clock_ppm = ppm_x4 / 4.0;
    Bench b(p);
    b.config(0x64, 0x4C);  // accel 416 Hz, gyro 104 Hz
    long long bad_xl = 0, bad_g = 0, ties = 0;
    for (long long i = 0; i < 20000; ++i) {
      b.run(Eigen::Vector3d::Zero(), kFlat, 0.001);  // one physics step at b.t, then b.t += 1 ms
      const long long step = i;
      const long long scale = 4000000 + ppm_x4;  // (1 + ppm 1e-6) * 4e6
      const long long want_xl = step * 416 * scale / (1000LL * 4000000);
      const long long want_g = step * 104 * scale / (1000LL * 4000000);
      ties += (step * 416 * scale) % (1000LL * 4000000) == 0;
      bad_xl += b.chip.samplesAccel() != want_xl;
      bad_g += b.chip.samplesGyro() != want_g;
    }
    EXPECT_EQ(bad_xl, 0) << "clock_ppm " << p.clock_ppm;
    EXPECT_EQ(bad_g, 0) << "clock_ppm " << p.clock_ppm;
    if (ppm_x4 == 0) {
      EXPECT_EQ(ties, 160);  // reads exactly on a tick were tested: every 0.125 s for 20 s
    }
  }
}

TEST(Chip, TicksOfTwoSensorsThatCoincideAreOneEvent) {
  // Gyro 104 Hz, accelerometer 416 Hz, started together: every gyro tick is an accelerometer tick, so every event with
  // new gyro data also has new accelerometer data, and event times strictly increase (2 min, 12480 gyro samples).
  Bench b(ChipParams::ideal());
  b.config(0x64, 0x4C);
  long long gyro_only = 0, both = 0, not_increasing = 0;
  double last = -1;
  b.run(Eigen::Vector3d::Zero(), kFlat, 120.0, [&](const ChipEvent& e) {
    if (!e.gyro && !e.accel) return;
    gyro_only += e.gyro && !e.accel;
    both += e.gyro && e.accel;
    not_increasing += !(e.t > last);
    last = e.t;
  });
  EXPECT_EQ(gyro_only, 0);
  EXPECT_EQ(both, 120 * 104 - 1);  // the 12480th tick is at 120 s, after the last step (119.999 s)
  EXPECT_EQ(not_increasing, 0);
}

TEST(Chip, TemperatureIsValidFromTheFirstSample) {
  // The temperature sensor converts when the first sensor turns on, so the first data-ready read already finds
  // (45 - 25) * 16 = 320 LSB, not the power-on 0 (the 52 Hz refresh comes 19 ms later).
  Bench b(ChipParams::ideal());
  b.config(0x64, 0x6C);
  ChipInput in;
  in.f = kFlat;
  in.temp_c = 45;
  int first = -1;
  for (int i = 0; i < 20 && first < 0; ++i) {
    in.t = i * 1e-3;
    b.chip.feed(in, [&](const ChipEvent& e) {
      if ((e.gyro || e.accel) && first < 0) first = b.chip.registers().output(0);
    });
  }
  EXPECT_EQ(first, 320);
}

// The C++ standard fixes std::mt19937_64's output ([rand.predef]): the 10000th value from the default seed.
TEST(Random, Mt19937_64IsTheStandardsEngine) {
  std::mt19937_64 e;
  e.discard(9999);
  EXPECT_EQ(e(), 9981545732273789042ull);
}

// sensors/random.h's draws follow the algorithm its comment documents, from the engine's raw words: written out again
// here from that text, the first draws must be the same doubles.
TEST(Random, DrawsAreTheDocumentedAlgorithm) {
  RandomStream r(42, "doc");
  std::mt19937_64 e(streamSeed(42, "doc"));
  auto u = [&] { return static_cast<double>(e() >> 11) / 9007199254740992.0; };  // 2^53
  for (int k = 0; k < 1000; ++k) {
    double v1, v2, s;
    do {
      v1 = 2 * u() - 1;
      v2 = 2 * u() - 1;
      s = v1 * v1 + v2 * v2;
    } while (s >= 1 || s == 0);
    const double f = std::sqrt(-2 * std::log(s) / s);
    ASSERT_EQ(r.normal(), v1 * f) << k;
    ASSERT_EQ(r.normal(), v2 * f) << k;
    ASSERT_EQ(r.uniform(), u()) << k;
  }
}

// N(0, 1) over 10^6 draws: mean, variance and kurtosis within 5 standard errors of 0, 1 and 3 (their standard errors
// for a normal sample: 1/sqrt(n), sqrt(2/n), sqrt(24/n)); the uniform's mean and variance likewise (1/2, 1/12).
TEST(Random, NormalAndUniformHaveTheirMoments) {
  const int n = 1000000;
  RandomStream r(7, "moments");
  double s1 = 0, s2 = 0, s4 = 0, u1 = 0, u2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    s1 += x;
    s2 += x * x;
    s4 += x * x * x * x;
    const double u = r.uniform();
    ASSERT_TRUE(u >= 0 && u < 1);
    u1 += u;
    u2 += u * u;
  }
  const double mean = s1 / n, var = s2 / n - mean * mean, kurt = (s4 / n) / (var * var);
  EXPECT_NEAR(mean, 0, 5 / std::sqrt(n));
  EXPECT_NEAR(var, 1, 5 * std::sqrt(2.0 / n));
  EXPECT_NEAR(kurt, 3, 5 * std::sqrt(24.0 / n));
  const double um = u1 / n, uv = u2 / n - um * um;
  EXPECT_NEAR(um, 0.5, 5 * std::sqrt(1.0 / 12 / n));
  EXPECT_NEAR(uv, 1.0 / 12, 5 * std::sqrt(1.0 / 180 / n));  // mu4 - sigma^4 = 1/80 - 1/144 = 1/180
}
