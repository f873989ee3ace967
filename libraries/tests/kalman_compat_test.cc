// kalman_compat_test.cc - the Arduino-compatible Kalman library (libraries/Kalman): its defaults and accessors, its
// written-out covariance algebra against the matrix form of the two-state model (in double), and its convergence:
// a constant gyro bias is estimated exactly and the angle follows the truth, a static angle is reached from a wrong
// start.
#include <gtest/gtest.h>

#include <cmath>

#include "Kalman.h"

namespace {

// The textbook filter in matrix form, double precision: x = [angle, bias], F = [1 -dt; 0 1], B = [dt; 0],
// Q = diag(q_angle, q_bias) dt, H = [1 0], R = r.
struct MatrixKalman {
  double x[2] = {0, 0};
  double P[2][2] = {{0, 0}, {0, 0}};
  double qa = 0.001, qb = 0.003, r = 0.03;

  double step(double z, double u, double dt) {
    const double F[2][2] = {{1, -dt}, {0, 1}};
    const double xp[2] = {F[0][0] * x[0] + F[0][1] * x[1] + dt * u, F[1][0] * x[0] + F[1][1] * x[1]};
    double FP[2][2], Pp[2][2];
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) FP[i][j] = F[i][0] * P[0][j] + F[i][1] * P[1][j];
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) Pp[i][j] = FP[i][0] * F[j][0] + FP[i][1] * F[j][1];  // F P F^T
    Pp[0][0] += qa * dt;
    Pp[1][1] += qb * dt;
    const double S = Pp[0][0] + r;
    const double K[2] = {Pp[0][0] / S, Pp[1][0] / S};
    const double y = z - xp[0];
    x[0] = xp[0] + K[0] * y;
    x[1] = xp[1] + K[1] * y;
    for (int j = 0; j < 2; ++j) {
      P[0][j] = Pp[0][j] - K[0] * Pp[0][j];
      P[1][j] = Pp[1][j] - K[1] * Pp[0][j];
    }
    return x[0];
  }
};

}  // namespace

TEST(KalmanCompat, DefaultsAndAccessors) {
  Kalman k;
  EXPECT_FLOAT_EQ(k.getQangle(), 0.001f);
  EXPECT_FLOAT_EQ(k.getQbias(), 0.003f);
  EXPECT_FLOAT_EQ(k.getRmeasure(), 0.03f);
  EXPECT_FLOAT_EQ(k.getRate(), 0.0f);
  k.setQangle(0.002f);
  k.setQbias(0.004f);
  k.setRmeasure(0.5f);
  EXPECT_FLOAT_EQ(k.getQangle(), 0.002f);
  EXPECT_FLOAT_EQ(k.getQbias(), 0.004f);
  EXPECT_FLOAT_EQ(k.getRmeasure(), 0.5f);
  // With P = 0 the first step trusts the prediction almost entirely: angle + dt * rate, gain Q_angle dt / (.. + R).
  Kalman z;
  z.setAngle(10.0f);
  const float out = z.getAngle(10.0f, 5.0f, 0.01f);
  EXPECT_NEAR(out, 10.05f - (0.001f * 0.01f / (0.001f * 0.01f + 0.03f)) * 0.05f, 1e-5);
  EXPECT_FLOAT_EQ(z.getRate(), 5.0f);
}

TEST(KalmanCompat, MatchesTheMatrixForm) {
  // A measured angle with a deterministic "noise" and a biased gyro, irregular dt: the written-out float filter
  // stays on the double matrix filter.
  Kalman k;
  MatrixKalman m;
  k.setAngle(3.0f);
  m.x[0] = 3.0;
  double t = 0, worst = 0;
  for (int i = 0; i < 20000; ++i) {
    const double dt = 0.004 + 0.001 * std::sin(i * 0.37);
    t += dt;
    const double truth = 30.0 * std::sin(0.5 * t);
    const double rate = 15.0 * std::cos(0.5 * t) + 2.0;
    const double z = truth + 0.8 * std::sin(i * 2.1) + 0.5 * std::cos(i * 0.77);
    const float a = k.getAngle(static_cast<float>(z), static_cast<float>(rate), static_cast<float>(dt));
    const double b = m.step(static_cast<float>(z), static_cast<float>(rate), static_cast<float>(dt));
    worst = std::fmax(worst, std::fabs(a - b));
  }
  EXPECT_LT(worst, 2e-3);  // float rounding of a 30 deg signal over 20,000 steps
}

TEST(KalmanCompat, ConstantBiasIsEstimatedAndTheAngleFollows) {
  // Truth: angle = 10 + w t, w = 5 deg/s. Gyro: w + b, b = 1.5 deg/s. Measured angle: the truth, noise-free. The
  // model's bias is a random walk, so a constant bias is a steady state of the error dynamics
  // e+ = (I - K H) F e, which is stable: bias -> b, angle -> truth, rate -> w.
  const double w = 5.0, b = 1.5, dt = 0.01;
  Kalman k;
  k.setAngle(10.0f);
  double truth = 10.0;
  float angle = 0;
  for (int i = 1; i <= 6000; ++i) {
    truth = 10.0 + w * i * dt;
    angle = k.getAngle(static_cast<float>(truth), static_cast<float>(w + b), static_cast<float>(dt));
  }
  EXPECT_NEAR(angle, truth, 2e-3);
  EXPECT_NEAR(k.getRate(), w, 2e-3);
  EXPECT_NEAR((w + b) - k.getRate(), b, 2e-3);  // the bias estimate
}

TEST(KalmanCompat, StaticAngleZeroRateConvergesToTheMeasurement) {
  Kalman k;  // starts at 0 deg
  float angle = 0;
  for (int i = 0; i < 6000; ++i) angle = k.getAngle(30.0f, 0.0f, 0.01f);
  EXPECT_NEAR(angle, 30.0f, 1e-3);
  EXPECT_NEAR(k.getRate(), 0.0f, 1e-3);  // bias back to 0
  // And it gets there monotonically in the first seconds' sense: after 5 s it is well on the way.
  Kalman k2;
  for (int i = 0; i < 500; ++i) angle = k2.getAngle(30.0f, 0.0f, 0.01f);
  EXPECT_GT(angle, 20.0f);
}
