#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "carolo_navigation/velocity_limiter.h"

using carolo_navigation::brakeStep;
using carolo_navigation::limitAcceleration;
using carolo_navigation::missedRate;
using carolo_navigation::Twist2D;

TEST(BrakeStep, ReachesStandstillInTheMinimalNumberOfStepsWithoutReversing) {
  const double acc = 0.5, acc_w = 0.3, dt = 0.2;
  for (const Twist2D start : {Twist2D{0.7, 0.3}, Twist2D{-0.2, -0.25}, Twist2D{0.05, 0.0}}) {
    Twist2D t = start;
    int steps = 0;
    while (!(t.v == 0.0 && t.omega == 0.0)) {
      const Twist2D next = brakeStep(t, acc, acc_w, dt);
      EXPECT_LE(std::abs(next.v - t.v), acc * dt + 1e-12);
      EXPECT_LE(std::abs(next.omega - t.omega), acc_w * dt + 1e-12);
      EXPECT_GE(next.v * start.v, 0.0);  // no reversal
      EXPECT_GE(next.omega * start.omega, 0.0);
      EXPECT_LE(std::abs(next.v), std::abs(t.v));  // never faster: a stale command is never repeated
      t = next;
      ASSERT_LT(++steps, 100);
    }
    const int expected = static_cast<int>(
        std::ceil(std::max(std::abs(start.v) / (acc * dt), std::abs(start.omega) / (acc_w * dt)) - 1e-9));
    EXPECT_EQ(steps, expected);
  }
}

TEST(BrakeStep, NonFiniteLastCommandBecomesStandstill) {
  const Twist2D t = brakeStep({std::numeric_limits<double>::quiet_NaN(), 0.2}, 0.5, 0.3, 0.2);
  EXPECT_EQ(t.v, 0.0);
  EXPECT_EQ(t.omega, 0.0);
}

TEST(LimitAcceleration, ClampsTheChangePerStep) {
  const Twist2D out = limitAcceleration({0.2, 0.0}, {0.7, -0.3}, 0.5, 0.3, 0.2);
  EXPECT_DOUBLE_EQ(out.v, 0.3);
  EXPECT_DOUBLE_EQ(out.omega, -0.06);
  const Twist2D same = limitAcceleration({0.2, 0.0}, {0.25, 0.01}, 0.5, 0.3, 0.2);
  EXPECT_DOUBLE_EQ(same.v, 0.25);
  EXPECT_DOUBLE_EQ(same.omega, 0.01);
}

TEST(MissedRate, FlagsCyclesLongerThanThePeriod) {
  EXPECT_FALSE(missedRate(0.19, 5.0));
  EXPECT_TRUE(missedRate(0.25, 5.0));
  EXPECT_FALSE(missedRate(10.0, 0.0));  // no rate requested
}
