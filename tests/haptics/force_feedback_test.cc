// Force feedback: the spring pulls toward the set-point, contacts push the grip the way they
// push the glider, and every clamp and NaN guard holds.
#include "haptics/force_feedback.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "haptics/falcon_kinematics.h"

namespace haptics {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using A3 = std::array<double, 3>;

double Norm(const A3& f) { return std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]); }

FeedbackConfig On() {
  FeedbackConfig c;
  c.enabled = true;
  return c;
}

TEST(ForceFeedback, DisabledGivesZeros) {
  FeedbackConfig c = On();
  c.enabled = false;
  EXPECT_EQ(FeedbackForce(c, {0.5, 0, 0}, {-0.5, 0, 0}, {0, 0, 100}), (A3{0, 0, 0}));
}

TEST(ForceFeedback, SpringPullsTowardTheTarget) {
  FeedbackConfig c = On();
  c.spring_n = 2.0;
  c.contact_gain = 0;
  const A3 f = FeedbackForce(c, {0.2, -0.5, 0.0}, {0.5, -0.75, kNaN}, {0, 0, 0});
  EXPECT_NEAR(f[0], 2.0 * 0.3, 1e-12);    // target to the right: pushed right
  EXPECT_NEAR(f[1], 2.0 * -0.25, 1e-12);  // target below: pushed down
  EXPECT_EQ(f[2], 0.0);                   // no target on z
  // at the target, nothing
  EXPECT_EQ(FeedbackForce(c, {0.1, 0.2, 0.3}, {0.1, 0.2, 0.3}, {0, 0, 0}), (A3{0, 0, 0}));
}

TEST(ForceFeedback, ContactPushesTheGripLikeTheGlider) {
  FeedbackConfig c = On();
  c.spring_n = 0;
  c.contact_gain = 0.5;
  // the seafloor pushes the glider up (ENU +z): the grip goes up (device +y)
  A3 f = FeedbackForce(c, {0, 0, 0}, {kNaN, kNaN, kNaN}, {0, 0, 4.0});
  EXPECT_NEAR(f[0], 0.0, 1e-12);
  EXPECT_NEAR(f[1], 2.0, 1e-12);
  EXPECT_NEAR(f[2], 0.0, 1e-12);
  // a push to the east goes right (+x), a push to the north goes away from the pilot (-z)
  f = FeedbackForce(c, {0, 0, 0}, {kNaN, kNaN, kNaN}, {2.0, 4.0, 0});
  EXPECT_NEAR(f[0], 1.0, 1e-12);
  EXPECT_NEAR(f[1], 0.0, 1e-12);
  EXPECT_NEAR(f[2], -2.0, 1e-12);
  EXPECT_EQ(EnuToDevice({1, 2, 3}), (A3{1, 3, -2}));
}

TEST(ForceFeedback, TotalIsClamped) {
  FeedbackConfig c = On();
  c.spring_n = 100;
  c.max_force_n = 4.0;
  const A3 f = FeedbackForce(c, {-1, 1, 0}, {1, -1, 0}, {0, 0, 1e6});
  EXPECT_NEAR(Norm(f), 4.0, 1e-9);
  // never above the Falcon's cap, whatever the configuration says
  c.max_force_n = 1e9;
  EXPECT_NEAR(Norm(FeedbackForce(c, {-1, 1, 0}, {1, -1, 0}, {0, 0, 0})), falcon::kMaxForceN, 1e-9);
  c.max_force_n = kNaN;
  EXPECT_LE(Norm(FeedbackForce(c, {-1, 1, 0}, {1, -1, 0}, {0, 0, 0})), falcon::kMaxForceN + 1e-9);
  c.max_force_n = -1;
  EXPECT_EQ(Norm(FeedbackForce(c, {-1, 1, 0}, {1, -1, 0}, {0, 0, 0})), 0.0);
  // the direction is kept
  c.max_force_n = 4.0;
  const A3 g = FeedbackForce(c, {0, 0, 0}, {1, 0, 0}, {0, 0, 0});
  EXPECT_NEAR(g[0], 4.0, 1e-12);
  EXPECT_EQ(g[1], 0.0);
}

TEST(ForceFeedback, NaNDropsOnlyItsTerm) {
  FeedbackConfig c = On();
  c.spring_n = 2.0;
  c.contact_gain = 0.5;
  // NaN axis: no spring on that axis; the rest stays
  A3 f = FeedbackForce(c, {kNaN, 0, 0}, {0.5, 0.5, 0}, {0, 0, 2.0});
  EXPECT_EQ(f[0], 0.0);
  EXPECT_NEAR(f[1], 1.0 + 1.0, 1e-12);
  // NaN or inf contact: no contact term
  f = FeedbackForce(c, {0, 0, 0}, {0.5, 0, 0}, {kNaN, 0, 1});
  EXPECT_NEAR(f[0], 1.0, 1e-12);
  EXPECT_EQ(f[1], 0.0);
  f = FeedbackForce(c, {0, 0, 0}, {0, 0, 0}, {0, 0, std::numeric_limits<double>::infinity()});
  EXPECT_EQ(f, (A3{0, 0, 0}));
  // NaN gains drop their terms
  c.spring_n = kNaN;
  c.contact_gain = kNaN;
  EXPECT_EQ(FeedbackForce(c, {0, 0, 0}, {1, 1, 1}, {5, 5, 5}), (A3{0, 0, 0}));
}

TEST(ForceFeedback, DampingOpposesMotion) {
  FeedbackConfig c = On();
  c.spring_n = 0;
  c.contact_gain = 0;
  c.damping = 0.5;
  const A3 f = FeedbackForce(c, {0, 0, 0}, {kNaN, kNaN, kNaN}, {0, 0, 0}, {2.0, -1.0, kNaN});
  EXPECT_NEAR(f[0], -1.0, 1e-12);
  EXPECT_NEAR(f[1], 0.5, 1e-12);
  EXPECT_EQ(f[2], 0.0);
  // the four-argument form has no velocity, so no damping
  EXPECT_EQ(FeedbackForce(c, {0, 0, 0}, {kNaN, kNaN, kNaN}, {0, 0, 0}), (A3{0, 0, 0}));
}

}  // namespace
}  // namespace haptics
