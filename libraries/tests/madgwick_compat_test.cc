// madgwick_compat_test.cc - the Arduino-compatible MadgwickAHRS library (libraries/MadgwickAHRS) against imubench's
// own float Madgwick (estimators/madgwick.*, with the exact 1/sqrtf), and its angle getters against the ZYX formulas.
//
// estimators/madgwick.h also declares a class named Madgwick (its Arduino-style wrapper, inline only): it is renamed
// for this file, so that `Madgwick` below is the library's class.
#include <gtest/gtest.h>

#include <cmath>

#define Madgwick ImubenchEstimatorsMadgwickWrapper
#include "estimators/madgwick.h"
#undef Madgwick

#include "MadgwickAHRS.h"

namespace {

struct Quat {
  double w, x, y, z;
};

Quat quatOf(const Madgwick& f) {
  float w, x, y, z;
  f.getQuaternion(&w, &x, &y, &z);
  return {w, x, y, z};
}

Quat mul(const Quat& a, const Quat& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

// v in the Earth frame seen from the sensor frame: q* (0, v) q.
void toSensor(const Quat& q, const double v[3], double out[3]) {
  const Quat c{q.w, -q.x, -q.y, -q.z};
  const Quat r = mul(mul(c, Quat{0, v[0], v[1], v[2]}), q);
  out[0] = r.x;
  out[1] = r.y;
  out[2] = r.z;
}

// The sensor-to-Earth quaternion of ZYX angles (yaw about z, then pitch about y, then roll about x), radians.
Quat fromZyx(double roll, double pitch, double yaw) {
  const Quat qz{std::cos(yaw / 2), 0, 0, std::sin(yaw / 2)};
  const Quat qy{std::cos(pitch / 2), 0, std::sin(pitch / 2), 0};
  const Quat qx{std::cos(roll / 2), std::sin(roll / 2), 0, 0};
  return mul(mul(qz, qy), qx);
}

// The formulas the library documents, in double.
void zyxFormulas(const Quat& q, double* roll, double* pitch, double* yaw) {
  *roll = std::atan2(q.w * q.x + q.y * q.z, 0.5 - q.x * q.x - q.y * q.y);
  *pitch = std::asin(std::fmax(-1.0, std::fmin(1.0, -2.0 * (q.x * q.z - q.w * q.y))));
  *yaw = std::atan2(q.x * q.y + q.w * q.z, 0.5 - q.y * q.y - q.z * q.z);
}

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadToDeg = 180.0 / kPi;

// A deterministic motion: gyro (deg/s) of a few incommensurate sines, and an accelerometer that is gravity in a slowly
// tumbling frame plus a "linear acceleration" wobble, with an exact zero every 97th sample (skipped correction).
void syntheticSample(int k, double fs, float g[3], float a[3]) {
  const double t = k / fs;
  g[0] = static_cast<float>(120.0 * std::sin(2.0 * kPi * 0.31 * t) + 15.0 * std::sin(2.0 * kPi * 2.3 * t));
  g[1] = static_cast<float>(-80.0 * std::sin(2.0 * kPi * 0.47 * t + 0.4) + 3.0);
  g[2] = static_cast<float>(45.0 * std::cos(2.0 * kPi * 0.13 * t) - 10.0 * std::sin(2.0 * kPi * 1.7 * t));
  if (k % 97 == 0) {
    a[0] = a[1] = a[2] = 0.0f;
    return;
  }
  const Quat q = fromZyx(0.9 * std::sin(2.0 * kPi * 0.05 * t), 0.6 * std::sin(2.0 * kPi * 0.07 * t + 1.0),
                         0.3 * t);
  const double up[3] = {0, 0, 1};
  double s[3];
  toSensor(q, up, s);
  a[0] = static_cast<float>(s[0] + 0.2 * std::sin(2.0 * kPi * 3.1 * t));
  a[1] = static_cast<float>(s[1] - 0.15 * std::cos(2.0 * kPi * 2.7 * t));
  a[2] = static_cast<float>(s[2] + 0.1 * std::sin(2.0 * kPi * 1.1 * t));
}

MadgwickState estimatorAt(float fs) {
  MadgwickSettings s = madgwickDefaultSettings;
  s.fastInvSqrt = false;  // the library uses 1.0f / sqrtf
  s.initFromAccel = false;
  s.sampleFreqHz = fs;
  MadgwickState st;
  madgwickInit(&st, &s);
  return st;
}

void expectAgreement(Madgwick& lib, MadgwickState& est, double fs, int steps) {
  double worstQ = 0, worstAngle = 0;
  for (int k = 0; k < steps; ++k) {
    float g[3], a[3];
    syntheticSample(k, fs, g, a);
    lib.updateIMU(g[0], g[1], g[2], a[0], a[1], a[2]);
    madgwickUpdateImu(&est, g[0], g[1], g[2], a[0], a[1], a[2]);
    const Quat q = quatOf(lib);
    worstQ = std::fmax(worstQ, std::fabs(q.w - est.q0));
    worstQ = std::fmax(worstQ, std::fabs(q.x - est.q1));
    worstQ = std::fmax(worstQ, std::fabs(q.y - est.q2));
    worstQ = std::fmax(worstQ, std::fabs(q.z - est.q3));
    ASSERT_LE(worstQ, 1e-6) << "step " << k;
    worstAngle = std::fmax(worstAngle, std::fabs(lib.getRoll() - madgwickArduinoRoll(&est)));
    worstAngle = std::fmax(worstAngle, std::fabs(lib.getPitch() - madgwickArduinoPitch(&est)));
    // Yaw wraps at 0/360: compare on the circle.
    const double dy = std::remainder(lib.getYaw() - madgwickArduinoYaw(&est), 360.0);
    worstAngle = std::fmax(worstAngle, std::fabs(dy));
  }
  EXPECT_LE(worstQ, 1e-6);
  EXPECT_LE(worstAngle, 1e-3);
}

}  // namespace

TEST(MadgwickCompat, DefaultsIdentityAndAngles) {
  Madgwick f;
  const Quat q = quatOf(f);
  EXPECT_EQ(q.w, 1.0);
  EXPECT_EQ(q.x, 0.0);
  EXPECT_EQ(q.y, 0.0);
  EXPECT_EQ(q.z, 0.0);
  EXPECT_FLOAT_EQ(f.getRoll(), 0.0f);
  EXPECT_FLOAT_EQ(f.getPitch(), 0.0f);
  EXPECT_FLOAT_EQ(f.getYaw(), 180.0f);  // the library's +180
  EXPECT_FLOAT_EQ(f.getYawRadians(), 0.0f);
}

TEST(MadgwickCompat, AgreesWithEstimatorAtDefault512Hz) {
  Madgwick lib;  // no begin(): 512 Hz
  MadgwickState est = estimatorAt(512.0f);
  expectAgreement(lib, est, 512.0, 5000);
}

TEST(MadgwickCompat, AgreesWithEstimatorAfterBegin100Hz) {
  Madgwick lib;
  lib.begin(100.0f);
  MadgwickState est = estimatorAt(100.0f);
  expectAgreement(lib, est, 100.0, 5000);
}

TEST(MadgwickCompat, GettersAreTheZyxFormulas) {
  Madgwick f;
  f.begin(200.0f);
  for (int k = 0; k < 4000; ++k) {
    float g[3], a[3];
    syntheticSample(k, 200.0, g, a);
    f.updateIMU(g[0], g[1], g[2], a[0], a[1], a[2]);
    if (k % 7) continue;  // the getters are lazy: also check that a skipped read does not leave stale angles
    double r, p, y;
    zyxFormulas(quatOf(f), &r, &p, &y);
    ASSERT_NEAR(f.getRollRadians(), r, 2e-6) << k;
    ASSERT_NEAR(f.getPitchRadians(), p, 2e-6) << k;
    ASSERT_NEAR(f.getYawRadians(), y, 2e-6) << k;
    ASSERT_NEAR(f.getRoll(), r * kRadToDeg, 1e-4) << k;
    ASSERT_NEAR(f.getPitch(), p * kRadToDeg, 1e-4) << k;
    ASSERT_NEAR(f.getYaw(), y * kRadToDeg + 180.0, 1e-4) << k;
    ASSERT_GE(f.getYaw(), 0.0f);
    ASSERT_LE(f.getYaw(), 360.0f);
  }
}

TEST(MadgwickCompat, ZeroAccelerometerIsPureGyroIntegration) {
  // 90 deg/s about z for 1 s at 100 Hz: q = (cos 45, 0, 0, sin 45) up to the first-order step's error
  // (2 atan(w dt / 2) per step instead of w dt: 3e-5 rad over 100 steps) and 0.0174533 vs pi / 180 (4e-7 relative).
  Madgwick f;
  f.begin(100.0f);
  for (int k = 0; k < 100; ++k) f.updateIMU(0, 0, 90, 0, 0, 0);
  EXPECT_NEAR(f.getYaw(), 90.0 + 180.0, 0.01);
  EXPECT_NEAR(f.getRoll(), 0.0, 1e-6);
  EXPECT_NEAR(f.getPitch(), 0.0, 1e-6);
}

TEST(MadgwickCompat, ZeroMagnetometerIsUpdateIMU) {
  Madgwick a, b;
  a.begin(250.0f);
  b.begin(250.0f);
  for (int k = 0; k < 2000; ++k) {
    float g[3], acc[3];
    syntheticSample(k, 250.0, g, acc);
    a.update(g[0], g[1], g[2], acc[0], acc[1], acc[2], 0.0f, 0.0f, 0.0f);
    b.updateIMU(g[0], g[1], g[2], acc[0], acc[1], acc[2]);
  }
  const Quat qa = quatOf(a), qb = quatOf(b);
  EXPECT_EQ(qa.w, qb.w);
  EXPECT_EQ(qa.x, qb.x);
  EXPECT_EQ(qa.y, qb.y);
  EXPECT_EQ(qa.z, qb.z);
}

TEST(MadgwickCompat, NineAxisConvergesToAStaticAttitude) {
  // A sensor at rest at roll 20, pitch -10, yaw 60 deg (ZYX), the magnetic field horizontal along Earth x with a
  // 60 deg dip (down = -z): from the identity, beta = 0.1 rad/s turns the estimate there within ~15 s. The step is
  // normalised, so at the optimum the estimate chatters by up to beta / fs = 1e-3 in q (a 0.11 deg turn) each sample.
  const double roll = 20 / kRadToDeg, pitch = -10 / kRadToDeg, yaw = 60 / kRadToDeg;
  const Quat q = fromZyx(roll, pitch, yaw);
  const double up[3] = {0, 0, 1}, field[3] = {0.5 * 0.48, 0, -0.866 * 0.48};  // 0.48 gauss
  double a[3], m[3];
  toSensor(q, up, a);
  toSensor(q, field, m);
  Madgwick f;
  f.begin(100.0f);
  for (int k = 0; k < 6000; ++k)
    f.update(0, 0, 0, static_cast<float>(a[0]), static_cast<float>(a[1]), static_cast<float>(a[2]),
             static_cast<float>(m[0]), static_cast<float>(m[1]), static_cast<float>(m[2]));
  EXPECT_NEAR(f.getRoll(), 20.0, 0.15);
  EXPECT_NEAR(f.getPitch(), -10.0, 0.15);
  EXPECT_NEAR(f.getYaw(), 60.0 + 180.0, 0.15);
  // The 6-axis filter from the same start only levels: its gravity direction matches the measurement.
  Madgwick g;
  g.begin(100.0f);
  for (int k = 0; k < 6000; ++k)
    g.updateIMU(0, 0, 0, static_cast<float>(a[0]), static_cast<float>(a[1]), static_cast<float>(a[2]));
  double ar[3];
  toSensor(quatOf(g), up, ar);
  EXPECT_NEAR(ar[0], a[0], 3e-3);  // 0.11 deg of chatter = 2e-3
  EXPECT_NEAR(ar[1], a[1], 3e-3);
  EXPECT_NEAR(ar[2], a[2], 3e-3);
}

TEST(MadgwickCompat, NineAxisTracksARotationWithAConsistentField) {
  // Yaw turning at 20 deg/s, the gyro exact, the accelerometer and magnetometer consistent: the estimate, once
  // converged from the true start, stays on the truth.
  const double up[3] = {0, 0, 1}, field[3] = {0.3, 0, -0.4};
  const double fs = 100.0, rate = 20.0;
  Madgwick f;
  f.begin(static_cast<float>(fs));
  double worst = 0;
  for (int k = 0; k < 3000; ++k) {
    const double t = (k + 1) / fs;
    const Quat q = fromZyx(0.2, -0.1, rate * t / kRadToDeg);
    double a[3], m[3];
    toSensor(q, up, a);
    toSensor(q, field, m);
    // The body rate of a pure yaw turn, in the sensor frame: R^T (0, 0, rate).
    const double wz[3] = {0, 0, rate};
    double w[3];
    toSensor(q, wz, w);
    f.update(static_cast<float>(w[0]), static_cast<float>(w[1]), static_cast<float>(w[2]), static_cast<float>(a[0]),
             static_cast<float>(a[1]), static_cast<float>(a[2]), static_cast<float>(m[0]), static_cast<float>(m[1]),
             static_cast<float>(m[2]));
    if (k < 2000) continue;
    const double dyaw = std::remainder(f.getYaw() - 180.0 - rate * t, 360.0);
    worst = std::fmax(worst, std::fabs(dyaw));
    worst = std::fmax(worst, std::fabs(f.getRoll() - 0.2 * kRadToDeg));
    worst = std::fmax(worst, std::fabs(f.getPitch() + 0.1 * kRadToDeg));
  }
  EXPECT_LT(worst, 0.5);
}

namespace {

// The 9-axis step from its definition, double precision: the gradient of 0.5 |f(q)|^2 over the four components of q
// (f = [f_g; f_b] with the Earth-frame reference b taken from the current q and held fixed) by central differences.
struct ReferenceMarg {
  Quat q{1, 0, 0, 0};
  double beta = 0.1, dt = 0.01;

  static void objective(const double p[4], const double a[3], const double m[3], double bx, double bz, double f[6]) {
    // The algebraic forms of q* d q (equal to it for a unit q), which the report differentiates.
    const double ref[3] = {bx, 0, bz};
    f[0] = 2 * (p[1] * p[3] - p[0] * p[2]) - a[0];
    f[1] = 2 * (p[0] * p[1] + p[2] * p[3]) - a[1];
    f[2] = 2 * (0.5 - p[1] * p[1] - p[2] * p[2]) - a[2];
    f[3] = 2 * ref[0] * (0.5 - p[2] * p[2] - p[3] * p[3]) + 2 * ref[2] * (p[1] * p[3] - p[0] * p[2]) - m[0];
    f[4] = 2 * ref[0] * (p[1] * p[2] - p[0] * p[3]) + 2 * ref[2] * (p[0] * p[1] + p[2] * p[3]) - m[1];
    f[5] = 2 * ref[0] * (p[0] * p[2] + p[1] * p[3]) + 2 * ref[2] * (0.5 - p[1] * p[1] - p[2] * p[2]) - m[2];
  }

  void step(const double gyroDeg[3], const double acc[3], const double mag[3]) {
    const double k = 0.0174533;
    const double gx = gyroDeg[0] * k, gy = gyroDeg[1] * k, gz = gyroDeg[2] * k;
    const double na = std::sqrt(acc[0] * acc[0] + acc[1] * acc[1] + acc[2] * acc[2]);
    const double nm = std::sqrt(mag[0] * mag[0] + mag[1] * mag[1] + mag[2] * mag[2]);
    const double a[3] = {acc[0] / na, acc[1] / na, acc[2] / na}, m[3] = {mag[0] / nm, mag[1] / nm, mag[2] / nm};
    // h = q m q*, b = (|h_xy|, 0, h_z)
    const Quat h = mul(mul(q, Quat{0, m[0], m[1], m[2]}), Quat{q.w, -q.x, -q.y, -q.z});
    const double bx = std::sqrt(h.x * h.x + h.y * h.y), bz = h.z;
    const double p0[4] = {q.w, q.x, q.y, q.z};
    double grad[4];
    for (int i = 0; i < 4; ++i) {
      double pp[4], pm[4], fp[6], fm[6];
      for (int j = 0; j < 4; ++j) pp[j] = pm[j] = p0[j];
      const double e = 1e-6;
      pp[i] += e;
      pm[i] -= e;
      objective(pp, a, m, bx, bz, fp);
      objective(pm, a, m, bx, bz, fm);
      double vp = 0, vm = 0;
      for (int j = 0; j < 6; ++j) {
        vp += 0.5 * fp[j] * fp[j];
        vm += 0.5 * fm[j] * fm[j];
      }
      grad[i] = (vp - vm) / (2 * e);
    }
    const double n = std::sqrt(grad[0] * grad[0] + grad[1] * grad[1] + grad[2] * grad[2] + grad[3] * grad[3]);
    const Quat qd = mul(q, Quat{0, gx, gy, gz});
    double w = q.w + (0.5 * qd.w - beta * grad[0] / n) * dt, x = q.x + (0.5 * qd.x - beta * grad[1] / n) * dt,
           y = q.y + (0.5 * qd.y - beta * grad[2] / n) * dt, z = q.z + (0.5 * qd.z - beta * grad[3] / n) * dt;
    const double r = std::sqrt(w * w + x * x + y * y + z * z);
    q = Quat{w / r, x / r, y / r, z / r};
  }
};

}  // namespace

TEST(MadgwickCompat, NineAxisGradientIsTheObjectivesGradient) {
  // The library's written-out J^T f against a numerical gradient of 0.5 |f|^2, along the synthetic motion with a
  // magnetometer that is a fixed Earth field seen in the accelerometer's tumbling frame plus a disturbance.
  Madgwick f;
  f.begin(100.0f);
  ReferenceMarg ref;
  ref.dt = 1.0 / 100.0;
  double worst = 0;
  for (int k = 1; k < 3000; ++k) {
    if (k % 97 == 0) continue;  // the synthetic accelerometer's zero samples: the reference has no skip
    float g[3], a[3];
    syntheticSample(k, 100.0, g, a);
    const double t = k / 100.0;
    const Quat qt = fromZyx(0.9 * std::sin(2.0 * kPi * 0.05 * t), 0.6 * std::sin(2.0 * kPi * 0.07 * t + 1.0), 0.3 * t);
    const double field[3] = {0.25, 0.0, -0.4};
    double m[3];
    toSensor(qt, field, m);
    m[0] += 0.05 * std::sin(2.0 * kPi * 0.9 * t);
    const float mf[3] = {static_cast<float>(m[0]), static_cast<float>(m[1]), static_cast<float>(m[2])};
    f.update(g[0], g[1], g[2], a[0], a[1], a[2], mf[0], mf[1], mf[2]);
    const double gd[3] = {g[0], g[1], g[2]}, ad[3] = {a[0], a[1], a[2]}, md[3] = {mf[0], mf[1], mf[2]};
    ref.step(gd, ad, md);
    const Quat q = quatOf(f);
    worst = std::fmax(worst, std::fmax(std::fmax(std::fabs(q.w - ref.q.w), std::fabs(q.x - ref.q.x)),
                                       std::fmax(std::fabs(q.y - ref.q.y), std::fabs(q.z - ref.q.z))));
  }
  EXPECT_LT(worst, 1e-4);
}
