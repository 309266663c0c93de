// The speed the robot may drive along a path: at most the drive's limit, slow enough for the path's
// curvature (a lateral acceleration and a turn rate limit) and able to brake to each of those limits, and
// to a standstill at the end of the known path (the last point the sensors saw), within a deceleration.
// The band's velocity bound and the command follow it, so the robot slows before a bend instead of in it.
#pragma once

#include <vector>

#include "carolo_teb_planner/band.h"

namespace carolo_teb_planner {

struct SpeedLimits {
  double max_vel = 0.7;           // m/s, the drive's (or the configuration's) top speed
  double max_vel_theta = 0.3;     // rad/s: v <= max_vel_theta / curvature
  double max_lateral_acc = 0.0;   // m/s^2: v <= sqrt(max_lateral_acc / curvature); 0 = no limit
  double deceleration = 0.5;      // m/s^2 the profile plans to brake with
  double stop_margin = 0.0;       // m short of the path's end where a stop must be complete
  double curvature_window = 1.2;  // m of path a curvature is fitted over (the grid plan's cells are noise)
};

// Distance along the path from its first pose, per pose (0 first).
std::vector<double> arcLengths(const std::vector<Pose2D>& path);

// Unsigned curvature at each pose: of the least-squares parabola through the poses within half a window
// behind and ahead along the path; poses within half a window of an end take the nearest full window's
// value (a path shorter than the window gets one fit over all of it).
std::vector<double> pathCurvature(const std::vector<Pose2D>& path, double window);

// Unsigned curvature at each pose from the poses' own headings: the larger turn per metre of its two
// segments (for a trajectory such as the band, whose headings are what the robot will drive; segments
// shorter than min_segment count as that long).
std::vector<double> headingCurvature(const std::vector<Pose2D>& path, double min_segment = 0.05);

// The speed limit at arc lengths s with curvatures kappa: the curvature limits, then braking at
// `deceleration` from each later limit (v_i^2 <= v_j^2 + 2 a (s_j - s_i)); with stop_at_end, also to 0 at
// s_end - stop_margin.
std::vector<double> curvatureSpeedProfile(const std::vector<double>& s, const std::vector<double>& kappa,
                                          const SpeedLimits& limits, bool stop_at_end);

// curvatureSpeedProfile along a path with pathCurvature's curvature.
std::vector<double> speedProfile(const std::vector<Pose2D>& path, const SpeedLimits& limits, bool stop_at_end);

// The profile's value at arc length s (linear between poses; beyond the ends, the end values).
double profileAt(const std::vector<double>& arc, const std::vector<double>& profile, double s);

// A speed limit over the distance driven from the robot: a profile along the plan ahead, or none.
struct PathSpeedLimit {
  std::vector<double> arc, v;
  bool empty() const { return v.empty(); }
  // The limit at distance s ahead; +inf without a profile.
  double at(double s) const;
  // The lowest limit over [s0, s1].
  double minOver(double s0, double s1) const;
  // The pointwise lower of this limit and other, sampled at both's arc lengths.
  PathSpeedLimit lowerOf(const PathSpeedLimit& other) const;
};

}  // namespace carolo_teb_planner
