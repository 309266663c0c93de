// Parameters of the TEB-style local planner; names and meaning follow teb_local_planner. The member
// initialisers are the documented defaults an unset parameter takes (README.md); the deployed values
// are in carolo_bringup/config/navigation.yaml (TebLocalPlannerROS).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace carolo_teb_planner {

struct FootprintModel {
  enum class Type { kPoint, kCircular, kPolygon };
  Type type = Type::kPoint;
  double radius = 0.0;                    // circular
  std::vector<Eigen::Vector2d> vertices;  // polygon, robot frame (x forward, y left), convex or not

  // Distance from the footprint placed at (x, y, theta) to the point (px, py); negative inside.
  template <typename T>
  T distanceT(const T& x, const T& y, const T& theta, double px, double py) const;
  double distance(double x, double y, double theta, double px, double py) const {
    return distanceT<double>(x, y, theta, px, py);
  }
  // The radius of the smallest origin-centred circle containing the footprint.
  double boundingRadius() const;
};

struct TebConfig {
  // Trajectory
  double dt_ref = 0.3;
  double dt_hysteresis = 0.1;
  int min_samples = 3;
  int max_samples = 60;
  double max_global_plan_lookahead_dist = 2.0;
  double global_plan_viapoint_sep = 0.5;  // <= 0 disables via-points
  bool global_plan_overwrite_orientation = true;
  double force_reinit_new_goal_dist = 1.0;
  double force_reinit_new_goal_angular = 1.5707963267948966;
  int feasibility_check_no_poses = 5;
  bool free_goal_vel = false;  // true: the band may end with speed even at the final goal

  // Robot
  double max_vel_x = 0.7;
  double max_vel_x_backwards = 0.2;
  double max_vel_theta = 0.3;
  double acc_lim_x = 0.5;
  double acc_lim_theta = 0.3;
  double min_turning_radius = 0.0;  // > 0: car-like
  double wheelbase = 1.0;
  bool cmd_angle_instead_rotvel = false;
  FootprintModel footprint_model;

  // Speed profile along the global plan (speed_profile.h; not in teb_local_planner, whose speed is only
  // bounded by max_vel_x): slow for curvature and to stop by the plan's end (a goal) at acc_lim_x.
  double max_lateral_acc = 0.0;        // m/s^2, v^2 * curvature <= this; 0 = no lateral limit
  double curvature_window = 1.2;       // m of plan each curvature is fitted over
  double control_delay = 0.0;          // s from the robot pose to the command acting; the band starts there
  double speed_profile_horizon = 6.0;  // m of the global plan ahead the profile looks at; 0 = off

  // Goal tolerance
  double xy_goal_tolerance = 0.2;
  double yaw_goal_tolerance = 0.1;

  // Obstacles (from the local costmap)
  double min_obstacle_dist = 0.25;
  double inflation_dist = 0.6;
  int obstacle_cost_threshold = 253;           // cells at or above (and not unknown) are obstacle points
  double feasibility_obstacle_fraction = 0.5;  // a band closer than this * min_obstacle_dist collides

  // Optimisation
  int no_inner_iterations = 5;
  int no_outer_iterations = 4;
  double penalty_epsilon = 0.05;
  double weight_max_vel_x = 2.0;
  double weight_max_vel_theta = 1.0;
  double weight_acc_lim_x = 1.0;
  double weight_acc_lim_theta = 1.0;
  double weight_kinematics_nh = 1000.0;
  double weight_kinematics_forward_drive = 1.0;
  double weight_kinematics_turning_radius = 1.0;
  double weight_optimaltime = 1.0;
  double weight_shortest_path = 0.0;
  double weight_obstacle = 50.0;
  double weight_inflation = 0.1;
  double weight_viapoint = 1.0;
  double weight_adapt_factor = 2.0;

  // Guards against the thesis's failures
  double max_extra_turn = 3.141592653589793;  // band rotation beyond the net heading change => loop
  double feasibility_limit_tolerance = 0.25;  // relative excess of a limit the check tolerates
  bool oscillation_recovery = true;
  double oscillation_filter_duration = 2.0;        // s of command history
  double oscillation_omega_eps = 0.1;              // rad/s below which omega counts as no turn
  int oscillation_sign_changes = 3;                // sign flips within the window => oscillating
  double oscillation_recovery_min_duration = 2.0;  // s the damping stays on

  // Throws carolo_params::ParameterError for the first value outside its range or inconsistent with
  // another (e.g. dt_hysteresis >= dt_ref); the message names `prefix`/<parameter>, the value and the
  // allowed range. prefix is the namespace the values came from ("" for a configuration built in code).
  void check(const std::string& prefix = "") const;
};

}  // namespace carolo_teb_planner

// ---- template implementation ----
#include <cmath>

namespace carolo_teb_planner {

template <typename T>
T FootprintModel::distanceT(const T& x, const T& y, const T& theta, double px, double py) const {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T dx = T(px) - x, dy = T(py) - y;
  // The epsilon keeps the derivative finite when the point sits on the reference point.
  const T centre_dist = sqrt(dx * dx + dy * dy + T(1e-12));
  switch (type) {
    case Type::kPoint:
      return centre_dist;
    case Type::kCircular:
      return centre_dist - T(radius);
    case Type::kPolygon:
      break;
  }
  if (vertices.size() < 3) return centre_dist;
  const T c = cos(theta), s = sin(theta);
  const T lx = c * dx + s * dy, ly = -s * dx + c * dy;  // the point in the robot frame
  T best_sq = T(1e300);
  bool inside = false;
  const size_t n = vertices.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = vertices[j];
    const Eigen::Vector2d& b = vertices[i];
    const double ex = b.x() - a.x(), ey = b.y() - a.y();
    const double len_sq = ex * ex + ey * ey;
    T t = len_sq > 0 ? ((lx - T(a.x())) * ex + (ly - T(a.y())) * ey) / len_sq : T(0);
    if (t < T(0)) t = T(0);
    if (t > T(1)) t = T(1);
    const T qx = lx - (T(a.x()) + t * ex), qy = ly - (T(a.y()) + t * ey);
    const T d_sq = qx * qx + qy * qy;
    if (d_sq < best_sq) best_sq = d_sq;
    // Crossing-number inside test on the scalar parts.
    const bool crosses = (a.y() > ly) != (b.y() > ly);
    if (crosses && (ly - T(a.y())) * ex / ey + T(a.x()) > lx) inside = !inside;
  }
  const T d = sqrt(best_sq + T(1e-12));
  return inside ? -d : d;
}

}  // namespace carolo_teb_planner
