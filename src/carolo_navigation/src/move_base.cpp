#include "carolo_navigation/move_base.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <carolo_costmap/costmap_2d_ros.h>
#include <carolo_params/params.h>
#include <geometry_msgs/Twist.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include "carolo_navigation/recovery_behaviors.h"

namespace carolo_navigation {

namespace {

// Parameter ranges (README, "Parameters").
constexpr double kMaxFrequency = 100.0;  // Hz
constexpr double kMinControllerFrequency = 1.0;
constexpr double kMaxPatience = 600.0;  // s
constexpr double kMinAccLim = 0.01;     // braking must end in finite time
constexpr double kMaxAccLim = 100.0;
// The planner thread re-checks at least this often (wall s): the plan schedule runs on ROS time,
// which may run slower or faster than the wall clock in simulation.
constexpr double kMaxPlannerWait = 0.5;

bool validQuaternion(const geometry_msgs::Quaternion& q) {
  const double n = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  if (!std::isfinite(n) || n < 1e-6) return false;
  // Only rotations about z make sense for a ground robot.
  const double tilt = std::abs(2.0 * (q.w * q.x + q.y * q.z)) + std::abs(2.0 * (q.w * q.y - q.z * q.x));
  return tilt / (n * n) < 1e-2;
}

// pluginlib's name of a plugin (the part after the package), the namespace of its parameters.
std::string pluginName(const std::string& lookup_name) {
  const auto slash = lookup_name.rfind('/');
  return slash == std::string::npos ? lookup_name : lookup_name.substr(slash + 1);
}

std::vector<std::pair<std::string, std::string>> readRecoveryBehaviors(const ros::NodeHandle& pnh) {
  const std::string full_name = pnh.resolveName("recovery_behaviors");
  XmlRpc::XmlRpcValue list;
  if (!pnh.getParam("recovery_behaviors", list))
    return {{"reset_dynamic_layer", "carolo_navigation/ResetLayerRecovery"},
            {"clear_costmaps", "carolo_navigation/ClearCostmapRecovery"}};
  if (list.getType() != XmlRpc::XmlRpcValue::TypeArray)
    throw carolo_params::ParameterError("parameter '" + full_name + "' must be a list of {name, type}");
  std::vector<std::pair<std::string, std::string>> entries;
  for (int i = 0; i < list.size(); ++i) {
    const std::string entry_name = full_name + "[" + std::to_string(i) + "]";
    auto& entry = list[i];
    if (entry.getType() != XmlRpc::XmlRpcValue::TypeStruct || !entry.hasMember("name") || !entry.hasMember("type") ||
        entry["name"].getType() != XmlRpc::XmlRpcValue::TypeString ||
        entry["type"].getType() != XmlRpc::XmlRpcValue::TypeString)
      throw carolo_params::ParameterError("parameter '" + entry_name + "' needs a string name and a string type");
    const std::string name = entry["name"], type = entry["type"];
    if (!makeRecovery(type))
      throw carolo_params::ParameterError("parameter '" + entry_name + "' has the unknown type '" + type +
                                          "' (known: " + knownRecoveryTypes() + ")");
    entries.emplace_back(name, type);
  }
  return entries;
}

}  // namespace

NavigatorParameters readNavigatorParameters(const ros::NodeHandle& pnh) {
  using carolo_params::read;
  using carolo_params::readInRange;
  NavigatorParameters p;
  p.global_planner = read<std::string>(pnh, "base_global_planner", "carolo_global_planner/GlobalPlanner");
  p.local_planner = read<std::string>(pnh, "base_local_planner", "carolo_teb_planner/TebLocalPlannerROS");
  NavigatorConfig& c = p.config;
  c.planner_frequency = readInRange(pnh, "planner_frequency", 1.0, 0.0, kMaxFrequency);
  c.controller_frequency = readInRange(pnh, "controller_frequency", 5.0, kMinControllerFrequency, kMaxFrequency);
  c.planner_patience = readInRange(pnh, "planner_patience", 5.0, 0.0, kMaxPatience);
  c.controller_patience = readInRange(pnh, "controller_patience", 15.0, 0.0, kMaxPatience);
  c.recovery_behavior_enabled = read(pnh, "recovery_behavior_enabled", true);
  // Braking limits: the navigator's own, else the local planner's (so braking matches what it plans with).
  const std::string lp_ns = pluginName(p.local_planner);
  const double planner_acc_x = readInRange(pnh, lp_ns + "/acc_lim_x", 0.5, kMinAccLim, kMaxAccLim);
  const double planner_acc_theta = readInRange(pnh, lp_ns + "/acc_lim_theta", 0.3, kMinAccLim, kMaxAccLim);
  c.acc_lim_x = readInRange(pnh, "acc_lim_x", planner_acc_x, kMinAccLim, kMaxAccLim);
  c.acc_lim_theta = readInRange(pnh, "acc_lim_theta", planner_acc_theta, kMinAccLim, kMaxAccLim);
  p.recovery_behaviors = readRecoveryBehaviors(pnh);
  return p;
}

bool MoveBase::ControllerAdapter::setPlan() {
  return owner_.controller_->setPlan(owner_.latest_plan_);
}

bool MoveBase::ControllerAdapter::isGoalReached() {
  return owner_.controller_->isGoalReached();
}

bool MoveBase::ControllerAdapter::computeVelocityCommands(Twist2D& cmd) {
  geometry_msgs::Twist twist;
  if (!owner_.controller_->computeVelocityCommands(twist)) return false;
  cmd = {twist.linear.x, twist.angular.z};
  return true;
}

void MoveBase::ControllerAdapter::reset() {
  owner_.controller_->reset();
}

MoveBase::MoveBase(tf2_ros::Buffer& tf)
    : tf_(tf),
      pnh_("~"),
      bgp_loader_("carolo_nav_core", "carolo_nav_core::BaseGlobalPlanner"),
      blp_loader_("carolo_nav_core", "carolo_nav_core::BaseLocalPlanner") {
  // All of the navigator's own parameters first: a bad one stops the node before anything starts.
  NavigatorParameters params = readNavigatorParameters(pnh_);

  cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 1);
  goal_pub_ = pnh_.advertise<move_base_msgs::MoveBaseActionGoal>("goal", 1);
  simple_goal_sub_ = nh_.subscribe("move_base_simple/goal", 1, &MoveBase::simpleGoalCb, this);

  // Costmap2DROS throws on bad parameters; the node exits with that message.
  global_costmap_ = std::make_unique<carolo_costmap::Costmap2DROS>("global_costmap", tf_);
  local_costmap_ = std::make_unique<carolo_costmap::Costmap2DROS>("local_costmap", tf_);

  planner_ = bgp_loader_.createSharedInstance(params.global_planner);
  planner_->initialize(bgp_loader_.getName(params.global_planner), global_costmap_.get());
  controller_ = blp_loader_.createSharedInstance(params.local_planner);
  controller_->initialize(blp_loader_.getName(params.local_planner), &tf_, local_costmap_.get());
  loadRecoveryBehaviors(params.recovery_behaviors);
  params.config.recovery_behavior_count = recoveries_.size();
  navigator_ = std::make_unique<Navigator>(params.config, controller_adapter_);
  ROS_INFO("move_base: global planner %s, local planner %s, planner %.1f Hz, controller %.1f Hz",
           params.global_planner.c_str(), params.local_planner.c_str(), params.config.planner_frequency,
           params.config.controller_frequency);

  planner_thread_ = std::thread(&MoveBase::plannerThread, this);
  server_ = std::make_unique<actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction>>(
      nh_, "move_base", [this](const move_base_msgs::MoveBaseGoalConstPtr& g) { executeCb(g); }, false);
  server_->start();
}

MoveBase::~MoveBase() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    shutdown_ = true;
  }
  planner_cv_.notify_all();
  if (server_) server_->shutdown();
  if (planner_thread_.joinable()) planner_thread_.join();
}

void MoveBase::loadRecoveryBehaviors(const std::vector<std::pair<std::string, std::string>>& entries) {
  for (const auto& [name, type] : entries) {
    auto behaviour = makeRecovery(type);  // known: readNavigatorParameters checked the types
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
  {
    std::lock_guard<std::mutex> lock(mutex_);
    planner_goal_ = global;
    navigator_->newGoal(ros::Time::now().toSec(), replacing);
  }
  planner_cv_.notify_all();
  return true;
}

void MoveBase::plannerThread() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!shutdown_) {
    const auto request = navigator_->takePlanRequest(ros::Time::now().toSec());
    if (!request) {
      const double wait = std::min(navigator_->secondsUntilPlanDue(ros::Time::now().toSec()), kMaxPlannerWait);
      planner_cv_.wait_for(lock, std::chrono::duration<double>(wait));
      continue;
    }
    const geometry_msgs::PoseStamped goal = planner_goal_;
    const double planner_frequency = navigator_->config().planner_frequency;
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
    if (missedRate(took, planner_frequency))
      ROS_WARN_THROTTLE(5.0, "move_base: planner loop missed its desired rate of %.2f Hz (planning took %.3f s)",
                        planner_frequency, took);
    lock.lock();
    if (navigator_->onPlanResult(ros::Time::now().toSec(), *request, ok) && ok) latest_plan_ = std::move(plan);
  }
}

void MoveBase::publishCommand(const Twist2D& cmd) {
  geometry_msgs::Twist msg;
  msg.linear.x = cmd.v;
  msg.angular.z = cmd.omega;
  cmd_pub_.publish(msg);
}

void MoveBase::logNotes(const std::vector<NavigatorNote>& notes, bool local_current, bool global_current) {
  for (const auto& note : notes) {
    switch (note.event) {
      case NavigatorEvent::kSensorOutageStarted:
        ROS_WARN("move_base: sensor data out of date; braking to a stop, the goal stays active");
        break;
      case NavigatorEvent::kSensorOutageEnded:
        ROS_INFO("move_base: sensor data current again; resuming");
        break;
      case NavigatorEvent::kPlanRejected:
        ROS_ERROR_THROTTLE(1.0, "move_base: the local planner rejected the global plan");
        break;
      case NavigatorEvent::kPlannerPatienceExceeded:
        ROS_WARN("move_base: no valid plan for %.1f s (planner_patience)", note.seconds);
        break;
      case NavigatorEvent::kBrakingWithoutValidPlan:
        ROS_WARN_THROTTLE(1.0, "move_base: global planning failed; braking");
        break;
      case NavigatorEvent::kNonFiniteCommand:
        ROS_ERROR_THROTTLE(1.0, "move_base: the local planner returned a non-finite command; braking");
        break;
      case NavigatorEvent::kControllerPatienceExceeded:
        ROS_WARN("move_base: no valid control for %.1f s (controller_patience)", note.seconds);
        break;
      case NavigatorEvent::kRecoveriesExhausted:
        break;  // the abort's message is logged with the result
    }
  }
  if (!local_current || !global_current)
    ROS_WARN_THROTTLE(
        1.0,
        "move_base: Sensor data is out of date, we're not going to allow commanding of the base for "
        "safety (%s not current); braking",
        !local_current ? (!global_current ? "local_costmap and global_costmap" : "local_costmap") : "global_costmap");
}

bool MoveBase::runCycle() {
  bool finishing;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    finishing = navigator_->finishing();
  }
  // While finishing the goal's result is out (or the robot brakes for a preemption): no feedback, no
  // sensor check; the navigator only brakes.
  bool local_current = true, global_current = true;
  if (!finishing) {
    move_base_msgs::MoveBaseFeedback feedback;
    if (global_costmap_->getRobotPose(feedback.base_position)) server_->publishFeedback(feedback);
    local_current = local_costmap_->isCurrent();
    global_current = global_costmap_->isCurrent();
  }
  CycleOutput out;
  {
    // The controller plugin runs under the lock: the planner thread only waits for it to store a plan.
    std::lock_guard<std::mutex> lock(mutex_);
    out = navigator_->cycle(ros::Time::now().toSec(), local_current && global_current);
  }
  publishCommand(out.command);
  logNotes(out.notes, local_current, global_current);
  if (out.recovery) {
    ROS_WARN("move_base: running recovery behaviour %s", recovery_names_[*out.recovery].c_str());
    recoveries_[*out.recovery]->runBehavior();
    std::lock_guard<std::mutex> lock(mutex_);
    navigator_->recoveryDone(ros::Time::now().toSec());
  }
  planner_cv_.notify_all();
  if (out.result) {
    switch (out.result->status) {
      case GoalStatus::kSucceeded:
        server_->setSucceeded(move_base_msgs::MoveBaseResult(), out.result->message);
        break;
      case GoalStatus::kAborted:
        ROS_ERROR("move_base: %s", out.result->message.c_str());
        server_->setAborted(move_base_msgs::MoveBaseResult(), out.result->message);
        break;
      case GoalStatus::kPreempted:
        server_->setPreempted();
        break;
    }
  }
  return out.done;
}

void MoveBase::executeCb(const move_base_msgs::MoveBaseGoalConstPtr& goal) {
  std::string error;
  if (!acceptGoal(goal->target_pose, false, error)) {
    ROS_ERROR("move_base: goal rejected: %s", error.c_str());
    server_->setAborted(move_base_msgs::MoveBaseResult(), "goal rejected: " + error);
    return;
  }
  double controller_frequency;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    controller_frequency = navigator_->config().controller_frequency;
  }
  ros::Rate rate(controller_frequency);
  while (nh_.ok() && !shutdown_) {
    bool finishing;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      finishing = navigator_->finishing();
    }
    // A goal that is over (braking to standstill) takes no preemption: a new goal waits for the next call.
    if (!finishing && server_->isPreemptRequested()) {
      if (server_->isNewGoalAvailable()) {
        const auto next = server_->acceptNewGoal();
        if (!acceptGoal(next->target_pose, true, error)) {
          std::lock_guard<std::mutex> lock(mutex_);
          navigator_->abort("goal rejected: " + error);
        }
      } else {
        std::lock_guard<std::mutex> lock(mutex_);
        navigator_->cancel();
      }
    }
    const ros::WallTime cycle_start = ros::WallTime::now();
    if (runCycle()) return;
    const double took = (ros::WallTime::now() - cycle_start).toSec();
    if (missedRate(took, controller_frequency))
      ROS_WARN_THROTTLE(5.0, "move_base: control loop missed its desired rate of %.2f Hz (the cycle took %.3f s)",
                        controller_frequency, took);
    rate.sleep();
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    navigator_->halt();
  }
  planner_cv_.notify_all();
  publishCommand(Twist2D());
  if (server_->isActive()) server_->setAborted(move_base_msgs::MoveBaseResult(), "navigator shutting down");
}

}  // namespace carolo_navigation
