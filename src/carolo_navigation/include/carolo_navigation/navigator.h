// The navigator's state machine, free of ROS: goal handling, when to plan, the control cycle,
// planner/controller patience, the recovery sequence, braking within the acceleration limits while
// the costmaps are not current, and the goal's result. The move_base node is the glue around it
// (ROS I/O, plugins, action server, planner thread); tests drive it with plain numbers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "carolo_navigation/velocity_limiter.h"

namespace carolo_navigation {

struct NavigatorConfig {
  double planner_frequency = 1.0;  // Hz; 0: plan once per goal (retried while failing)
  double controller_frequency = 5.0;
  double planner_patience = 5.0;      // s without a valid plan before recovery
  double controller_patience = 15.0;  // s without a valid command before recovery
  bool recovery_behavior_enabled = true;
  std::size_t recovery_behavior_count = 0;  // how many recovery behaviours are configured, run in order
  double acc_lim_x = 0.5;                   // m/s^2, braking and command limits
  double acc_lim_theta = 0.3;               // rad/s^2
};

// The local planner as the navigator sees it; the node adapts the plugin, tests provide fakes.
class LocalController {
 public:
  virtual ~LocalController() = default;
  // Hands the latest global plan (the one last reported by Navigator::onPlanResult) over.
  virtual bool setPlan() = 0;
  virtual bool isGoalReached() = 0;
  // A command for this cycle; false when the controller has none.
  virtual bool computeVelocityCommands(Twist2D& cmd) = 0;
  virtual void reset() = 0;
};

enum class GoalStatus { kSucceeded, kAborted, kPreempted };

struct GoalResult {
  GoalStatus status;
  std::string message;
};

enum class CommandKind {
  kVelocity,    // the local planner's command, limited to the acceleration limits
  kBrake,       // one braking step from the last command towards standstill
  kStandstill,  // exactly zero: the goal is over and the robot stopped
};

// Things worth a log line; the node words them.
enum class NavigatorEvent {
  kSensorOutageStarted,         // a costmap is not current: braking, the goal stays active
  kSensorOutageEnded,           // all costmaps current again: resuming
  kPlanRejected,                // the local planner rejected the global plan
  kPlannerPatienceExceeded,     // seconds = time without a valid plan
  kBrakingWithoutValidPlan,     // controlling, but the planner failed: no driving on an outdated plan
  kNonFiniteCommand,            // the local planner returned NaN/inf
  kControllerPatienceExceeded,  // seconds = time without a valid command
  kRecoveriesExhausted,
};

struct NavigatorNote {
  NavigatorEvent event;
  double seconds = 0.0;
};

struct CycleOutput {
  Twist2D command;  // always to be published
  CommandKind kind = CommandKind::kBrake;
  // Run this recovery behaviour (index into the configured list) now, then call recoveryDone().
  std::optional<std::size_t> recovery;
  std::optional<GoalResult> result;  // report to the action client
  bool done = false;                 // the goal is over and the robot stands still: no more cycles for it
  std::vector<NavigatorNote> notes;
};

class Navigator {
 public:
  using GoalId = std::uint64_t;

  // The controller must outlive the navigator. Throws std::invalid_argument for an unusable config
  // (the node checks the parameters first, with their names).
  Navigator(const NavigatorConfig& config, LocalController& controller);

  // A goal arrives (already validated and in the planning frame). replacing: it preempts the active
  // goal (e.g. the PoseFinder's goal every 0.5 s): the patience timers keep running and, while
  // controlling, the current plan is followed until a plan for the new goal arrives.
  GoalId newGoal(double now, bool replacing);
  // The client cancelled the goal: brake to standstill, then report preempted.
  void cancel();
  // The goal cannot be pursued (e.g. a rejected replacement): report aborted at once, then brake.
  void abort(const std::string& message);
  // The node shuts down: the goal ends with the robot commanded to zero at once.
  void halt();

  // Planning, for the planner thread. The goal to plan for now, if planning is due (at
  // planner_frequency while a goal is active; at once for a new goal).
  std::optional<GoalId> takePlanRequest(double now);
  // Seconds from now until takePlanRequest may return a goal (0 when due; a large value when idle).
  double secondsUntilPlanDue(double now) const;
  // The planner's result for goal_id; false when it was planned for an outdated goal (discard it).
  bool onPlanResult(double now, GoalId goal_id, bool success);

  // One control cycle at controller_frequency. costmaps_current: all costmaps are up to date.
  CycleOutput cycle(double now, bool costmaps_current);
  // The recovery behaviour announced by the last cycle has run.
  void recoveryDone(double now);

  bool active() const { return state_ != State::kIdle; }
  // Goal over, braking to standstill: no new goals or preemptions are taken until done.
  bool finishing() const { return state_ == State::kFinishing; }
  GoalId goalId() const { return goal_id_; }
  const Twist2D& lastCommand() const { return last_cmd_; }
  const NavigatorConfig& config() const { return config_; }

 private:
  enum class State { kIdle, kPlanning, kControlling, kClearing, kRecovering, kFinishing };
  enum class Trigger { kPlanning, kControlling };

  void startPlanning();
  void finish(GoalResult result, bool report_when_stopped);
  // Brake within the limits; in kFinishing also report the result and end at standstill.
  CycleOutput brake(CycleOutput out);
  CycleOutput finishingStep(CycleOutput out);

  NavigatorConfig config_;
  LocalController& controller_;
  State state_ = State::kIdle;
  Trigger trigger_ = Trigger::kPlanning;

  // Planning
  GoalId goal_id_ = 0;
  bool run_planner_ = false;
  GoalId planned_goal_id_ = 0;  // the goal of the last plan request
  double next_plan_time_ = 0.0;
  bool plan_ready_ = false;   // a new plan waits to be handed to the controller
  bool plan_failed_ = false;  // the last planning attempt failed
  double last_valid_plan_ = 0.0;

  // Control
  bool have_plan_ = false;
  double last_valid_control_ = 0.0;
  std::size_t recovery_index_ = 0;
  bool sensor_outage_ = false;
  Twist2D last_cmd_;

  // Finishing
  std::optional<GoalResult> pending_result_;
  bool report_when_stopped_ = false;
};

}  // namespace carolo_navigation
