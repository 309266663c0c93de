#ifndef CAROLO_SLAM_POSE2D_H_
#define CAROLO_SLAM_POSE2D_H_

#include <Eigen/Core>

#include <cmath>

namespace carolo_slam {

/** Wraps an angle to [-pi, pi). */
inline double normalizeAngle(double angle) {
  return angle - 2.0 * M_PI * std::floor((angle + M_PI) / (2.0 * M_PI));
}

/** A rigid 2D transform (x, y, theta): maps points of a child frame into its parent frame. */
struct Pose2D {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  Pose2D() = default;
  Pose2D(double x_in, double y_in, double theta_in) : x(x_in), y(y_in), theta(theta_in) {}

  Pose2D operator*(const Pose2D& other) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {x + c * other.x - s * other.y, y + s * other.x + c * other.y, normalizeAngle(theta + other.theta)};
  }
  Eigen::Vector2d operator*(const Eigen::Vector2d& point) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {x + c * point.x() - s * point.y(), y + s * point.x() + c * point.y()};
  }
  Pose2D inverse() const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {-(c * x + s * y), -(-s * x + c * y), normalizeAngle(-theta)};
  }
  Eigen::Vector2d translation() const { return {x, y}; }
};

/** Distance between the origins of two poses. */
inline double translationDistance(const Pose2D& a, const Pose2D& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

/** Absolute heading difference, in [0, pi]. */
inline double angleDistance(const Pose2D& a, const Pose2D& b) {
  return std::abs(normalizeAngle(a.theta - b.theta));
}

}  // namespace carolo_slam

#endif  // CAROLO_SLAM_POSE2D_H_
