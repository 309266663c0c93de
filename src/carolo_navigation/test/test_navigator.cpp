// The navigator's state machine against hand-computed expectations. Configuration: controller at
// 5 Hz (cycles every 0.2 s), acc_lim_x 0.5 m/s^2 and acc_lim_theta 0.25 rad/s^2, so one cycle changes
// v by at most 0.1 m/s and omega by at most 0.05 rad/s; planner at 2 Hz; planner_patience 1.0 s,
// controller_patience 1.9 s; two recovery behaviours.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <vector>

#include "carolo_navigation/navigator.h"

namespace carolo_navigation {
namespace {

constexpr double kStepV = 0.1;   // acc_lim_x * dt
constexpr double kStepW = 0.05;  // acc_lim_theta * dt
constexpr double kTol = 1e-9;

// Time of control cycle k (exact multiples, so the patience comparisons are hand-checkable).
double at(int k) {
  return k / 5.0;
}

NavigatorConfig testConfig() {
  NavigatorConfig c;
  c.planner_frequency = 2.0;
  c.controller_frequency = 5.0;
  c.planner_patience = 1.0;
  c.controller_patience = 1.9;
  c.recovery_behavior_enabled = true;
  c.recovery_behavior_count = 2;
  c.acc_lim_x = 0.5;
  c.acc_lim_theta = 0.25;
  return c;
}

class FakeController : public LocalController {
 public:
  bool setPlan() override {
    ++set_plan_calls;
    return accept_plan;
  }
  bool isGoalReached() override { return goal_reached; }
  bool computeVelocityCommands(Twist2D& cmd) override {
    ++compute_calls;
    cmd = wanted;
    return has_command;
  }
  void reset() override { ++reset_calls; }

  bool accept_plan = true;
  bool goal_reached = false;
  bool has_command = true;
  Twist2D wanted{0.3, 0.0};
  int set_plan_calls = 0, compute_calls = 0, reset_calls = 0;
};

bool hasNote(const CycleOutput& out, NavigatorEvent event) {
  for (const auto& n : out.notes)
    if (n.event == event) return true;
  return false;
}

class NavigatorTest : public ::testing::Test {
 protected:
  // A goal at cycle 0 whose first plan succeeds, then cycles until the command is `speed` (driving
  // straight). Returns the index of the next cycle.
  int driveAt(double speed) {
    controller.wanted = {speed, 0.0};
    goal = navigator.newGoal(at(0), false);
    EXPECT_EQ(navigator.takePlanRequest(at(0)), goal);
    EXPECT_TRUE(navigator.onPlanResult(at(0), goal, true));
    int k = 1;
    for (; navigator.lastCommand().v < speed - kTol; ++k) {
      const CycleOutput out = navigator.cycle(at(k), true);
      EXPECT_EQ(out.kind, CommandKind::kVelocity);
      EXPECT_NEAR(out.command.v, std::min(speed, k * kStepV), kTol);
    }
    return k;
  }

  FakeController controller;
  Navigator navigator{testConfig(), controller};
  Navigator::GoalId goal = 0;
};

TEST_F(NavigatorTest, ReachesTheGoalRampingWithinTheLimitsAndBrakesToStandstill) {
  goal = navigator.newGoal(at(0), false);
  EXPECT_EQ(controller.reset_calls, 1);
  // No plan yet: standstill held, the local planner not asked.
  CycleOutput out = navigator.cycle(at(0), true);
  EXPECT_EQ(out.kind, CommandKind::kBrake);
  EXPECT_EQ(out.command.v, 0.0);
  EXPECT_EQ(controller.compute_calls, 0);

  ASSERT_EQ(navigator.takePlanRequest(at(0)), goal);
  EXPECT_TRUE(navigator.onPlanResult(at(0) + 0.05, goal, true));
  // 0.3 m/s wanted: 0.1, 0.2, 0.3, 0.3.
  const std::vector<double> expected{0.1, 0.2, 0.3, 0.3};
  for (int k = 1; k <= 4; ++k) {
    out = navigator.cycle(at(k), true);
    EXPECT_EQ(out.kind, CommandKind::kVelocity);
    EXPECT_NEAR(out.command.v, expected[k - 1], kTol) << "cycle " << k;
    EXPECT_FALSE(out.result);
  }
  EXPECT_EQ(controller.set_plan_calls, 1);

  controller.goal_reached = true;
  out = navigator.cycle(at(5), true);
  ASSERT_TRUE(out.result);
  EXPECT_EQ(out.result->status, GoalStatus::kSucceeded);
  EXPECT_NEAR(out.command.v, 0.2, kTol);
  EXPECT_FALSE(out.done);
  out = navigator.cycle(at(6), true);
  EXPECT_NEAR(out.command.v, 0.1, kTol);
  EXPECT_FALSE(out.result);
  out = navigator.cycle(at(7), true);
  EXPECT_TRUE(out.done);
  EXPECT_EQ(out.kind, CommandKind::kStandstill);
  EXPECT_EQ(out.command.v, 0.0);
  EXPECT_FALSE(navigator.active());
  EXPECT_FALSE(navigator.takePlanRequest(at(8)));  // planning ends with the goal
}

TEST_F(NavigatorTest, PlansAtThePlannerFrequencyAndAtOnceForANewGoal) {
  goal = navigator.newGoal(0.0, false);
  EXPECT_EQ(navigator.takePlanRequest(0.0), goal);
  EXPECT_FALSE(navigator.takePlanRequest(0.3));  // 2 Hz: next at 0.5
  EXPECT_NEAR(navigator.secondsUntilPlanDue(0.3), 0.2, kTol);
  EXPECT_EQ(navigator.takePlanRequest(0.5), goal);
  const auto next = navigator.newGoal(0.6, true);
  EXPECT_EQ(navigator.secondsUntilPlanDue(0.6), 0.0);
  EXPECT_EQ(navigator.takePlanRequest(0.6), next);
}

TEST_F(NavigatorTest, PlannerPatienceExpiresThenRecoveriesInOrderThenAbort) {
  goal = navigator.newGoal(at(0), false);
  ASSERT_EQ(navigator.takePlanRequest(at(0)), goal);
  EXPECT_TRUE(navigator.onPlanResult(at(0), goal, false));
  std::vector<std::pair<std::size_t, int>> recoveries;  // {index, cycle}
  int aborted_at = -1;
  for (int k = 1; k <= 40 && aborted_at < 0; ++k) {
    const CycleOutput out = navigator.cycle(at(k), true);
    EXPECT_NE(out.kind, CommandKind::kVelocity);
    EXPECT_EQ(out.command.v, 0.0);
    if (out.recovery) {
      recoveries.emplace_back(*out.recovery, k);
      EXPECT_FALSE(navigator.takePlanRequest(at(k)));  // no planning while recovering
      navigator.recoveryDone(at(k) + 0.1);
      // Planning restarts at once after the recovery and fails again.
      const auto request = navigator.takePlanRequest(at(k) + 0.1);
      ASSERT_EQ(request, goal);
      navigator.onPlanResult(at(k) + 0.1, goal, false);
    }
    if (out.result) {
      EXPECT_EQ(out.result->status, GoalStatus::kAborted);
      EXPECT_EQ(out.result->message, "Failed to find a valid plan. Even after executing recovery behaviors.");
      EXPECT_TRUE(out.done);
      aborted_at = k;
    }
  }
  // patience 1.0 s from t = 0 ends at cycle 6 (1.2 s > 1.0 s); from the recovery's end at 1.3 s at
  // cycle 12 (2.4 s); from 2.5 s at cycle 18 (3.6 s): no recovery is left, abort.
  const std::vector<std::pair<std::size_t, int>> expected{{0, 6}, {1, 12}};
  EXPECT_EQ(recoveries, expected);
  EXPECT_EQ(aborted_at, 18);
  EXPECT_EQ(controller.reset_calls, 3);  // the goal and each recovery
  EXPECT_EQ(controller.compute_calls, 0);
  EXPECT_FALSE(navigator.active());
}

TEST_F(NavigatorTest, AfterARecoveryPlanningKeepsThePlannerSchedule) {
  goal = navigator.newGoal(0.0, false);
  for (double t : {0.0, 0.5, 1.0}) {  // 2 Hz, all failing
    ASSERT_EQ(navigator.takePlanRequest(t), goal) << t;
    navigator.onPlanResult(t, goal, false);
  }
  int k = 1;
  std::optional<std::size_t> recovery;
  for (; k <= 6 && !recovery; ++k) recovery = navigator.cycle(at(k), true).recovery;
  ASSERT_TRUE(recovery);
  EXPECT_EQ(k - 1, 6);  // 1.2 s > planner_patience 1.0 s
  navigator.recoveryDone(1.25);
  // The next slot after the request at 1.0 s is 1.5 s: the cleared costmaps fill in between.
  EXPECT_FALSE(navigator.takePlanRequest(1.25));
  EXPECT_NEAR(navigator.secondsUntilPlanDue(1.25), 0.25, kTol);
  EXPECT_EQ(navigator.takePlanRequest(1.5), goal);
}

TEST_F(NavigatorTest, WithoutRecoveryBehavioursThePlannerPatienceAbortsAtOnce) {
  NavigatorConfig config = testConfig();
  config.recovery_behavior_enabled = false;
  Navigator nav(config, controller);
  const auto id = nav.newGoal(0.0, false);
  nav.takePlanRequest(0.0);
  nav.onPlanResult(0.0, id, false);
  for (int k = 1; k <= 5; ++k) EXPECT_FALSE(nav.cycle(at(k), true).result) << "cycle " << k;
  const CycleOutput out = nav.cycle(at(6), true);
  ASSERT_TRUE(out.result);
  EXPECT_EQ(out.result->status, GoalStatus::kAborted);
  EXPECT_FALSE(out.recovery);
}

TEST_F(NavigatorTest, ControllerFailureBrakesThenRecoversAfterThePatience) {
  int k = driveAt(0.2);  // 0.1 at cycle 1, 0.2 at cycle 2
  ASSERT_EQ(k, 3);
  EXPECT_NEAR(navigator.cycle(at(3), true).command.v, 0.2, kTol);  // last valid command at 0.6 s
  controller.has_command = false;
  // Braking 0.1 per cycle from 0.2; controller_patience 1.9 s from 0.6 s ends at cycle 13 (2.6 s).
  EXPECT_NEAR(navigator.cycle(at(4), true).command.v, 0.1, kTol);
  EXPECT_EQ(navigator.cycle(at(5), true).command.v, 0.0);
  for (k = 6; k <= 12; ++k) {
    const CycleOutput out = navigator.cycle(at(k), true);
    EXPECT_FALSE(out.recovery) << "cycle " << k;
    EXPECT_FALSE(hasNote(out, NavigatorEvent::kControllerPatienceExceeded)) << "cycle " << k;
  }
  CycleOutput out = navigator.cycle(at(13), true);
  EXPECT_TRUE(hasNote(out, NavigatorEvent::kControllerPatienceExceeded));
  out = navigator.cycle(at(14), true);
  ASSERT_TRUE(out.recovery);
  EXPECT_EQ(*out.recovery, 0u);
  const int resets = controller.reset_calls;
  navigator.recoveryDone(at(14));
  EXPECT_EQ(controller.reset_calls, resets + 1);
  // A new plan after the recovery and a working controller: driving resumes from standstill.
  ASSERT_EQ(navigator.takePlanRequest(at(14)), goal);
  navigator.onPlanResult(at(14), goal, true);
  controller.has_command = true;
  out = navigator.cycle(at(15), true);
  EXPECT_EQ(out.kind, CommandKind::kVelocity);
  EXPECT_NEAR(out.command.v, 0.1, kTol);
  EXPECT_FALSE(out.result);
}

TEST_F(NavigatorTest, NonFiniteCommandIsNeverSent) {
  driveAt(0.2);
  controller.wanted = {std::numeric_limits<double>::quiet_NaN(), 0.0};
  const CycleOutput out = navigator.cycle(at(10), true);
  EXPECT_EQ(out.kind, CommandKind::kBrake);
  EXPECT_NEAR(out.command.v, 0.1, kTol);
  EXPECT_TRUE(hasNote(out, NavigatorEvent::kNonFiniteCommand));
}

TEST_F(NavigatorTest, StaleCostmapsBrakeWithinTheLimitsKeepTheGoalAndResumeWhenCurrent) {
  controller.wanted = {0.5, 0.2};
  goal = navigator.newGoal(at(0), false);
  navigator.takePlanRequest(at(0));
  navigator.onPlanResult(at(0), goal, true);
  // Up to speed: v 0.1 .. 0.5, omega 0.05 .. 0.2.
  for (int k = 1; k <= 5; ++k) navigator.cycle(at(k), true);
  ASSERT_NEAR(navigator.lastCommand().v, 0.5, kTol);
  ASSERT_NEAR(navigator.lastCommand().omega, 0.2, kTol);

  const int computes = controller.compute_calls;
  const std::vector<double> v{0.4, 0.3, 0.2, 0.1, 0.0}, w{0.15, 0.1, 0.05, 0.0, 0.0};
  int k = 6;
  for (std::size_t i = 0; i < v.size(); ++i, ++k) {
    const CycleOutput out = navigator.cycle(at(k), false);
    EXPECT_EQ(out.kind, CommandKind::kBrake);
    EXPECT_NEAR(out.command.v, v[i], kTol) << "stale cycle " << i;
    EXPECT_NEAR(out.command.omega, w[i], kTol) << "stale cycle " << i;
    EXPECT_EQ(hasNote(out, NavigatorEvent::kSensorOutageStarted), i == 0);
  }
  // Blind for 5 s, longer than either patience: standing still, goal active, nothing recovered.
  for (; k <= 36; ++k) {
    const CycleOutput out = navigator.cycle(at(k), false);
    EXPECT_EQ(out.command.v, 0.0);
    EXPECT_EQ(out.command.omega, 0.0);
    EXPECT_FALSE(out.recovery);
    EXPECT_FALSE(out.result);
  }
  EXPECT_EQ(controller.compute_calls, computes);  // the local planner is never asked while blind
  EXPECT_TRUE(navigator.active());

  const CycleOutput out = navigator.cycle(at(k), true);
  EXPECT_TRUE(hasNote(out, NavigatorEvent::kSensorOutageEnded));
  EXPECT_EQ(out.kind, CommandKind::kVelocity);
  EXPECT_NEAR(out.command.v, 0.1, kTol);
  EXPECT_NEAR(out.command.omega, 0.05, kTol);
}

TEST_F(NavigatorTest, ABlindSpellDoesNotCountTowardsThePatience) {
  int k = driveAt(0.2);
  navigator.cycle(at(k++), true);                      // the last valid command: cycle 3 (0.6 s)
  for (; k <= 20; ++k) navigator.cycle(at(k), false);  // blind until cycle 20 (4.0 s)
  // Current again, but the controller has no command: controller_patience (1.9 s) counts from the
  // last blind cycle, so it expires at cycle 30 (6.0 s), not at once.
  controller.has_command = false;
  int exceeded_at = -1;
  for (; k <= 40 && exceeded_at < 0; ++k)
    if (hasNote(navigator.cycle(at(k), true), NavigatorEvent::kControllerPatienceExceeded)) exceeded_at = k;
  EXPECT_EQ(exceeded_at, 30);
}

TEST_F(NavigatorTest, RecoveriesRunOnlyAtStandstill) {
  NavigatorConfig config = testConfig();
  config.planner_patience = 0.3;
  Navigator nav(config, controller);
  controller.wanted = {0.3, 0.0};
  const auto id = nav.newGoal(at(0), false);
  nav.takePlanRequest(at(0));
  nav.onPlanResult(at(0), id, true);
  for (int k = 1; k <= 3; ++k) nav.cycle(at(k), true);  // 0.1, 0.2, 0.3 m/s
  ASSERT_NEAR(nav.lastCommand().v, 0.3, kTol);
  // The planner fails at 0.8 s: the patience (0.3 s since the plan at 0 s) is over at once, but the
  // recovery waits for standstill: braking 0.2, 0.1, then 0 with the recovery.
  nav.onPlanResult(at(4), id, false);
  const std::vector<double> expected{0.2, 0.1, 0.0};
  for (int i = 0; i < 3; ++i) {
    const CycleOutput out = nav.cycle(at(4 + i), true);
    EXPECT_NEAR(out.command.v, expected[i], kTol) << "cycle " << 4 + i;
    EXPECT_EQ(out.recovery.has_value(), i == 2) << "cycle " << 4 + i;
  }
}

TEST_F(NavigatorTest, PreemptionBrakesToStandstillThenReportsPreempted) {
  const int k = driveAt(0.3);
  navigator.cancel();
  EXPECT_TRUE(navigator.finishing());
  EXPECT_FALSE(navigator.takePlanRequest(at(k)));
  const int computes = controller.compute_calls;
  CycleOutput out = navigator.cycle(at(k), true);
  EXPECT_NEAR(out.command.v, 0.2, kTol);
  EXPECT_FALSE(out.result);  // reported only at standstill
  out = navigator.cycle(at(k + 1), true);
  EXPECT_NEAR(out.command.v, 0.1, kTol);
  EXPECT_FALSE(out.result);
  out = navigator.cycle(at(k + 2), true);
  EXPECT_EQ(out.kind, CommandKind::kStandstill);
  ASSERT_TRUE(out.result);
  EXPECT_EQ(out.result->status, GoalStatus::kPreempted);
  EXPECT_TRUE(out.done);
  EXPECT_EQ(controller.compute_calls, computes);
}

TEST_F(NavigatorTest, BrakingFromASpeedOffTheStepGridNeverStepsBeyondTheLimit) {
  // 0.2004 m/s is two brake steps and 0.0004: the commands 0.1004, 0.0004, 0 (the remainder is below
  // 1e-3 but not snapped to zero a step early), each change at most acc_lim_x * dt.
  controller.wanted = {0.2004, 0.0};
  const int k = driveAt(0.2004);
  navigator.cancel();
  std::vector<double> published{navigator.lastCommand().v};
  for (int j = 0; j < 10 && navigator.active(); ++j) published.push_back(navigator.cycle(at(k + j), true).command.v);
  const std::vector<double> expected{0.2004, 0.1004, 0.0004, 0.0};
  ASSERT_EQ(published.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(published[i], expected[i], kTol) << i;
  for (size_t i = 1; i < published.size(); ++i) EXPECT_LE(std::abs(published[i] - published[i - 1]), kStepV + kTol);
}

TEST_F(NavigatorTest, AbortReportsAtOnceThenBrakes) {
  const int k = driveAt(0.2);
  navigator.abort("goal rejected: goal position is not finite");
  CycleOutput out = navigator.cycle(at(k), true);
  ASSERT_TRUE(out.result);
  EXPECT_EQ(out.result->status, GoalStatus::kAborted);
  EXPECT_EQ(out.result->message, "goal rejected: goal position is not finite");
  EXPECT_NEAR(out.command.v, 0.1, kTol);
  out = navigator.cycle(at(k + 1), true);
  EXPECT_TRUE(out.done);
  EXPECT_FALSE(out.result);
}

TEST_F(NavigatorTest, ANewGoalReplacesTheOldOneAndItsOutdatedPlanIsDiscarded) {
  int k = driveAt(0.3);
  ASSERT_EQ(navigator.takePlanRequest(at(k)), goal);  // a plan for the old goal is under way
  const auto old_goal = goal;
  const int resets = controller.reset_calls, plans = controller.set_plan_calls;
  const auto new_goal = navigator.newGoal(at(k), true);
  EXPECT_NE(new_goal, old_goal);
  EXPECT_FALSE(navigator.onPlanResult(at(k), old_goal, true));  // outdated: discarded
  // Until the new goal's plan arrives the robot follows the current plan (no reset, no stop).
  CycleOutput out = navigator.cycle(at(k), true);
  EXPECT_EQ(out.kind, CommandKind::kVelocity);
  EXPECT_NEAR(out.command.v, 0.3, kTol);
  EXPECT_EQ(controller.reset_calls, resets);
  EXPECT_EQ(controller.set_plan_calls, plans);
  ASSERT_EQ(navigator.takePlanRequest(at(k)), new_goal);  // planned at once, not at the next 2 Hz slot
  EXPECT_TRUE(navigator.onPlanResult(at(k), new_goal, true));
  out = navigator.cycle(at(++k), true);
  EXPECT_EQ(controller.set_plan_calls, plans + 1);
  EXPECT_EQ(out.kind, CommandKind::kVelocity);
  EXPECT_FALSE(out.result);
}

TEST_F(NavigatorTest, ReplacingGoalsKeepThePlannerPatienceRunning) {
  // A failing planner with a new goal every 0.5 s (the PoseFinder's rate) still ends in recovery at
  // the same cycle as without them: cycle 6 (1.2 s > planner_patience 1.0 s).
  goal = navigator.newGoal(at(0), false);
  int recovery_at = -1;
  for (int k = 1; k <= 10 && recovery_at < 0; ++k) {
    if (k % 2 == 0) goal = navigator.newGoal(at(k) - 0.1, true);
    if (const auto request = navigator.takePlanRequest(at(k) - 0.05))
      navigator.onPlanResult(at(k) - 0.05, *request, false);
    const CycleOutput out = navigator.cycle(at(k), true);
    if (out.recovery) recovery_at = k;
  }
  EXPECT_EQ(recovery_at, 6);
}

TEST_F(NavigatorTest, NoCommandOnAStalePlan) {
  int k = driveAt(0.3);
  EXPECT_TRUE(navigator.onPlanResult(at(k), goal, true));  // a fresh plan at 0.8 s: patience runs from there
  EXPECT_EQ(navigator.cycle(at(k++), true).kind, CommandKind::kVelocity);
  // The planner fails: the plan the controller holds is outdated, so brake at once.
  EXPECT_TRUE(navigator.onPlanResult(at(k), goal, false));
  const int computes = controller.compute_calls;
  const std::vector<double> expected{0.2, 0.1, 0.0};
  for (double v : expected) {
    const CycleOutput out = navigator.cycle(at(k++), true);
    EXPECT_EQ(out.kind, CommandKind::kBrake);
    EXPECT_NEAR(out.command.v, v, kTol);
    EXPECT_TRUE(hasNote(out, NavigatorEvent::kBrakingWithoutValidPlan));
  }
  EXPECT_EQ(controller.compute_calls, computes);
  // A plan the local planner rejects counts as a failure too.
  controller.accept_plan = false;
  EXPECT_TRUE(navigator.onPlanResult(at(k), goal, true));
  const CycleOutput out = navigator.cycle(at(k), true);
  EXPECT_TRUE(hasNote(out, NavigatorEvent::kPlanRejected));
  EXPECT_EQ(out.kind, CommandKind::kBrake);
  EXPECT_EQ(out.command.v, 0.0);
  EXPECT_EQ(controller.compute_calls, computes);
}

TEST_F(NavigatorTest, AReplacingGoalBeforeTheFirstPlanKeepsTheRobotStopped) {
  goal = navigator.newGoal(at(0), false);
  navigator.takePlanRequest(at(0));
  goal = navigator.newGoal(at(1), true);
  const CycleOutput out = navigator.cycle(at(1), true);
  EXPECT_EQ(out.kind, CommandKind::kBrake);
  EXPECT_EQ(out.command.v, 0.0);
  EXPECT_EQ(controller.compute_calls, 0);
}

TEST(NavigatorConfigTest, RejectsUnusableValues) {
  FakeController controller;
  NavigatorConfig config = testConfig();
  config.controller_frequency = 0.0;
  EXPECT_THROW(Navigator(config, controller), std::invalid_argument);
  config = testConfig();
  config.acc_lim_x = -1.0;
  EXPECT_THROW(Navigator(config, controller), std::invalid_argument);
}

}  // namespace
}  // namespace carolo_navigation
