#include "carolo_navigation/navigator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace carolo_navigation {

namespace {

// The retry period of planning once per goal (planner_frequency 0) while the planner fails.
constexpr double kPlanOnceRetryPeriod = 0.1;

void require(bool condition, const char* what) {
  if (!condition) throw std::invalid_argument(std::string("Navigator: ") + what);
}

}  // namespace

Navigator::Navigator(const NavigatorConfig& config, LocalController& controller)
    : config_(config), controller_(controller) {
  require(std::isfinite(config.planner_frequency) && config.planner_frequency >= 0.0, "planner_frequency must be >= 0");
  require(std::isfinite(config.controller_frequency) && config.controller_frequency > 0.0,
          "controller_frequency must be > 0");
  require(std::isfinite(config.planner_patience) && config.planner_patience >= 0.0, "planner_patience must be >= 0");
  require(std::isfinite(config.controller_patience) && config.controller_patience >= 0.0,
          "controller_patience must be >= 0");
  require(std::isfinite(config.acc_lim_x) && config.acc_lim_x > 0.0, "acc_lim_x must be > 0");
  require(std::isfinite(config.acc_lim_theta) && config.acc_lim_theta > 0.0, "acc_lim_theta must be > 0");
}

Navigator::GoalId Navigator::newGoal(double now, bool replacing) {
  // Only an active goal can be replaced; a finishing one is over.
  replacing = replacing && state_ != State::kIdle && state_ != State::kFinishing;
  // A goal replacing an active one keeps the patience timers (so a failing planner still ends in
  // recovery and abort) and, while controlling, the current plan and the local planner's warm start
  // until the new plan arrives.
  const bool keep_plan = replacing && state_ == State::kControlling && have_plan_;
  ++goal_id_;
  startPlanning();
  if (!keep_plan) plan_ready_ = false;
  if (!replacing) {
    plan_failed_ = false;
    last_valid_plan_ = now;
    last_valid_control_ = now;
    recovery_index_ = 0;
    pending_result_.reset();
  }
  if (keep_plan || (replacing && (state_ == State::kClearing || state_ == State::kRecovering))) return goal_id_;
  state_ = State::kPlanning;
  have_plan_ = false;
  controller_.reset();
  return goal_id_;
}

void Navigator::cancel() {
  if (state_ == State::kIdle || state_ == State::kFinishing) return;
  finish({GoalStatus::kPreempted, ""}, true);
}

void Navigator::abort(const std::string& message) {
  if (state_ == State::kIdle || state_ == State::kFinishing) return;
  finish({GoalStatus::kAborted, message}, false);
}

void Navigator::halt() {
  run_planner_ = false;
  pending_result_.reset();
  state_ = State::kIdle;
  last_cmd_ = Twist2D();
}

void Navigator::startPlanning() {
  // A new goal is planned at once (takePlanRequest compares goal ids); otherwise, e.g. after a
  // recovery, planning keeps its planner_frequency schedule, which gives the cleared costmaps time to
  // fill again: planning at once into an empty costmap lets the robot drive off into the obstacles
  // that had blocked it, and the recoveries never end.
  run_planner_ = true;
}

void Navigator::finish(GoalResult result, bool report_when_stopped) {
  run_planner_ = false;
  state_ = State::kFinishing;
  pending_result_ = std::move(result);
  report_when_stopped_ = report_when_stopped;
}

std::optional<Navigator::GoalId> Navigator::takePlanRequest(double now) {
  if (!run_planner_) return std::nullopt;
  if (planned_goal_id_ == goal_id_ && now < next_plan_time_) return std::nullopt;
  planned_goal_id_ = goal_id_;
  const double period = config_.planner_frequency > 0.0 ? 1.0 / config_.planner_frequency : kPlanOnceRetryPeriod;
  next_plan_time_ = now + period;
  return goal_id_;
}

double Navigator::secondsUntilPlanDue(double now) const {
  if (!run_planner_) return std::numeric_limits<double>::infinity();
  if (planned_goal_id_ != goal_id_) return 0.0;
  return std::max(0.0, next_plan_time_ - now);
}

bool Navigator::onPlanResult(double now, GoalId goal_id, bool success) {
  if (goal_id != goal_id_ || state_ == State::kIdle || state_ == State::kFinishing) return false;
  if (success) {
    plan_ready_ = true;
    plan_failed_ = false;
    last_valid_plan_ = now;
    if (config_.planner_frequency <= 0.0) run_planner_ = false;  // once per goal; retried only while failing
  } else {
    plan_failed_ = true;
  }
  return true;
}

CycleOutput Navigator::brake(CycleOutput out) {
  out.command = brakeStep(last_cmd_, config_.acc_lim_x, config_.acc_lim_theta, 1.0 / config_.controller_frequency);
  out.kind = CommandKind::kBrake;
  last_cmd_ = out.command;
  return out;
}

CycleOutput Navigator::finishingStep(CycleOutput out) {
  out = brake(std::move(out));
  // Exactly zero, which braking reaches: snapping a remainder below isStopped's 1e-3 to zero made the
  // last step acc * dt plus that remainder (navigator_free saw 0.0502 m/s in one 0.1 s cycle).
  const bool stopped = last_cmd_.v == 0.0 && last_cmd_.omega == 0.0;
  if (pending_result_ && (!report_when_stopped_ || stopped)) {
    out.result = std::move(pending_result_);
    pending_result_.reset();
  }
  if (stopped) {
    last_cmd_ = Twist2D();
    out.command = last_cmd_;
    out.kind = CommandKind::kStandstill;
    out.done = true;
    state_ = State::kIdle;
  }
  return out;
}

CycleOutput Navigator::cycle(double now, bool costmaps_current) {
  CycleOutput out;
  switch (state_) {
    case State::kIdle:
      last_cmd_ = Twist2D();
      out.command = last_cmd_;
      out.kind = CommandKind::kStandstill;
      out.done = true;
      return out;
    case State::kFinishing:
      return finishingStep(std::move(out));
    case State::kRecovering:  // recoveryDone() not called yet
      return brake(std::move(out));
    default:
      break;
  }

  // Never drive blind (move_base's sensor check, extended to the global costmap the plans come from):
  // the local planner is not asked, the robot brakes and the goal stays active. The outage does not
  // count towards the patience timers; driving resumes as soon as the data is current again.
  if (!costmaps_current) {
    if (!sensor_outage_) out.notes.push_back({NavigatorEvent::kSensorOutageStarted});
    sensor_outage_ = true;
    last_valid_control_ = now;
    last_valid_plan_ = now;
    return brake(std::move(out));
  }
  if (sensor_outage_) {
    out.notes.push_back({NavigatorEvent::kSensorOutageEnded});
    sensor_outage_ = false;
  }

  if (plan_ready_) {
    plan_ready_ = false;
    if (controller_.setPlan()) {
      have_plan_ = true;
      if (state_ == State::kPlanning) state_ = State::kControlling;
    } else {
      out.notes.push_back({NavigatorEvent::kPlanRejected});
      plan_failed_ = true;
    }
  }
  const bool plan_failed = plan_failed_;
  if ((state_ == State::kPlanning || plan_failed) && state_ != State::kClearing &&
      now - last_valid_plan_ > config_.planner_patience) {
    out.notes.push_back({NavigatorEvent::kPlannerPatienceExceeded, now - last_valid_plan_});
    state_ = State::kClearing;
    trigger_ = Trigger::kPlanning;
    run_planner_ = false;
  }

  switch (state_) {
    case State::kPlanning:
      return brake(std::move(out));
    case State::kControlling: {
      if (controller_.isGoalReached()) {
        finish({GoalStatus::kSucceeded, "goal reached"}, false);
        return finishingStep(std::move(out));
      }
      if (plan_failed || !have_plan_) {
        // Never drive on along an outdated plan: brake until the planner delivers again.
        out.notes.push_back({NavigatorEvent::kBrakingWithoutValidPlan});
        return brake(std::move(out));
      }
      Twist2D wanted;
      if (controller_.computeVelocityCommands(wanted)) {
        if (isFinite(wanted)) {
          out.command = limitAcceleration(last_cmd_, wanted, config_.acc_lim_x, config_.acc_lim_theta,
                                          1.0 / config_.controller_frequency);
          out.kind = CommandKind::kVelocity;
          last_cmd_ = out.command;
          last_valid_control_ = now;
          recovery_index_ = 0;
          return out;
        }
        out.notes.push_back({NavigatorEvent::kNonFiniteCommand});
      }
      out = brake(std::move(out));
      if (now - last_valid_control_ > config_.controller_patience) {
        out.notes.push_back({NavigatorEvent::kControllerPatienceExceeded, now - last_valid_control_});
        state_ = State::kClearing;
        trigger_ = Trigger::kControlling;
      }
      return out;
    }
    case State::kClearing: {
      out = brake(std::move(out));
      if (!isStopped(last_cmd_)) return out;  // recover at standstill
      if (!config_.recovery_behavior_enabled || recovery_index_ >= config_.recovery_behavior_count) {
        out.notes.push_back({NavigatorEvent::kRecoveriesExhausted});
        finish({GoalStatus::kAborted, trigger_ == Trigger::kPlanning
                                          ? "Failed to find a valid plan. Even after executing recovery behaviors."
                                          : "Failed to find a valid control. Even after executing recovery behaviors."},
               false);
        return finishingStep(std::move(out));
      }
      out.recovery = recovery_index_++;
      state_ = State::kRecovering;
      return out;
    }
    default:
      return brake(std::move(out));
  }
}

void Navigator::recoveryDone(double now) {
  if (state_ != State::kRecovering) return;
  controller_.reset();
  startPlanning();
  plan_failed_ = false;
  last_valid_plan_ = now;
  last_valid_control_ = now;
  state_ = State::kPlanning;
}

}  // namespace carolo_navigation
