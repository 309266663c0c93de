#ifndef CAROLO_SLAM_TEST_SYNTHETIC_CIRCUIT_H_
#define CAROLO_SLAM_TEST_SYNTHETIC_CIRCUIT_H_

// A synthetic Carolo-like circuit for the gtests: a stadium (two straights, two half circles) with three
// markings (solid outer and inner edges, a dashed centre line), a few boxes the lidar sees, and a robot
// driving counter-clockwise on the right (outer) lane. Scans are the markings in a camera-like trapezoid in
// front of the robot plus the box outlines within lidar range, with Gaussian noise, in the robot frame.

#include "carolo_slam/pose2d.h"

#include <Eigen/Core>

#include <cmath>
#include <random>
#include <vector>

namespace carolo_slam {
namespace test {

class SyntheticCircuit {
 public:
  static constexpr double kStraight = 6.0;     // m
  static constexpr double kRadius = 2.0;       // m, of the centre line
  static constexpr double kLaneWidth = 0.4;    // m
  static constexpr double kSampleStep = 0.02;  // m between marking points
  static constexpr double kDash = 0.2;         // m, dash and gap of the centre line

  SyntheticCircuit() {
    addLine(kRadius + kLaneWidth, false);
    addLine(kRadius, true);
    addLine(kRadius - kLaneWidth, false);
    // Boxes outside and inside the track (lidar landmarks).
    addBox({-3.2, 0.5});
    addBox({3.0, 3.3});
    addBox({8.5, -2.0});
    addBox({3.0, 0.0});
    addBox({4.5, -3.5});
  }

  /** Length of one lap of the robot's lane. */
  double lapLength() const { return 2.0 * kStraight + 2.0 * M_PI * laneRadius(); }
  /** The robot's true pose after driving s metres (any s >= 0, laps repeat). */
  Pose2D robotPose(double s) const { return stadium(laneRadius(), s); }

  /** The scan seen at true_pose, in the robot frame: the box points (lidar) and the marking points (camera). */
  void scanByKind(const Pose2D& true_pose, std::mt19937* rng, std::vector<Eigen::Vector2d>* boxes,
                  std::vector<Eigen::Vector2d>* markings, double noise = 0.01) const {
    std::normal_distribution<double> gauss(0.0, noise);
    const Pose2D to_robot = true_pose.inverse();
    for (const auto& m : markings_) {
      const Eigen::Vector2d p = to_robot * m;
      // camera: a trapezoid from 0.3 m to 2.0 m ahead
      if (p.x() < 0.3 || p.x() > 2.0 || std::abs(p.y()) > 0.5 + 0.5 * p.x()) continue;
      markings->emplace_back(p.x() + gauss(*rng), p.y() + gauss(*rng));
    }
    for (const auto& b : box_points_) {
      const Eigen::Vector2d p = to_robot * b;
      if (p.norm() > 4.0) continue;
      boxes->emplace_back(p.x() + gauss(*rng), p.y() + gauss(*rng));
    }
  }

  /** The scan seen at true_pose, in the robot frame, both kinds together (markings first). */
  std::vector<Eigen::Vector2d> scan(const Pose2D& true_pose, std::mt19937* rng, double noise = 0.01) const {
    std::vector<Eigen::Vector2d> boxes, points;
    scanByKind(true_pose, rng, &boxes, &points, noise);
    points.insert(points.end(), boxes.begin(), boxes.end());
    return points;
  }

  /** Distance from a world point to the nearest marking or box point. */
  double distanceToStructure(const Eigen::Vector2d& p) const {
    double best = 1e9;
    for (const auto& m : markings_) best = std::min(best, (m - p).squaredNorm());
    for (const auto& b : box_points_) best = std::min(best, (b - p).squaredNorm());
    return std::sqrt(best);
  }

  const std::vector<Eigen::Vector2d>& markings() const { return markings_; }

 private:
  static double laneRadius() { return kRadius + 0.5 * kLaneWidth; }

  static Pose2D stadium(double radius, double s) {
    const double length = 2.0 * kStraight + 2.0 * M_PI * radius;
    s = std::fmod(s, length);
    const double arc = M_PI * radius;
    if (s < kStraight) return Pose2D(s, -radius, 0.0);
    s -= kStraight;
    if (s < arc) {
      const double phi = -M_PI / 2 + s / radius;
      return Pose2D(kStraight + radius * std::cos(phi), radius * std::sin(phi), normalizeAngle(phi + M_PI / 2));
    }
    s -= arc;
    if (s < kStraight) return Pose2D(kStraight - s, radius, M_PI - 1e-12);
    s -= kStraight;
    const double phi = M_PI / 2 + s / radius;
    return Pose2D(radius * std::cos(phi), radius * std::sin(phi), normalizeAngle(phi + M_PI / 2));
  }

  void addLine(double radius, bool dashed) {
    const double length = 2.0 * kStraight + 2.0 * M_PI * radius;
    for (double s = 0.0; s < length; s += kSampleStep) {
      if (dashed && std::fmod(s, 2.0 * kDash) >= kDash) continue;
      markings_.push_back(stadium(radius, s).translation());
    }
  }

  void addBox(const Eigen::Vector2d& center) {
    const double half = 0.15;
    for (double t = -half; t < half; t += kSampleStep) {
      box_points_.push_back(center + Eigen::Vector2d(t, -half));
      box_points_.push_back(center + Eigen::Vector2d(half, t));
      box_points_.push_back(center + Eigen::Vector2d(-t, half));
      box_points_.push_back(center + Eigen::Vector2d(-half, -t));
    }
  }

  std::vector<Eigen::Vector2d> markings_;
  std::vector<Eigen::Vector2d> box_points_;
};

/** Odometry with a scale error and a heading drift per metre, integrated from the true motion. */
class DriftingOdometry {
 public:
  DriftingOdometry(double scale, double yaw_drift_per_meter) : scale_(scale), yaw_drift_(yaw_drift_per_meter) {}
  Pose2D update(const Pose2D& true_pose) {
    if (!started_) {
      started_ = true;
      last_true_ = true_pose;
      odom_ = true_pose;
      return odom_;
    }
    Pose2D delta = last_true_.inverse() * true_pose;
    const double distance = std::hypot(delta.x, delta.y);
    delta.x *= scale_;
    delta.y *= scale_;
    delta.theta += yaw_drift_ * distance;
    odom_ = odom_ * delta;
    last_true_ = true_pose;
    return odom_;
  }

 private:
  double scale_, yaw_drift_;
  bool started_ = false;
  Pose2D last_true_, odom_;
};

}  // namespace test
}  // namespace carolo_slam

#endif  // CAROLO_SLAM_TEST_SYNTHETIC_CIRCUIT_H_
