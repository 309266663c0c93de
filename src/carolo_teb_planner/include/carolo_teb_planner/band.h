// The timed elastic band: poses and time intervals from the robot to the local goal, built from
// the global plan, warm-started from the previous cycle and resized towards dt_ref; its velocity
// profile. The optimisation (band_optimizer.h) moves it, the feasibility check (feasibility.h) judges it.
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "carolo_nav_core/cost_grid.h"
#include "carolo_teb_planner/teb_config.h"

namespace carolo_teb_planner {

struct Pose2D {
  double x = 0, y = 0, theta = 0;
};
struct Velocity {
  double v = 0, omega = 0;
};

// The shortest time interval of the band (a lower bound of the optimisation).
constexpr double kMinDt = 0.01;

// Poses (x, y, theta) and the time intervals between them.
struct TimedElasticBand {
  std::vector<std::array<double, 3>> poses;
  std::vector<double> dts;  // dts[i] between poses[i] and poses[i + 1]
  size_t size() const { return poses.size(); }
  bool empty() const { return poses.empty(); }
  double duration() const;
  double length() const;
};

// Velocities and accelerations along a band (segment i: poses i -> i + 1), signed like the command.
struct BandProfile {
  std::vector<double> v, omega, acc, acc_omega, radius;
};
BandProfile profileOf(const TimedElasticBand& band, const Velocity& start_vel, bool stop_at_goal);

double wrapAngle(double a);

template <typename T>
T wrapAngleT(const T& a) {
  using std::atan2;
  using std::cos;
  using std::sin;
  return atan2(sin(a), cos(a));
}

// Signed translational velocity of the segment p1 -> p2 (negative when driving backwards).
template <typename T>
T segmentVelocity(const T* p1, const T* p2, const T& dt) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T dx = p2[0] - p1[0], dy = p2[1] - p1[1];
  const T dist = sqrt(dx * dx + dy * dy + T(1e-12));
  const T along = dx * cos(p1[2]) + dy * sin(p1[2]);
  return (along < T(0) ? -dist : dist) / dt;
}

double segmentLength(const std::array<double, 3>& a, const std::array<double, 3>& b);

// Where a unicycle at pose ends after driving vel for duration seconds (an exact arc).
Pose2D predictPose(const Pose2D& pose, const Velocity& vel, double duration);

// The index of the plan's pose closest to the robot (0 for an empty plan).
size_t closestPoseIndex(const std::vector<Pose2D>& plan, const Pose2D& robot);
// The plan from the point closest to the robot up to max length along it (and inside the grid).
std::vector<Pose2D> prunePlan(const std::vector<Pose2D>& plan, const Pose2D& robot, double max_length,
                              const carolo_nav_core::CostGridView* grid);
// Poses every `separation` metres along the plan (excluding both ends).
std::vector<Pose2D> viaPoints(const std::vector<Pose2D>& plan, double separation);

// A band from start along the plan to its last pose, poses about 0.8 * max_vel_x * dt_ref apart.
TimedElasticBand initialBand(const Pose2D& start, const std::vector<Pose2D>& plan, const TebConfig& config);
// The warm start: drops the poses the robot has passed (keeping min_samples) and pins both ends to
// start and goal.
void warmStartBand(TimedElasticBand& band, const Pose2D& start, const Pose2D& goal, const TebConfig& config);
// Splits intervals above dt_ref + dt_hysteresis and merges those below dt_ref - dt_hysteresis,
// within min_samples and max_samples.
void resizeBand(TimedElasticBand& band, const TebConfig& config);

}  // namespace carolo_teb_planner
