#include "carolo_teb_planner/feasibility.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "carolo_teb_planner/obstacles.h"

namespace carolo_teb_planner {

using carolo_nav_core::CostGridView;

namespace {

bool segmentsCross(const std::array<double, 3>& a, const std::array<double, 3>& b, const std::array<double, 3>& c,
                   const std::array<double, 3>& d) {
  auto orient = [](const std::array<double, 3>& p, const std::array<double, 3>& q, const std::array<double, 3>& r) {
    return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
  };
  const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  return o1 * o2 < 0 && o3 * o4 < 0;
}

}  // namespace

const char* toString(BandIssue issue) {
  switch (issue) {
    case BandIssue::kNone:
      return "feasible";
    case BandIssue::kCollision:
      return "band collides (closer than feasibility_obstacle_fraction * min_obstacle_dist)";
    case BandIssue::kLimits:
      return "band breaks velocity/acceleration/turning limits";
    case BandIssue::kLoop:
      return "band loops (turns on the spot or crosses itself)";
    case BandIssue::kTooShort:
      return "band too short";
  }
  return "unknown";
}

BandIssue checkBand(const TebConfig& c, const TimedElasticBand& band, const Velocity& start_vel, bool stop_at_goal,
                    const CostGridView* grid, std::string* detail) {
  auto fail = [&](BandIssue issue, const std::string& what, size_t i, double value) {
    if (detail) {
      char buf[160];
      std::snprintf(buf, sizeof(buf), "%s at segment %zu: %.3f", what.c_str(), i, value);
      *detail = buf;
    }
    return issue;
  };
  if (band.size() < 2) return BandIssue::kTooShort;
  const size_t k = std::min<size_t>(band.size(), static_cast<size_t>(c.feasibility_check_no_poses) + 1);
  // Loops: the heading, unwrapped along the band, sweeping through more than the net heading change
  // needs (a loop sweeps 2 pi for a net 0), or the band crossing itself. The sweep is the range of the
  // unwrapped heading, not the sum of |turn|: that sum also adds up the optimiser's heading jitter
  // of a few hundredths of a radian per pose, which alone reached pi on ordinary 20-pose bands and
  // rejected drivable bands at random.
  double heading = band.poses.front()[2], lowest = heading, highest = heading;
  for (size_t i = 0; i + 1 < band.size(); ++i) {
    const double turn = wrapAngle(band.poses[i + 1][2] - band.poses[i][2]);
    heading += turn;
    lowest = std::min(lowest, heading);
    highest = std::max(highest, heading);
    if (i + 1 < k && std::abs(turn) > 0.5 * M_PI) return fail(BandIssue::kLoop, "turn on the spot", i, std::abs(turn));
  }
  const double net = std::abs(wrapAngle(band.poses.back()[2] - band.poses.front()[2]));
  const double extra_turn = (highest - lowest) - net;
  if (extra_turn > c.max_extra_turn) return fail(BandIssue::kLoop, "extra rotation", 0, extra_turn);
  // Crossings of segments of at least 2 cm (a standing band jitters in sub-centimetre steps).
  auto counts = [&](size_t i) { return segmentLength(band.poses[i], band.poses[i + 1]) > 0.02; };
  for (size_t i = 0; i + 1 < band.size(); ++i)
    for (size_t j = i + 2; j + 1 < band.size(); ++j)
      if (counts(i) && counts(j) && segmentsCross(band.poses[i], band.poses[i + 1], band.poses[j], band.poses[j + 1]))
        return fail(BandIssue::kLoop, "band crosses itself", i, static_cast<double>(j));
  // Limits over the segments that become the next commands (the optimisation treats them as soft
  // constraints and the command is clamped; a gross excess means the band is not drivable).
  const BandProfile prof = profileOf(band, start_vel, false);
  const double tol = 1.0 + c.feasibility_limit_tolerance;
  const size_t limit_segments = std::min<size_t>(prof.v.size(), 2);
  for (size_t i = 0; i < limit_segments; ++i) {
    if (prof.v[i] > c.max_vel_x * tol || prof.v[i] < -c.max_vel_x_backwards * tol - 0.02)
      return fail(BandIssue::kLimits, "velocity", i, prof.v[i]);
    if (std::abs(prof.omega[i]) > c.max_vel_theta * (1.0 + 2.0 * c.feasibility_limit_tolerance))
      return fail(BandIssue::kLimits, "omega", i, prof.omega[i]);
    if (i > 0 && std::abs(prof.acc[i]) > c.acc_lim_x * (1.0 + 2.0 * c.feasibility_limit_tolerance))
      return fail(BandIssue::kLimits, "acceleration", i, prof.acc[i]);
  }
  // The turning radius is a hard kinematic limit of a car: only 5 % slack, over the checked poses.
  for (size_t i = 0; c.min_turning_radius > 0.0 && i + 1 < k; ++i)
    if (prof.radius[i] < 0.95 * c.min_turning_radius && segmentLength(band.poses[i], band.poses[i + 1]) > 1e-3)
      return fail(BandIssue::kLimits, "turning radius", i, prof.radius[i]);
  (void)stop_at_goal;
  if (grid) {
    const double limit = c.feasibility_obstacle_fraction * c.min_obstacle_dist;
    const Pose2D start{band.poses[0][0], band.poses[0][1], band.poses[0][2]};
    const double start_clearance = clearance(c, *grid, start);
    for (size_t i = 1; i < k; ++i) {
      // Also between poses, every half cell, so a long segment cannot jump over an obstacle.
      const auto& a = band.poses[i - 1];
      const auto& b = band.poses[i];
      const int steps = std::max(1, static_cast<int>(std::ceil(segmentLength(a, b) / (0.5 * grid->resolution))));
      for (int s = 1; s <= steps; ++s) {
        const double t = static_cast<double>(s) / steps;
        const Pose2D p{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]),
                       wrapAngle(a[2] + t * wrapAngle(b[2] - a[2]))};
        const double d = clearance(c, *grid, p);
        // Already too close at the start: only moving closer still counts as a collision.
        if ((d < limit && d < start_clearance - 1e-6) || d < 0.0) return fail(BandIssue::kCollision, "clearance", i, d);
      }
    }
  }
  return BandIssue::kNone;
}

}  // namespace carolo_teb_planner
