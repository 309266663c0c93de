#include "carolo_navigation/move_base.h"

#include <cmath>

#include <carolo_costmap/costmap_2d_ros.h>
#include <geometry_msgs/Twist.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include "carolo_navigation/recovery_behaviors.h"

namespace carolo_navigation {

namespace {

bool validQuaternion(const geometry_msgs::Quaternion& q) {
  const double n = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  if (!std::isfinite(n) || n < 1e-6) return false;
  // Only rotations about z make sense for a ground robot.
  const double tilt = std::abs(2.0 * (q.w * q.x + q.y * q.z)) + std::abs(2.0 * (q.w * q.y - q.z * q.x));
  return tilt / (n * n) < 1e-2;
}

double readPositive(const ros::NodeHandle& nh, const std::string& name, double fallback, bool allow_zero) {
  double v = fallback;
  nh.param(name, v, fallback);
  if (!std::isfinite(v) || v < 0.0 || (!allow_zero && v == 0.0)) {
    ROS_ERROR("%s/%s must be %s (got %f); using %f", nh.getNamespace().c_str(), name.c_str(),
              allow_zero ? ">= 0" : "> 0", v, fallback);
    return fallback;
  }
  return v;
}

}  // namespace

MoveBase::MoveBase(tf2_ros::Buffer& tf)
    : tf_(tf),
      pnh_("~"),
      bgp_loader_("carolo_nav_core", "carolo_nav_core::BaseGlobalPlanner"),
      blp_loader_("carolo_nav_core", "carolo_nav_core::BaseLocalPlanner") {
  std::string global_planner, local_planner;
  pnh_.param<std::string>("base_global_planner", global_planner, "carolo_global_planner/GlobalPlanner");
  pnh_.param<std::string>("base_local_planner", local_planner, "carolo_teb_planner/TebLocalPlannerROS");
  planner_frequency_ = readPositive(pnh_, "planner_frequency", 1.0, true);
  controller_frequency_ = readPositive(pnh_, "controller_frequency", 5.0, false);
  planner_patience_ = readPositive(pnh_, "planner_patience", 5.0, true);
  controller_patience_ = readPositive(pnh_, "controller_patience", 15.0, true);
  pnh_.param("recovery_behavior_enabled", recovery_behavior_enabled_, true);
  // Braking limits: the navigator's own, else the local planner's.
  const std::string lp_ns = blp_loader_.getName(local_planner);
  acc_lim_x_ = readPositive(pnh_, "acc_lim_x", pnh_.param(lp_ns + "/acc_lim_x", 0.5), false);
  acc_lim_theta_ = readPositive(pnh_, "acc_lim_theta", pnh_.param(lp_ns + "/acc_lim_theta", 0.3), false);

  cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 1);
  goal_pub_ = pnh_.advertise<move_base_msgs::MoveBaseActionGoal>("goal", 1);
  simple_goal_sub_ = nh_.subscribe("move_base_simple/goal", 1, &MoveBase::simpleGoalCb, this);

  // Costmap2DROS throws on bad parameters; the node exits with that message.
  global_costmap_ = std::make_unique<carolo_costmap::Costmap2DROS>("global_costmap", tf_);
  local_costmap_ = std::make_unique<carolo_costmap::Costmap2DROS>("local_costmap", tf_);

  planner_ = bgp_loader_.createSharedInstance(global_planner);
  planner_->initialize(bgp_loader_.getName(global_planner), global_costmap_.get());
  controller_ = blp_loader_.createSharedInstance(local_planner);
  controller_->initialize(blp_loader_.getName(local_planner), &tf_, local_costmap_.get());
  ROS_INFO("move_base: global planner %s, local planner %s, planner %.1f Hz, controller %.1f Hz",
           global_planner.c_str(), local_planner.c_str(), planner_frequency_, controller_frequency_);
  loadRecoveryBehaviors(pnh_);

  planner_thread_ = std::thread(&MoveBase::plannerThread, this);
  server_ = std::make_unique<actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction>>(
      nh_, "move_base", [this](const move_base_msgs::MoveBaseGoalConstPtr& g) { executeCb(g); }, false);
  server_->start();
}

MoveBase::~MoveBase() {
  shutdown_ = true;
  {
    std::lock_guard<std::mutex> lock(planner_mutex_);
    run_planner_ = true;
  }
  planner_cv_.notify_all();
  if (server_) server_->shutdown();
  if (planner_thread_.joinable()) planner_thread_.join();
}

void MoveBase::loadRecoveryBehaviors(ros::NodeHandle& pnh) {
  XmlRpc::XmlRpcValue list;
  std::vector<std::pair<std::string, std::string>> entries;
  if (pnh.getParam("recovery_behaviors", list)) {
    if (list.getType() != XmlRpc::XmlRpcValue::TypeArray) {
      ROS_ERROR("%s/recovery_behaviors must be a list of {name, type}; using the defaults", pnh.getNamespace().c_str());
    } else {
      for (int i = 0; i < list.size(); ++i) {
        if (list[i].getType() != XmlRpc::XmlRpcValue::TypeStruct || !list[i].hasMember("name") ||
            !list[i].hasMember("type")) {
          ROS_ERROR("%s/recovery_behaviors[%d] needs a name and a type; skipped", pnh.getNamespace().c_str(), i);
          continue;
        }
        entries.emplace_back(static_cast<std::string>(list[i]["name"]), static_cast<std::string>(list[i]["type"]));
      }
    }
  } else {
    entries = {{"reset_dynamic_layer", "carolo_navigation/ResetLayerRecovery"},
               {"clear_costmaps", "carolo_navigation/ClearCostmapRecovery"}};
  }
  for (const auto& [name, type] : entries) {
    auto behaviour = makeRecovery(type);
    if (!behaviour) {
      ROS_ERROR(
          "%s/recovery_behaviors: unknown type %s for %s (known: carolo_navigation/ClearCostmapRecovery, "
          "carolo_navigation/ResetLayerRecovery); skipped",
          pnh.getNamespace().c_str(), type.c_str(), name.c_str());
      continue;
    }
    behaviour->initialize(name, &tf_, global_costmap_.get(), local_costmap_.get());
    recoveries_.push_back(std::move(behaviour));
    recovery_names_.push_back(name);
  }
}

void MoveBase::simpleGoalCb(const geometry_msgs::PoseStamped::ConstPtr& goal) {
  move_base_msgs::MoveBaseActionGoal action_goal;
  action_goal.header.stamp = ros::Time::now();
  action_goal.goal.target_pose = *goal;
  goal_pub_.publish(action_goal);
}

bool MoveBase::toGlobalFrame(const geometry_msgs::PoseStamped& in, geometry_msgs::PoseStamped& out,
                             std::string& error) {
  const std::string frame = global_costmap_->getGlobalFrameID();
  if (in.header.frame_id.empty()) {
    error = "goal has an empty frame_id";
    return false;
  }
  if (in.header.frame_id == frame) {
    out = in;
    return true;
  }
  try {
    const auto t = tf_.lookupTransform(frame, in.header.frame_id, ros::Time(0), ros::Duration(0.3));
    tf2::doTransform(in, out, t);
    out.header.frame_id = frame;
    return true;
  } catch (const tf2::TransformException& e) {
    error = "cannot transform the goal from " + in.header.frame_id + " into " + frame + ": " + e.what();
    return false;
  }
}

bool MoveBase::acceptGoal(const geometry_msgs::PoseStamped& target, bool replacing, std::string& error) {
  const auto& p = target.pose.position;
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
    error = "goal position is not finite";
    return false;
  }
  if (!validQuaternion(target.pose.orientation)) {
    error = "goal orientation is not a valid rotation about z";
    return false;
  }
  geometry_msgs::PoseStamped global;
  if (!toGlobalFrame(target, global, error)) return false;
  // A goal replacing an active one (PoseFinder sends one every 0.5 s) keeps the patience timers (so a
  // failing planner still ends in recovery and abort) and, while controlling, the current plan and the
  // local planner's warm start until the new plan arrives.
  const bool keep_plan = replacing && state_ == State::kControlling && have_plan_;
  {
    std::lock_guard<std::mutex> lock(planner_mutex_);
    planner_goal_ = global;
    run_planner_ = true;
    new_goal_ = true;
    if (!keep_plan) plan_ready_ = false;
    if (!replacing) {
      plan_failed_ = false;
      last_valid_plan_ = ros::Time::now();
    }
  }
  planner_cv_.notify_all();
  if (!replacing) {
    recovery_index_ = 0;
    last_valid_control_ = ros::Time::now();
  }
  if (keep_plan || (replacing && state_ == State::kClearing)) return true;
  state_ = State::kPlanning;
  have_plan_ = false;
  controller_->reset();
  return true;
}

void MoveBase::stopPlanner() {
  std::lock_guard<std::mutex> lock(planner_mutex_);
  run_planner_ = false;
}

void MoveBase::plannerThread() {
  std::unique_lock<std::mutex> lock(planner_mutex_);
  while (!shutdown_) {
    planner_cv_.wait(lock, [this] { return run_planner_ || shutdown_; });
    if (shutdown_) break;
    new_goal_ = false;
    const geometry_msgs::PoseStamped goal = planner_goal_;
    lock.unlock();
    const ros::WallTime start_time = ros::WallTime::now();
    std::vector<geometry_msgs::PoseStamped> plan;
    geometry_msgs::PoseStamped start;
    bool ok = global_costmap_->getRobotPose(start);
    if (!ok)
      ROS_WARN_THROTTLE(1.0, "move_base: no robot pose from the global costmap; cannot plan");
    else
      ok = planner_->makePlan(start, goal, plan) && !plan.empty();
    const double took = (ros::WallTime::now() - start_time).toSec();
    lock.lock();
    if (new_goal_) continue;  // planned for an outdated goal
    if (ok) {
      latest_plan_ = plan;
      plan_ready_ = true;
      plan_failed_ = false;
      last_valid_plan_ = ros::Time::now();
    } else {
      plan_failed_ = true;
    }
    if (planner_frequency_ <= 0.0) {
      if (ok) run_planner_ = false;  // plan once per goal; retry only while failing
    }
    if (missedRate(took, planner_frequency_))
      ROS_WARN_THROTTLE(5.0, "move_base: planner loop missed its desired rate of %.2f Hz (planning took %.3f s)",
                        planner_frequency_, took);
    const double period = planner_frequency_ > 0.0 ? 1.0 / planner_frequency_ : 0.1;
    const auto wake = std::chrono::steady_clock::now() + std::chrono::duration<double>(std::max(0.0, period - took));
    planner_cv_.wait_until(lock, wake, [this] { return new_goal_ || shutdown_; });
  }
}

void MoveBase::publishCommand(const Twist2D& cmd) {
  geometry_msgs::Twist msg;
  msg.linear.x = cmd.v;
  msg.angular.z = cmd.omega;
  cmd_pub_.publish(msg);
  last_cmd_ = cmd;
}

void MoveBase::publishBrake() {
  publishCommand(brakeStep(last_cmd_, acc_lim_x_, acc_lim_theta_, 1.0 / controller_frequency_));
}

bool MoveBase::executeCycle() {
  const ros::Time now = ros::Time::now();
  move_base_msgs::MoveBaseFeedback feedback;
  if (global_costmap_->getRobotPose(feedback.base_position)) server_->publishFeedback(feedback);

  // Never drive blind (move_base's check, extended to the global costmap the plans come from): with a
  // sensor source older than its expected_update_rate the local planner is not asked, the robot brakes
  // within the acceleration limits, and the goal stays active. The outage does not count towards the
  // patience timers; driving resumes as soon as the data is current again.
  const bool local_current = local_costmap_->isCurrent();
  const bool global_current = global_costmap_->isCurrent();
  if (!local_current || !global_current) {
    ROS_WARN_THROTTLE(
        1.0,
        "move_base: Sensor data is out of date, we're not going to allow commanding of the base for "
        "safety (%s not current); braking",
        !local_current ? (!global_current ? "local_costmap and global_costmap" : "local_costmap") : "global_costmap");
    if (!sensor_outage_) ROS_WARN("move_base: sensor data out of date; braking to a stop, the goal stays active");
    sensor_outage_ = true;
    publishBrake();
    last_valid_control_ = now;
    {
      std::lock_guard<std::mutex> lock(planner_mutex_);
      last_valid_plan_ = now;
    }
    return false;
  }
  if (sensor_outage_) {
    ROS_INFO("move_base: sensor data current again; resuming");
    sensor_outage_ = false;
  }

  bool plan_failed = false;
  {
    std::lock_guard<std::mutex> lock(planner_mutex_);
    if (plan_ready_) {
      plan_ready_ = false;
      if (controller_->setPlan(latest_plan_)) {
        have_plan_ = true;
        if (state_ == State::kPlanning) state_ = State::kControlling;
      } else {
        ROS_ERROR_THROTTLE(1.0, "move_base: the local planner rejected the global plan");
        plan_failed_ = true;
      }
    }
    plan_failed = plan_failed_;
    if ((state_ == State::kPlanning || plan_failed) && (now - last_valid_plan_).toSec() > planner_patience_ &&
        state_ != State::kClearing) {
      ROS_WARN("move_base: no valid plan for %.1f s (planner_patience)", (now - last_valid_plan_).toSec());
      state_ = State::kClearing;
      trigger_ = Trigger::kPlanning;
      run_planner_ = false;
    }
  }

  switch (state_) {
    case State::kPlanning:
      publishBrake();
      return false;
    case State::kControlling: {
      if (controller_->isGoalReached()) {
        publishBrake();  // the caller brakes on to standstill within the limits
        stopPlanner();
        finish_message_ = "goal reached";
        server_->setSucceeded(move_base_msgs::MoveBaseResult(), finish_message_);
        return true;
      }
      if (plan_failed || !have_plan_) {
        // Never drive on along an outdated plan: brake until the planner delivers again.
        ROS_WARN_THROTTLE(1.0, "move_base: global planning failed; braking");
        publishBrake();
        return false;
      }
      geometry_msgs::Twist cmd;
      if (controller_->computeVelocityCommands(cmd)) {
        const Twist2D wanted{cmd.linear.x, cmd.angular.z};
        if (isFinite(wanted)) {
          publishCommand(limitAcceleration(last_cmd_, wanted, acc_lim_x_, acc_lim_theta_, 1.0 / controller_frequency_));
          last_valid_control_ = now;
          recovery_index_ = 0;
          return false;
        }
        ROS_ERROR_THROTTLE(1.0, "move_base: the local planner returned a non-finite command; braking");
      }
      publishBrake();
      if ((now - last_valid_control_).toSec() > controller_patience_) {
        ROS_WARN("move_base: no valid control for %.1f s (controller_patience)", (now - last_valid_control_).toSec());
        state_ = State::kClearing;
        trigger_ = Trigger::kControlling;
      }
      return false;
    }
    case State::kClearing: {
      publishBrake();
      if (!isStopped(last_cmd_)) return false;  // recover at standstill
      if (!recovery_behavior_enabled_ || recovery_index_ >= recoveries_.size()) {
        finish_message_ = trigger_ == Trigger::kPlanning
                              ? "Failed to find a valid plan. Even after executing recovery behaviors."
                              : "Failed to find a valid control. Even after executing recovery behaviors.";
        ROS_ERROR("move_base: %s", finish_message_.c_str());
        stopPlanner();
        server_->setAborted(move_base_msgs::MoveBaseResult(), finish_message_);
        return true;
      }
      ROS_WARN("move_base: running recovery behaviour %s", recovery_names_[recovery_index_].c_str());
      recoveries_[recovery_index_]->runBehavior();
      ++recovery_index_;
      controller_->reset();
      {
        std::lock_guard<std::mutex> lock(planner_mutex_);
        run_planner_ = true;
        plan_failed_ = false;
        last_valid_plan_ = ros::Time::now();
      }
      planner_cv_.notify_all();
      last_valid_control_ = ros::Time::now();
      state_ = State::kPlanning;
      return false;
    }
  }
  return false;
}

void MoveBase::executeCb(const move_base_msgs::MoveBaseGoalConstPtr& goal) {
  std::string error;
  if (!acceptGoal(goal->target_pose, false, error)) {
    ROS_ERROR("move_base: goal rejected: %s", error.c_str());
    server_->setAborted(move_base_msgs::MoveBaseResult(), "goal rejected: " + error);
    return;
  }
  ros::Rate rate(controller_frequency_);
  while (nh_.ok() && !shutdown_) {
    if (server_->isPreemptRequested()) {
      if (server_->isNewGoalAvailable()) {
        const auto next = server_->acceptNewGoal();
        if (!acceptGoal(next->target_pose, true, error)) {
          ROS_ERROR("move_base: goal rejected: %s", error.c_str());
          stopPlanner();
          server_->setAborted(move_base_msgs::MoveBaseResult(), "goal rejected: " + error);
          while (!isStopped(last_cmd_) && nh_.ok()) {
            publishBrake();
            rate.sleep();
          }
          return;
        }
      } else {
        stopPlanner();
        while (!isStopped(last_cmd_) && nh_.ok()) {
          publishBrake();
          rate.sleep();
        }
        publishCommand(Twist2D());
        server_->setPreempted();
        return;
      }
    }
    const ros::WallTime cycle_start = ros::WallTime::now();
    if (executeCycle()) {
      // Finished (succeeded or aborted): make sure the robot ends at standstill.
      while (!isStopped(last_cmd_) && nh_.ok()) {
        publishBrake();
        rate.sleep();
      }
      publishCommand(Twist2D());
      return;
    }
    const double took = (ros::WallTime::now() - cycle_start).toSec();
    if (missedRate(took, controller_frequency_))
      ROS_WARN_THROTTLE(5.0, "move_base: control loop missed its desired rate of %.2f Hz (the cycle took %.3f s)",
                        controller_frequency_, took);
    rate.sleep();
  }
  stopPlanner();
  publishCommand(Twist2D());
  if (server_->isActive()) server_->setAborted(move_base_msgs::MoveBaseResult(), "navigator shutting down");
}

}  // namespace carolo_navigation
