// The timed elastic band planner core, tying the band (band.h), its optimisation (band_optimizer.h,
// cost_terms.h) and the feasibility check (feasibility.h) together: warm start or re-initialisation,
// the fallbacks, the velocity command and the oscillation guard. Knows nothing of ROS; obstacles come
// from a CostGridView.
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "carolo_nav_core/cost_grid.h"
#include "carolo_teb_planner/band.h"
#include "carolo_teb_planner/feasibility.h"
#include "carolo_teb_planner/speed_profile.h"
#include "carolo_teb_planner/teb_config.h"

namespace carolo_teb_planner {

struct PlanRequest {
  Pose2D robot;
  Velocity robot_vel;
  std::vector<Pose2D> plan;       // the global plan in the grid's frame (any spacing, from near the robot)
  bool plan_ends_at_goal = true;  // the plan's last pose is the navigation goal (stop there)
  double control_period = 0.2;    // s until the next command, for the acceleration limit on the command
  const carolo_nav_core::CostGridView* grid = nullptr;
};

struct PlanResult {
  bool ok = false;
  Velocity cmd;         // valid when ok; a braking command within acc limits otherwise
  std::string message;  // why it failed / which fallback was used
  int attempts = 0;     // 1: warm start, 2: re-initialised, 3: shrunk horizon
  bool oscillating = false;
};

class TebPlanner {
 public:
  explicit TebPlanner(const TebConfig& config = TebConfig());
  const TebConfig& config() const { return config_; }
  // A new (checked) configuration, from the next plan() on: the band is re-initialised from the plan
  // (its sampling may have changed); the command history and the oscillation guard stay.
  void setConfig(const TebConfig& config);

  PlanResult plan(const PlanRequest& request);
  const TimedElasticBand& band() const { return band_; }
  // The speed limit of the last plan() along the plan ahead of the robot (empty when off).
  const PathSpeedLimit& speedLimit() const { return speed_limit_; }
  // The profile for a request: along the global plan from its pose closest to the robot (distance 0) up to
  // speed_profile_horizon, stopping at its end if that is the goal and free_goal_vel is off; and no faster
  // than the last band's own turns allow (bandSpeedLimit).
  PathSpeedLimit speedLimitFor(const PlanRequest& request) const;
  // The curvature limits and braking along the last band from its pose closest to the robot, with the
  // curvature from the band's headings; none without a band.
  PathSpeedLimit bandSpeedLimit(const Pose2D& robot, const SpeedLimits& limits) const;
  void reset();

  // Building blocks, public for tests (band.h, band_optimizer.h, feasibility.h, obstacles.h with
  // this planner's configuration).
  // The plan from the point closest to the robot up to max length along it (and inside the grid).
  static std::vector<Pose2D> prunePlan(const std::vector<Pose2D>& plan, const Pose2D& robot, double max_length,
                                       const carolo_nav_core::CostGridView* grid);
  // Poses every `separation` metres along the plan (excluding both ends).
  static std::vector<Pose2D> viaPoints(const std::vector<Pose2D>& plan, double separation);
  void initBand(const Pose2D& start, const std::vector<Pose2D>& plan);
  void optimize(const PlanRequest& request, const std::vector<Pose2D>& via_points, bool stop_at_goal);
  // detail (optional) receives which limit/pose failed.
  BandIssue check(const TimedElasticBand& band, const Velocity& start_vel, bool stop_at_goal,
                  const carolo_nav_core::CostGridView* grid, std::string* detail = nullptr) const;
  // Closest obstacle points (cells at/above obstacle_cost_threshold on the obstacle boundary) near
  // the footprint at pose, at most one left and one right of the heading plus every point closer
  // than 1.5 * min_obstacle_dist (capped).
  std::vector<Eigen::Vector2d> nearbyObstacles(const carolo_nav_core::CostGridView& grid, const Pose2D& pose) const;
  double clearance(const carolo_nav_core::CostGridView& grid, const Pose2D& pose) const;
  // Feeds a command into the oscillation detector; true while the damping is on.
  bool updateOscillation(const Velocity& cmd, double now);

 private:
  void updateBand(const Pose2D& start, const std::vector<Pose2D>& plan);
  Velocity command(const PlanRequest& request) const;
  Velocity brake(const PlanRequest& request) const;

  TebConfig config_;
  TimedElasticBand band_;
  Pose2D last_goal_;
  bool have_goal_ = false;
  std::deque<std::pair<double, double>> omega_history_;  // (time, omega)
  double oscillation_until_ = -1.0;
  double clock_ = 0.0;
  Velocity last_cmd_;
  PathSpeedLimit speed_limit_;
};

}  // namespace carolo_teb_planner
