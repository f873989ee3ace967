// The motion driver's reference trajectories, checked against their definitions (no physics involved).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "app/verbs/run.h"
#include "sim/attitude.h"
#include "sim/motion.h"

using namespace imubench;

namespace {

World tableWorld() { return loadWorld(imubenchHome() + "/models/table.xml"); }

size_t index(const World& w, const std::string& name) { return static_cast<size_t>(w.joint(name) - w.joints.data()); }

}  // namespace

TEST(Motion, RateSegmentAdvancesExactlyRateTimesDuration) {
  World w = tableWorld();
  const double rate = 36 * kDeg;
  MotionDriver drv(w, {{2, 0, {}}, {5, 0, {{"yaw", PieceKind::Rate, rate}}}, {5, 0, {}}}, 0.1, {}, {});
  const size_t yaw = index(w, "yaw");
  EXPECT_NEAR(drv.reference(yaw, 1.9).p, 0, 1e-15);
  EXPECT_NEAR(drv.reference(yaw, 7.1).p - drv.reference(yaw, 1.9).p, rate * 5, 1e-12);
  for (double t = 2.06; t < 6.94; t += 0.01) {
    ASSERT_NEAR(drv.reference(yaw, t).v, rate, 1e-12) << t;
    ASSERT_NEAR(drv.reference(yaw, t).p, rate * (t - 2), 1e-12) << t;
  }
}

TEST(Motion, ReferenceIsSmoothAndSelfConsistent) {
  World w = tableWorld();
  const std::vector<Segment> segs = {{1, 0, {}},
                                     {1.5, 0, {{"x", PieceKind::Move, 0.05}}},
                                     {2, 0, {{"yaw", PieceKind::Rate, 1.0}, {"y", PieceKind::Rate, 0.02}}},
                                     {2, 3, {{"x", PieceKind::Sine, 0.01}}},
                                     {1, 0, {}}};
  MotionDriver drv(w, segs, 0.1, {}, {});
  const double h = 1e-6;
  for (size_t j = 0; j < w.joints.size(); ++j) {
    for (double t = 0.0005; t < 8.5; t += 0.0007) {
      const Reference a = drv.reference(j, t - h), b = drv.reference(j, t + h), r = drv.reference(j, t);
      ASSERT_NEAR((b.p - a.p) / (2 * h), r.v, 1e-5 * (1 + std::fabs(r.v))) << w.joints[j].name << " t=" << t;
      ASSERT_NEAR((b.v - a.v) / (2 * h), r.a, 1e-3 * (1 + std::fabs(r.a))) << w.joints[j].name << " t=" << t;
    }
  }
  // The move ends on its target and the sine oscillates about it.
  EXPECT_NEAR(drv.reference(index(w, "x"), 2.5).p, 0.05, 1e-12);
  EXPECT_NEAR(drv.reference(index(w, "x"), 4.0).p, 0.05, 1e-12);
  // The sine fades in over a quarter period (1/12 s at 3 Hz) with a quintic smootherstep, half-way at half of it, and
  // reaches its first crest at full amplitude; then it runs at full amplitude.
  EXPECT_NEAR(drv.reference(index(w, "x"), 4.5 + 1.0 / 24).p, 0.05 + 0.01 * 0.5 * std::sin(2 * kPi * 3 / 24), 1e-12);
  EXPECT_NEAR(drv.reference(index(w, "x"), 4.5 + 1.0 / 12).p, 0.05 + 0.01, 1e-12);
  EXPECT_NEAR(drv.reference(index(w, "x"), 5.5 + 1.0 / 12).p, 0.05 + 0.01 * std::sin(2 * kPi * 3 * (1 + 1.0 / 12)), 1e-12);
  // ... and ends at rest where it started.
  EXPECT_NEAR(drv.reference(index(w, "x"), 6.5).p, 0.05, 1e-12);
  EXPECT_NEAR(drv.reference(index(w, "x"), 6.5).v, 0, 1e-12);
}

namespace {

// Samples the reference of one joint on [t0, t1] every dt.
std::vector<Reference> sampled(const MotionDriver& drv, size_t j, double t0, double t1, double dt) {
  std::vector<Reference> out;
  for (double t = t0; t <= t1; t += dt) out.push_back(drv.reference(j, t));
  return out;
}

}  // namespace

TEST(Motion, RateStepsRampMonotonicallyFromOneRateToTheNext) {
  // The motor bench's 0 -> 500 rpm in 100 rpm steps with a blend as long as each step (each edge spans the whole
  // segment), and a stop: the velocity never leaves [previous rate, next rate] and never reverses.
  World w = tableWorld();
  const double rpm = 2 * kPi / 60;
  std::vector<Segment> segs = {{3, 0, {}}};
  for (int k = 1; k <= 5; ++k) segs.push_back({k == 5 ? 3.0 : 2.0, 0, {{"yaw", PieceKind::Rate, 100 * k * rpm}}});
  segs.push_back({2, 0, {}});
  MotionDriver drv(w, segs, 2.0, {}, {});
  const size_t yaw = index(w, "yaw");
  double t = 0, prev_v = 0;
  for (const Reference& r : sampled(drv, yaw, 0, 16, 1e-3)) {
    ASSERT_GE(r.v, -1e-12) << t;
    ASSERT_LE(r.v, 500 * rpm * (1 + 1e-12)) << t;
    if (t < 13) {
      ASSERT_GE(r.v, prev_v - 1e-12) << "speeding up, t = " << t;  // monotonic while speeding up
    } else {
      ASSERT_LE(r.v, prev_v + 1e-12) << "stopping, t = " << t;
    }
    prev_v = r.v;
    t += 1e-3;
  }
  // Every plateau's turn is exact: 2 s at 100..400 rpm and 3 s at 500.
  EXPECT_NEAR(drv.reference(yaw, 16).p, (2 * (100 + 200 + 300 + 400) + 3 * 500) * rpm, 1e-9);
}

TEST(Motion, ASegmentShorterThanTheBlendGetsAShorterBlendNotASpike) {
  World w = tableWorld();
  const double rate = 10 * kDeg;
  MotionDriver drv(w, {{0.3, 0, {}}, {1e-5, 0, {{"yaw", PieceKind::Rate, rate}}}, {0.5, 0, {}}}, 0.1, {}, {});
  const size_t yaw = index(w, "yaw");
  for (const auto& r : {sampled(drv, yaw, 0, 0.8, 1e-4), sampled(drv, yaw, 0.3 - 1e-5, 0.3 + 2e-5, 1e-9)})
    for (const Reference& ri : r) {
      ASSERT_GE(ri.v, 0);
      ASSERT_LE(ri.v, rate * (1 + 1e-12));
    }
  EXPECT_NEAR(drv.reference(yaw, 0.8).p, rate * 1e-5, 1e-15);
}

TEST(Motion, ASineFadesInAndOutWithoutAnAccelerationStep) {
  // 3 cm at 5 Hz for 5 s with the default fade (a quarter period, 50 ms): the steady part peaks at exactly A w^2, and
  // the reference starts and ends at rest with zero acceleration. Reaching a crest from rest in a quarter period
  // takes more than the sine's own acceleration: at least (4 / pi)^2 A w^2 = 1.62 A w^2 (accelerating then braking at
  // the bound covers a tau^2 / 4 in tau = T / 4), and the quintic envelope peaks at what sinePeaks (the speed limit's
  // check) says it does, found here by sampling the reference itself.
  World w = tableWorld();
  const double A = 0.03, f = 5, aw = A * 2 * kPi * f, aw2 = A * std::pow(2 * kPi * f, 2);
  MotionDriver drv(w, {{3, 0, {}}, {5, f, {{"x", PieceKind::Sine, A}}}, {2, 0, {}}}, 0.1, {}, {});
  const size_t x = index(w, "x");
  double steady = 0, any = 0, speed = 0;
  for (double t = 2.9; t <= 8.1; t += 2e-6) {
    const Reference r = drv.reference(x, t);
    any = std::max(any, std::fabs(r.a));
    speed = std::max(speed, std::fabs(r.v));
    if (t > 3.05 && t < 7.95) steady = std::max(steady, std::fabs(r.a));
  }
  EXPECT_NEAR(steady, aw2, 1e-6 * aw2);
  EXPECT_GT(any, 16 / (kPi * kPi) * aw2);
  const SinePeaks pk = sinePeaks(f, 5, defaultSineFade(f, 5));
  EXPECT_NEAR(any, pk.accel * aw2, 1e-6 * aw2);
  EXPECT_NEAR(speed, pk.speed * aw, 1e-6 * aw);
  EXPECT_LT(pk.accel, 3.0);  // the quintic's 2.92 (and 1.29 for the speed)
  for (double tb : {3.0, 8.0}) {
    for (double t : {tb - 1e-9, tb + 1e-9}) {
      const Reference r = drv.reference(x, t);
      EXPECT_NEAR(r.p, 0, 1e-9) << t;
      EXPECT_NEAR(r.v, 0, 1e-6) << t;
      EXPECT_NEAR(r.a, 0, 1e-3) << t;
    }
  }
  // A segment that does not hold whole half periods ends its fade out elsewhere on the sine: still at rest, still no
  // acceleration step, and sinePeaks still finds the reference's peaks.
  MotionDriver odd(w, {{1, 0, {}}, {5.07, f, {{"x", PieceKind::Sine, A}}}, {1, 0, {}}}, 0.1, {}, {});
  double any_odd = 0, speed_odd = 0;
  for (double t = 0.9; t <= 6.2; t += 2e-6) {
    const Reference r = odd.reference(x, t);
    any_odd = std::max(any_odd, std::fabs(r.a));
    speed_odd = std::max(speed_odd, std::fabs(r.v));
  }
  const SinePeaks pko = sinePeaks(f, 5.07, defaultSineFade(f, 5.07));
  EXPECT_NEAR(any_odd, pko.accel * aw2, 1e-6 * aw2);
  EXPECT_NEAR(speed_odd, pko.speed * aw, 1e-6 * aw);
  for (double t : {6.07 - 1e-9, 6.07 + 1e-9}) {
    const Reference r = odd.reference(x, t);
    EXPECT_NEAR(r.p, 0, 1e-9) << t;
    EXPECT_NEAR(r.v, 0, 1e-6) << t;
    EXPECT_NEAR(r.a, 0, 1e-3) << t;
  }
}

namespace {

// The crests of a reference over [t0, t1]: the values of |p - centre| at its local maxima, sampled every dt.
std::vector<double> crests(const MotionDriver& drv, size_t j, double t0, double t1, double dt, double centre) {
  std::vector<double> out;
  double a = std::fabs(drv.reference(j, t0).p - centre), b = std::fabs(drv.reference(j, t0 + dt).p - centre);
  for (double t = t0 + 2 * dt; t <= t1; t += dt) {
    const double c = std::fabs(drv.reference(j, t).p - centre);
    if (b > a && b >= c && b > 1e-9) out.push_back(b);
    a = b, b = c;
  }
  return out;
}

}  // namespace

TEST(Motion, ASineRunsAtTheAmplitudeCommandedForTheCyclesAsked) {
  // `translation`: 15 cm at 0.5 Hz for 10 s. The user asked for 5 cycles, i.e. 10 crests of 0.15 m; each fade may
  // take at most a quarter period, so at least 90 % of the segment's time, and every crest, is at full amplitude, and
  // the mean square of the position over the segment is at least 90 % of a steady sine's A^2 / 2 (it is at most 1:
  // |e| <= 1). (The earlier fade over min(2 periods, for_s / 3) reached full amplitude on 4 crests, mean square 0.59.)
  World w = tableWorld();
  const double A = 0.15, f = 0.5;
  MotionDriver drv(w, {{3, 0, {}}, {10, f, {{"x", PieceKind::Sine, A}}}, {2, 0, {}}}, 0.1, {}, {});
  const size_t x = index(w, "x");
  const std::vector<double> c = crests(drv, x, 3, 13, 1e-4, 0);
  ASSERT_EQ(c.size(), 10u);
  for (double v : c) EXPECT_NEAR(v, A, 1e-6 * A);
  double ms = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) ms += std::pow(drv.reference(x, 3 + 10.0 * (i + 0.5) / n).p, 2) / n;
  EXPECT_GE(ms, 0.9 * A * A / 2);
  EXPECT_LE(ms, A * A / 2);
  // `rig_sweep`'s one cycle (2 s at 0.5 Hz): both crests at full amplitude.
  World rig = loadWorld(imubenchHome() + "/models/rig.xml");
  MotionDriver one(rig, {{1, 0, {}}, {2, f, {{"roll", PieceKind::Sine, 15 * kDeg}}}, {1, 0, {}}}, 0.1, {}, {});
  const std::vector<double> c1 = crests(one, index(rig, "roll"), 1, 3, 1e-4, 0);
  ASSERT_EQ(c1.size(), 2u);
  for (double v : c1) EXPECT_NEAR(v, 15 * kDeg, 1e-6);
  // A longer fade on request (fade_s): 1.5 s in and out, so the first and the last crest of the ten are lower.
  MotionDriver slow(w, {{3, 0, {}}, {10, f, {{"x", PieceKind::Sine, A}}, 1.5}, {2, 0, {}}}, 0.1, {}, {});
  const std::vector<double> cs = crests(slow, x, 3, 13, 1e-4, 0);
  ASSERT_EQ(cs.size(), 10u);
  EXPECT_LT(cs.front(), 0.5 * A);
  EXPECT_LT(cs.back(), 0.5 * A);
  for (size_t i = 1; i + 1 < cs.size(); ++i) EXPECT_NEAR(cs[i], A, 1e-6 * A) << i;
}

TEST(Motion, UnknownOrLockedJointIsRefused) {
  World w = tableWorld();
  EXPECT_THROW(MotionDriver(w, {{1, 0, {{"roll", PieceKind::Move, 1}}}}, 0.1, {}, {}), SimError);
  World r = loadWorld(imubenchHome() + "/models/rig.xml");
  EXPECT_THROW(MotionDriver(r, {{1, 0, {{"roll", PieceKind::Move, 1}}}}, 0.1, {}, {"roll"}), SimError);
}

// imubench live plans its motion a segment at a time (MotionDriver::append): the driver it ends with is the one the
// whole list makes, and an append never changes the reference before the previous end minus blend_s / 2.
TEST(Motion, AppendedSegmentsMakeTheDriverTheWholeListMakes) {
  World w = tableWorld();
  const double blend = 0.04;
  const std::vector<Segment> segs = {{0.04, 0, {}},
                                     {0.04, 0, {{"yaw", PieceKind::Rate, 0.3}}},
                                     {0.08, 0, {{"yaw", PieceKind::Rate, 0.9}, {"x", PieceKind::Rate, 0.05}}},
                                     {0.04, 0, {{"x", PieceKind::Rate, -0.02}}},
                                     {0.5, 0, {{"y", PieceKind::Move, 0.03}}},
                                     {1.5, 3, {{"x", PieceKind::Sine, 0.01}}},
                                     {0.04, 0, {{"yaw", PieceKind::Rate, -0.4}}},
                                     {0.04, 0, {{"yaw", PieceKind::Rate, -0.4}}},  // appended: one longer piece
                                     {0.3, 0, {}},
                                     {0.3, 0, {}}};
  MotionDriver whole(w, segs, blend, {}, {});
  MotionDriver grown(w, {segs[0]}, blend, {}, {});
  double end = segs[0].duration;
  for (size_t k = 1; k < segs.size(); ++k) {
    std::vector<std::vector<double>> before(w.joints.size());
    for (size_t j = 0; j < w.joints.size(); ++j)
      for (double t = 0; t < end - blend / 2; t += 0.0013) before[j].push_back(grown.reference(j, t).p);
    grown.append(w, segs[k]);
    for (size_t j = 0; j < w.joints.size(); ++j) {
      size_t i = 0;
      for (double t = 0; t < end - blend / 2; t += 0.0013, ++i)
        ASSERT_EQ(grown.reference(j, t).p, before[j][i]) << "append " << k << " changed the past at t=" << t;
    }
    end += segs[k].duration;
  }
  EXPECT_NEAR(grown.duration(), whole.duration(), 1e-12);
  for (size_t j = 0; j < w.joints.size(); ++j)
    for (double t = 0; t < whole.duration() + 0.5; t += 0.0007) {
      const Reference a = whole.reference(j, t), b = grown.reference(j, t);
      ASSERT_NEAR(a.p, b.p, 1e-12) << w.joints[j].name << " t=" << t;
      ASSERT_NEAR(a.v, b.v, 1e-9) << w.joints[j].name << " t=" << t;
      ASSERT_NEAR(a.a, b.a, 1e-6) << w.joints[j].name << " t=" << t;
    }
  // The move lands on its target, wherever the earlier pieces took the joint.
  EXPECT_NEAR(grown.reference(index(w, "y"), 1.0).p, 0.03, 1e-12);
  Segment pose;
  pose.duration = 1;
  PoseSample a, b;
  b.t = 1;
  pose.pose = std::make_shared<PoseTrack>(std::vector<PoseSample>{a, b});
  EXPECT_THROW(grown.append(w, pose), SimError);
  EXPECT_THROW(grown.append(w, {1, 0, {{"nope", PieceKind::Rate, 1}}}), SimError);
}
