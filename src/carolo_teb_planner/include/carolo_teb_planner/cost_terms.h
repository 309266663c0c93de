// The soft constraints of the band optimisation as ceres cost functors (autodiff), teb's edges:
// velocity, acceleration (inner and at the band's ends), non-holonomic kinematics with forward drive
// and turning radius, time, path length, obstacles and via-points. Residuals are sqrt(weight) times
// the excess over a limit, so the squared cost is teb's weighted penalty.
#pragma once

#include <cmath>

#include <Eigen/Core>

#include "carolo_teb_planner/band.h"
#include "carolo_teb_planner/teb_config.h"

namespace carolo_teb_planner {
namespace cost_terms {

// Excess of x over the interval [lo + eps, hi - eps] (0 inside), teb's penaltyBoundToInterval.
template <typename T>
T boundToInterval(const T& x, double lo, double hi, double eps) {
  if (x < T(lo + eps)) return T(lo + eps) - x;
  if (x > T(hi - eps)) return x - T(hi - eps);
  return T(0);
}

struct VelocityCost {
  const TebConfig& c;
  double max_vel_x;  // c.max_vel_x or the speed profile's lower limit over this segment
  template <typename T>
  bool operator()(const T* p1, const T* p2, const T* dt, T* r) const {
    const T v = segmentVelocity(p1, p2, dt[0]);
    const T omega = wrapAngleT(p2[2] - p1[2]) / dt[0];
    r[0] = T(std::sqrt(c.weight_max_vel_x)) * boundToInterval(v, -c.max_vel_x_backwards, max_vel_x, c.penalty_epsilon);
    r[1] = T(std::sqrt(c.weight_max_vel_theta)) *
           boundToInterval(omega, -c.max_vel_theta, c.max_vel_theta, c.penalty_epsilon);
    return true;
  }
};

struct AccelerationCost {
  const TebConfig& c;
  template <typename T>
  bool operator()(const T* p1, const T* p2, const T* p3, const T* dt1, const T* dt2, T* r) const {
    const T v1 = segmentVelocity(p1, p2, dt1[0]), v2 = segmentVelocity(p2, p3, dt2[0]);
    const T w1 = wrapAngleT(p2[2] - p1[2]) / dt1[0], w2 = wrapAngleT(p3[2] - p2[2]) / dt2[0];
    const T span = T(0.5) * (dt1[0] + dt2[0]);
    r[0] = T(std::sqrt(c.weight_acc_lim_x)) *
           boundToInterval((v2 - v1) / span, -c.acc_lim_x, c.acc_lim_x, c.penalty_epsilon);
    r[1] = T(std::sqrt(c.weight_acc_lim_theta)) *
           boundToInterval((w2 - w1) / span, -c.acc_lim_theta, c.acc_lim_theta, c.penalty_epsilon);
    return true;
  }
};

// Acceleration from a fixed velocity (the robot's, at the start) or to one (zero, at a goal).
struct BoundaryAccelerationCost {
  const TebConfig& c;
  Velocity fixed;
  bool at_start;
  template <typename T>
  bool operator()(const T* p1, const T* p2, const T* dt, T* r) const {
    const T v = segmentVelocity(p1, p2, dt[0]);
    const T w = wrapAngleT(p2[2] - p1[2]) / dt[0];
    const T dv = at_start ? v - T(fixed.v) : T(fixed.v) - v;
    const T dw = at_start ? w - T(fixed.omega) : T(fixed.omega) - w;
    r[0] = T(std::sqrt(c.weight_acc_lim_x)) * boundToInterval(dv / dt[0], -c.acc_lim_x, c.acc_lim_x, c.penalty_epsilon);
    r[1] = T(std::sqrt(c.weight_acc_lim_theta)) *
           boundToInterval(dw / dt[0], -c.acc_lim_theta, c.acc_lim_theta, c.penalty_epsilon);
    return true;
  }
};

struct KinematicsCost {
  const TebConfig& c;
  template <typename T>
  bool operator()(const T* p1, const T* p2, T* r) const {
    using std::cos;
    using std::sin;
    using std::sqrt;
    const T dx = p2[0] - p1[0], dy = p2[1] - p1[1];
    const T c1 = cos(p1[2]), s1 = sin(p1[2]), c2 = cos(p2[2]), s2 = sin(p2[2]);
    // Both poses make the same angle with the chord: the segment is an arc (non-holonomic).
    r[0] = T(std::sqrt(c.weight_kinematics_nh)) * ((c1 + c2) * dy - (s1 + s2) * dx);
    const T along = dx * c1 + dy * s1;
    r[1] = T(std::sqrt(c.weight_kinematics_forward_drive)) * (along < T(0) ? -along : T(0));
    if (c.min_turning_radius > 0.0) {
      const T dist = sqrt(dx * dx + dy * dy + T(1e-12));
      T turn = wrapAngleT(p2[2] - p1[2]);
      if (turn < T(0)) turn = -turn;
      // radius = dist / turn >= min_turning_radius, written without the division.
      const T excess = T(c.min_turning_radius + c.penalty_epsilon) * turn - dist;
      r[2] = T(std::sqrt(c.weight_kinematics_turning_radius)) * (excess > T(0) ? excess : T(0));
    }
    return true;
  }
};

struct TimeCost {
  double sqrt_weight;
  template <typename T>
  bool operator()(const T* dt, T* r) const {
    r[0] = T(sqrt_weight) * dt[0];
    return true;
  }
};

struct ShortestPathCost {
  double sqrt_weight;
  template <typename T>
  bool operator()(const T* p1, const T* p2, T* r) const {
    using std::sqrt;
    const T dx = p2[0] - p1[0], dy = p2[1] - p1[1];
    r[0] = T(sqrt_weight) * sqrt(dx * dx + dy * dy + T(1e-12));
    return true;
  }
};

struct ObstacleCost {
  const TebConfig& c;
  Eigen::Vector2d point;
  double sqrt_weight_obstacle;
  template <typename T>
  bool operator()(const T* p, T* r) const {
    const T d = c.footprint_model.distanceT(p[0], p[1], p[2], point.x(), point.y());
    const T near = T(c.min_obstacle_dist + c.penalty_epsilon) - d;
    r[0] = T(sqrt_weight_obstacle) * (near > T(0) ? near : T(0));
    const T infl = T(c.inflation_dist) - d;
    r[1] = T(std::sqrt(c.weight_inflation)) * (infl > T(0) && c.inflation_dist > c.min_obstacle_dist ? infl : T(0));
    return true;
  }
};

struct ViaPointCost {
  double sqrt_weight;
  Pose2D via;
  template <typename T>
  bool operator()(const T* p, T* r) const {
    r[0] = T(sqrt_weight) * (p[0] - T(via.x));
    r[1] = T(sqrt_weight) * (p[1] - T(via.y));
    return true;
  }
};

}  // namespace cost_terms
}  // namespace carolo_teb_planner
