// turnOnTheSpot against a brute-force simulation of the turn: it ends at the heading, never exceeds
// the limits, and brakes the linear velocity first.
#include <gtest/gtest.h>

#include <cmath>

#include "carolo_teb_planner/deployed_teb_config.h"
#include "carolo_teb_planner/goal_approach.h"
#include "carolo_teb_planner/yaml_params.h"

using carolo_teb_planner::readDeployedTebConfig;
using carolo_teb_planner::TebConfig;
using carolo_teb_planner::turnOnTheSpot;
using carolo_teb_planner::Velocity;

namespace {
// The deployed configuration (carolo_bringup/config/navigation.yaml, path from CMake).
TebConfig config() {
  return readDeployedTebConfig(CAROLO_NAVIGATION_YAML, CAROLO_ROBOT_YAML);
}

// Integrates the commands until the heading error is within tol and the robot is still.
double turn(const TebConfig& c, double error, Velocity v, double dt, int* steps, double* max_dw, double* max_w) {
  *max_dw = *max_w = 0;
  for (*steps = 0; *steps < 2000; ++*steps) {
    const Velocity next = turnOnTheSpot(c, error, v, dt);
    *max_dw = std::max(*max_dw, std::abs(next.omega - v.omega));
    *max_w = std::max(*max_w, std::abs(next.omega));
    v = next;
    error -= v.omega * dt;
    if (std::abs(error) < 0.01 && std::abs(v.omega) < 0.05 && v.v == 0.0) break;
  }
  return error;
}
}  // namespace

TEST(TurnOnTheSpot, EndsAtTheHeadingWithinTheLimits) {
  const TebConfig c = config();
  const double dt = 0.1;
  for (double error : {0.3, -0.3, 1.0, -2.5, 3.1}) {
    int steps = 0;
    double max_dw = 0, max_w = 0;
    const double left = turn(c, error, Velocity{}, dt, &steps, &max_dw, &max_w);
    EXPECT_LT(steps, 2000) << error;
    EXPECT_LT(std::abs(left), 0.05) << error;  // the yaw tolerance of the closed loop is 0.2 rad
    EXPECT_LE(max_dw, c.acc_lim_theta * dt + 1e-12) << error;
    EXPECT_LE(max_w, c.max_vel_theta + 1e-12) << error;
    // the bang-bang profile needs at least 2·sqrt(|e|/a) (triangle) seconds
    EXPECT_GE(steps * dt + dt, 2.0 * std::sqrt(std::min(std::abs(error), 1.0) / c.acc_lim_theta) * 0.9) << error;
  }
}

TEST(TurnOnTheSpot, BrakesTheLinearVelocityWithinItsLimit) {
  const TebConfig c = config();
  Velocity v{0.4, 0.0};
  for (int k = 0; k < 20; ++k) {
    const Velocity next = turnOnTheSpot(c, 0.5, v, 0.1);
    EXPECT_LE(v.v - next.v, c.acc_lim_x * 0.1 + 1e-12);
    EXPECT_GE(next.v, 0.0);
    v = next;
  }
  EXPECT_EQ(v.v, 0.0);
  Velocity back{-0.2, 0.0};
  EXPECT_NEAR(turnOnTheSpot(c, 0.5, back, 0.1).v, -0.15, 1e-12);
}
