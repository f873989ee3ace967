#include "sensors/config.h"

#include <cstdio>

#include "sim/attitude.h"

namespace imubench {

namespace {

const double kOdrHz[11] = {0, 13, 26, 52, 104, 208, 416, 833, 1660, 3330, 6660};

// AN4650: the accelerometer's analogue anti-aliasing bandwidth chosen from the ODR (XL_BW_SCAL_ODR = 0).
double autoAntiAlias(double odr) {
  if (odr <= 104) return 50;
  if (odr <= 208) return 100;
  if (odr <= 416) return 200;
  if (odr <= 1660) return 400;
  return 0;  // none above
}

// AN4650: the gyro's digital low-pass bandwidth in high-performance mode. Below 104 Hz ODR the table stops; imubench
// keeps its ratio (33.4 / 104 = 0.32 of the ODR) there.
double gyroLowPass(double odr) {
  if (odr >= 1660) return 1057;
  if (odr >= 833) return 295.4;
  if (odr >= 416) return 135.9;
  if (odr >= 208) return 66.7;
  if (odr >= 104) return 33.4;
  return 0.321 * odr;
}

}  // namespace

ChipConfig decodeConfig(const Lsm6ds3Registers& r) {
  ChipConfig c;
  const uint8_t c1 = r.value(reg::CTRL1_XL), c2 = r.value(reg::CTRL2_G), c3 = r.value(reg::CTRL3_C),
                c4 = r.value(reg::CTRL4_C), c6 = r.value(reg::CTRL6_C), c7 = r.value(reg::CTRL7_G),
                c8 = r.value(reg::CTRL8_XL), c9 = r.value(reg::CTRL9_XL), c10 = r.value(reg::CTRL10_C),
                orient = r.value(reg::ORIENT_CFG_G);
  // CTRL1_XL: ODR_XL[7:4], FS_XL[3:2] (00 2 g, 01 16 g, 10 4 g, 11 8 g), BW_XL[1:0] (400, 200, 100, 50 Hz)
  const int odr_xl = c1 >> 4;
  c.odr_xl_hz = odr_xl <= 10 ? kOdrHz[odr_xl] : 0;
  static const double fs_xl[4] = {2, 16, 4, 8};
  c.fs_xl_g = fs_xl[(c1 >> 2) & 3];
  c.sens_xl_g = 0.061e-3 * c.fs_xl_g / 2;
  static const double bw_xl[4] = {400, 200, 100, 50};
  c.aa_xl_hz = (c4 & 0x80) ? bw_xl[c1 & 3] : autoAntiAlias(c.odr_xl_hz);
  c.xl_high_performance = !(c6 & 0x10);
  // CTRL2_G: ODR_G[7:4] (up to 1660 Hz), FS_G[3:2] (245, 500, 1000, 2000 dps), FS_125 bit 1
  const int odr_g = c2 >> 4;
  c.odr_g_hz = odr_g <= 8 ? kOdrHz[odr_g] : 0;
  static const double fs_g[4] = {245, 500, 1000, 2000};
  c.fs_g_dps = (c2 & 0x02) ? 125 : fs_g[(c2 >> 2) & 3];
  c.sens_g_dps = c.fs_g_dps == 245 ? 8.75e-3 : 4.375e-3 * c.fs_g_dps / 125;
  c.g_sleep = c4 & 0x40;
  c.g_high_performance = !(c7 & 0x80);
  c.lpf_g_hz = gyroLowPass(c.odr_g_hz);
  // CTRL7_G: HP_G_EN bit 6, HPCF_G[5:4] (0.0081, 0.0324, 2.07, 16.32 Hz)
  static const double hpcf_g[4] = {0.0081, 0.0324, 2.07, 16.32};
  c.hp_g = c7 & 0x40;
  c.hp_g_hz = hpcf_g[(c7 >> 4) & 3];
  // CTRL8_XL: LPF2_XL_EN bit 7, HPCF_XL[6:5] (LPF2 at ODR/50, /100, /9, /400), HP_SLOPE_XL_EN bit 2
  static const double lpf2_div[4] = {50, 100, 9, 400};
  c.lpf2_xl = c8 & 0x80;
  c.hp_xl = c8 & 0x04;
  c.lpf2_xl_hz = c.odr_xl_hz / lpf2_div[(c8 >> 5) & 3];
  c.hp_xl_hz = c.lpf2_xl_hz;  // the slope/high-pass path uses the same HPCF_XL cut-off
  // CTRL9_XL: Zen_XL bit 5, Yen_XL 4, Xen_XL 3; CTRL10_C: Zen_G 5, Yen_G 4, Xen_G 3
  for (int i = 0; i < 3; ++i) {
    c.xl_axis[i] = c9 & (0x08 << i);
    c.g_axis[i] = c10 & (0x08 << i);
  }
  // ORIENT_CFG_G: SignX_G bit 5, SignY_G 4, SignZ_G 3, Orient[2:0] (0 XYZ, 1 XZY, 2 YXZ, 3 YZX, 4 ZXY, 5 ZYX)
  static const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  const int o = orient & 7;
  for (int i = 0; i < 3; ++i) {
    c.orient_perm[i] = perms[o < 6 ? o : 0][i];
    c.orient_sign[i] = (orient & (0x20 >> i)) ? -1 : 1;
  }
  c.bdu = c3 & kBdu;
  c.ble = c3 & kBle;
  c.if_inc = c3 & kIfInc;
  return c;
}

ChipSummary summariseConfig(const Lsm6ds3Registers& r, const ChipConfig& c) {
  ChipSummary out;
  out.known = true;
  const uint8_t addresses[10] = {reg::CTRL1_XL, reg::CTRL2_G, reg::CTRL3_C,  reg::CTRL4_C,  reg::CTRL6_C,
                                 reg::CTRL7_G,  reg::CTRL8_XL, reg::CTRL9_XL, reg::CTRL10_C, reg::ORIENT_CFG_G};
  for (int i = 0; i < 10; ++i) out.ctrl[i] = r.value(addresses[i]);
  out.config = c;
  return out;
}

}  // namespace imubench
