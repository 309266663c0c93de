// ROS-free helpers of the navigator: braking within acceleration limits and loop-rate bookkeeping.
#pragma once

#include <algorithm>
#include <cmath>

namespace carolo_navigation {

struct Twist2D {
  double v = 0.0;
  double omega = 0.0;
};

inline bool isFinite(const Twist2D& t) {
  return std::isfinite(t.v) && std::isfinite(t.omega);
}

// One control step of braking from `last` towards standstill, changing each component by at most
// acc * dt; never overshoots zero (no reversal).
inline Twist2D brakeStep(const Twist2D& last, double acc_lim_x, double acc_lim_theta, double dt) {
  // The 1e-9 slack absorbs rounding, so a speed of n steps takes exactly n steps to stop.
  auto towards_zero = [](double x, double step) {
    if (std::abs(x) <= step + 1e-9) return 0.0;
    return x > 0 ? x - step : x + step;
  };
  Twist2D out;
  out.v = towards_zero(isFinite(last) ? last.v : 0.0, acc_lim_x * dt);
  out.omega = towards_zero(isFinite(last) ? last.omega : 0.0, acc_lim_theta * dt);
  return out;
}

// Limits a new command to reachable values from the last one (acceleration limits).
inline Twist2D limitAcceleration(const Twist2D& last, const Twist2D& wanted, double acc_lim_x, double acc_lim_theta,
                                 double dt) {
  Twist2D out;
  out.v = std::clamp(wanted.v, last.v - acc_lim_x * dt, last.v + acc_lim_x * dt);
  out.omega = std::clamp(wanted.omega, last.omega - acc_lim_theta * dt, last.omega + acc_lim_theta * dt);
  return out;
}

inline bool isStopped(const Twist2D& t, double eps = 1e-3) {
  return std::abs(t.v) < eps && std::abs(t.omega) < eps;
}

// True when a loop iteration took longer than its period (plus a small slack for timer jitter).
inline bool missedRate(double cycle_seconds, double frequency, double slack = 0.05) {
  return frequency > 0.0 && cycle_seconds > (1.0 + slack) / frequency;
}

}  // namespace carolo_navigation
