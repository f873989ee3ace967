// The motion driver's reference trajectories, checked against their definitions (no physics involved).
#include <gtest/gtest.h>

#include <cmath>

#include "app/runner.h"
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
  EXPECT_NEAR(drv.reference(index(w, "x"), 4.5 + 0.25 / 3).p, 0.05 + 0.01 * std::sin(2 * kPi * 3 * (0.25 / 3)), 1e-12);
}

TEST(Motion, UnknownOrLockedJointIsRefused) {
  World w = tableWorld();
  EXPECT_THROW(MotionDriver(w, {{1, 0, {{"roll", PieceKind::Move, 1}}}}, 0.1, {}, {}), SimError);
  World r = loadWorld(imubenchHome() + "/models/rig.xml");
  EXPECT_THROW(MotionDriver(r, {{1, 0, {{"roll", PieceKind::Move, 1}}}}, 0.1, {}, {"roll"}), SimError);
}
