#include "carolo_teb_planner/band.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace carolo_teb_planner {

using carolo_nav_core::CostGridView;

double wrapAngle(double a) {
  return std::atan2(std::sin(a), std::cos(a));
}

double segmentLength(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::hypot(b[0] - a[0], b[1] - a[1]);
}

double TimedElasticBand::duration() const {
  double t = 0;
  for (double dt : dts) t += dt;
  return t;
}

double TimedElasticBand::length() const {
  double l = 0;
  for (size_t i = 1; i < poses.size(); ++i) l += segmentLength(poses[i - 1], poses[i]);
  return l;
}

BandProfile profileOf(const TimedElasticBand& band, const Velocity& start_vel, bool stop_at_goal) {
  BandProfile p;
  for (size_t i = 0; i + 1 < band.size(); ++i) {
    const double dt = band.dts[i];
    p.v.push_back(segmentVelocity(band.poses[i].data(), band.poses[i + 1].data(), dt));
    const double turn = wrapAngle(band.poses[i + 1][2] - band.poses[i][2]);
    p.omega.push_back(turn / dt);
    p.radius.push_back(std::abs(turn) > 1e-9 ? segmentLength(band.poses[i], band.poses[i + 1]) / std::abs(turn)
                                             : std::numeric_limits<double>::infinity());
  }
  for (size_t i = 0; i < p.v.size(); ++i) {
    const double prev_v = i == 0 ? start_vel.v : p.v[i - 1];
    const double prev_w = i == 0 ? start_vel.omega : p.omega[i - 1];
    const double span = i == 0 ? band.dts[0] : 0.5 * (band.dts[i - 1] + band.dts[i]);
    p.acc.push_back((p.v[i] - prev_v) / span);
    p.acc_omega.push_back((p.omega[i] - prev_w) / span);
  }
  if (stop_at_goal && !p.v.empty()) {
    p.acc.push_back(-p.v.back() / band.dts.back());
    p.acc_omega.push_back(-p.omega.back() / band.dts.back());
  }
  return p;
}

Pose2D predictPose(const Pose2D& pose, const Velocity& vel, double duration) {
  const double turn = vel.omega * duration;
  Pose2D next = pose;
  if (std::abs(turn) > 1e-9) {
    const double radius = vel.v / vel.omega;
    next.x += radius * (std::sin(pose.theta + turn) - std::sin(pose.theta));
    next.y -= radius * (std::cos(pose.theta + turn) - std::cos(pose.theta));
  } else {
    next.x += vel.v * duration * std::cos(pose.theta);
    next.y += vel.v * duration * std::sin(pose.theta);
  }
  next.theta = wrapAngle(pose.theta + turn);
  return next;
}

size_t closestPoseIndex(const std::vector<Pose2D>& plan, const Pose2D& robot) {
  size_t closest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < plan.size(); ++i) {
    const double d = std::hypot(plan[i].x - robot.x, plan[i].y - robot.y);
    if (d < best) {
      best = d;
      closest = i;
    }
  }
  return closest;
}

std::vector<Pose2D> prunePlan(const std::vector<Pose2D>& plan, const Pose2D& robot, double max_length,
                              const CostGridView* grid) {
  std::vector<Pose2D> out;
  if (plan.empty()) return out;
  const size_t closest = closestPoseIndex(plan, robot);
  double length = 0.0;
  for (size_t i = closest; i < plan.size(); ++i) {
    if (i > closest) length += std::hypot(plan[i].x - plan[i - 1].x, plan[i].y - plan[i - 1].y);
    if (length > max_length) break;
    int mx, my;
    if (grid && !grid->worldToMap(plan[i].x, plan[i].y, mx, my)) break;
    out.push_back(plan[i]);
  }
  return out;
}

std::vector<Pose2D> viaPoints(const std::vector<Pose2D>& plan, double separation) {
  std::vector<Pose2D> out;
  if (separation <= 0.0 || plan.size() < 3) return out;
  double since = 0.0;
  for (size_t i = 1; i + 1 < plan.size(); ++i) {
    since += std::hypot(plan[i].x - plan[i - 1].x, plan[i].y - plan[i - 1].y);
    if (since >= separation) {
      out.push_back(plan[i]);
      since = 0.0;
    }
  }
  return out;
}

TimedElasticBand initialBand(const Pose2D& start, const std::vector<Pose2D>& plan, const TebConfig& config) {
  TimedElasticBand band;
  band.poses.push_back({start.x, start.y, start.theta});
  const double spacing = std::max(0.05, 0.8 * config.max_vel_x * config.dt_ref);
  const Pose2D goal = plan.empty() ? start : plan.back();
  for (size_t i = 0; i + 1 < plan.size(); ++i) {
    const auto& last = band.poses.back();
    const double from_last = std::hypot(plan[i].x - last[0], plan[i].y - last[1]);
    const double to_goal = std::hypot(goal.x - plan[i].x, goal.y - plan[i].y);
    if (from_last >= spacing && to_goal >= 0.5 * spacing) band.poses.push_back({plan[i].x, plan[i].y, 0.0});
  }
  band.poses.push_back({goal.x, goal.y, goal.theta});
  if (band.poses.size() == 2) {
    const auto a = band.poses[0], b = band.poses[1];
    band.poses.insert(band.poses.begin() + 1, {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.0});
  }
  // Intermediate headings along the chords; the driving direction follows from the start heading.
  for (size_t i = 1; i + 1 < band.poses.size(); ++i) {
    const auto& next = band.poses[i + 1];
    const auto& prev = band.poses[i - 1];
    band.poses[i][2] = std::atan2(next[1] - prev[1], next[0] - prev[0]);
  }
  for (size_t i = 0; i + 1 < band.poses.size(); ++i) {
    const double dist = segmentLength(band.poses[i], band.poses[i + 1]);
    const double turn = std::abs(wrapAngle(band.poses[i + 1][2] - band.poses[i][2]));
    band.dts.push_back(std::max({dist / (0.9 * config.max_vel_x), turn / (0.9 * config.max_vel_theta), 0.05}));
  }
  return band;
}

void warmStartBand(TimedElasticBand& band, const Pose2D& start, const Pose2D& goal, const TebConfig& config) {
  // Drop the poses the robot has passed: the closest of the first few becomes the new start.
  size_t closest = 0;
  double best = std::numeric_limits<double>::infinity();
  const size_t look = std::min<size_t>(band.size() - 1, 10);
  for (size_t i = 0; i < look; ++i) {
    const double d = std::hypot(band.poses[i][0] - start.x, band.poses[i][1] - start.y);
    if (d < best) {
      best = d;
      closest = i;
    }
  }
  const size_t removable =
      band.size() > static_cast<size_t>(config.min_samples) ? band.size() - static_cast<size_t>(config.min_samples) : 0;
  closest = std::min(closest, removable);
  if (closest > 0) {
    band.poses.erase(band.poses.begin(), band.poses.begin() + closest);
    band.dts.erase(band.dts.begin(), band.dts.begin() + closest);
  }
  band.poses.front() = {start.x, start.y, start.theta};
  band.poses.back() = {goal.x, goal.y, goal.theta};
}

void resizeBand(TimedElasticBand& band, const TebConfig& config) {
  const double hi = config.dt_ref + config.dt_hysteresis, lo = config.dt_ref - config.dt_hysteresis;
  for (int pass = 0; pass < 100; ++pass) {
    bool changed = false;
    for (size_t i = 0; i < band.dts.size(); ++i) {
      if (band.dts[i] > hi && band.size() < static_cast<size_t>(config.max_samples)) {
        const auto& a = band.poses[i];
        const auto& b = band.poses[i + 1];
        const std::array<double, 3> mid{0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]),
                                        wrapAngle(a[2] + 0.5 * wrapAngle(b[2] - a[2]))};
        const double half = 0.5 * band.dts[i];
        band.poses.insert(band.poses.begin() + i + 1, mid);
        band.dts[i] = half;
        band.dts.insert(band.dts.begin() + i + 1, half);
        changed = true;
      } else if (band.dts[i] < lo && band.size() > static_cast<size_t>(config.min_samples)) {
        if (i + 1 < band.dts.size()) {  // merge with the next interval, dropping pose i + 1
          band.dts[i + 1] += band.dts[i];
          band.dts.erase(band.dts.begin() + i);
          band.poses.erase(band.poses.begin() + i + 1);
          changed = true;
        } else if (i > 0) {  // the last interval: drop pose i, keep the goal
          band.dts[i - 1] += band.dts[i];
          band.dts.erase(band.dts.begin() + i);
          band.poses.erase(band.poses.begin() + i);
          changed = true;
        }
      }
    }
    if (!changed) break;
  }
}

}  // namespace carolo_teb_planner
