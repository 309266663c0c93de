#include "carolo_teb_planner/speed_profile.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

namespace carolo_teb_planner {

std::vector<double> arcLengths(const std::vector<Pose2D>& path) {
  std::vector<double> s(path.size(), 0.0);
  for (size_t i = 1; i < path.size(); ++i)
    s[i] = s[i - 1] + std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y);
  return s;
}

namespace {

// Least-squares parabola y = a + b x + c x^2 through the points j in [from, to], in the frame at path[i]
// whose x axis is the chord from path[from] to path[to]; its curvature at x = 0, 2c / (1 + b^2)^1.5.
// For a circle of radius r, y = x^2 / (2 r) + O(x^4): 1 / r. Fitting all points of the window averages
// the cells' quantisation, which three points alone turn into curvature noise as large as a bend's.
double fittedCurvature(const std::vector<Pose2D>& path, size_t i, size_t from, size_t to) {
  const double cx = path[to].x - path[from].x, cy = path[to].y - path[from].y;
  const double chord = std::hypot(cx, cy);
  if (chord < 1e-9 || to - from < 2) return 0.0;
  const double ux = cx / chord, uy = cy / chord;
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (size_t j = from; j <= to; ++j) {
    const double dx = path[j].x - path[i].x, dy = path[j].y - path[i].y;
    const double x = ux * dx + uy * dy, y = -uy * dx + ux * dy;
    const Eigen::Vector3d row(1.0, x, x * x);
    normal += row * row.transpose();
    rhs += row * y;
  }
  const Eigen::Vector3d coef = normal.ldlt().solve(rhs);
  if (!coef.allFinite()) return 0.0;
  return std::abs(2.0 * coef[2]) / std::pow(1.0 + coef[1] * coef[1], 1.5);
}

}  // namespace

std::vector<double> pathCurvature(const std::vector<Pose2D>& path, double window) {
  const size_t n = path.size();
  std::vector<double> kappa(n, 0.0);
  if (n < 3) return kappa;
  const std::vector<double> s = arcLengths(path);
  const double half = 0.5 * window;
  // Poses closer than half a window to an end have a one-sided window, whose fit is noise (a grid plan's
  // first and last cells often hook): they take the value of the nearest pose with a full window.
  size_t first_full = 0, last_full = n - 1;
  while (first_full < n && s[first_full] - s[0] < half) ++first_full;
  while (last_full > 0 && s[n - 1] - s[last_full] < half) --last_full;
  if (first_full > last_full || first_full >= n) {
    // shorter than a window: one fit over the whole path
    std::fill(kappa.begin(), kappa.end(), fittedCurvature(path, n / 2, 0, n - 1));
    return kappa;
  }
  size_t from = 0, to = 0;
  for (size_t i = first_full; i <= last_full; ++i) {
    // the window [s_i - half, s_i + half]; both ends only move forward with i
    while (s[i] - s[from] > half) ++from;
    to = std::max(to, i);
    while (to + 1 < n && s[to + 1] - s[i] <= half) ++to;
    kappa[i] = fittedCurvature(path, i, from, to);
  }
  std::fill(kappa.begin(), kappa.begin() + first_full, kappa[first_full]);
  std::fill(kappa.begin() + last_full + 1, kappa.end(), kappa[last_full]);
  return kappa;
}

std::vector<double> headingCurvature(const std::vector<Pose2D>& path, double min_segment) {
  const size_t n = path.size();
  std::vector<double> kappa(n, 0.0);
  for (size_t i = 0; i + 1 < n; ++i) {
    const double ds = std::max(min_segment, std::hypot(path[i + 1].x - path[i].x, path[i + 1].y - path[i].y));
    const double k = std::abs(wrapAngle(path[i + 1].theta - path[i].theta)) / ds;
    kappa[i] = std::max(kappa[i], k);
    kappa[i + 1] = std::max(kappa[i + 1], k);
  }
  return kappa;
}

std::vector<double> curvatureSpeedProfile(const std::vector<double>& s, const std::vector<double>& kappa,
                                          const SpeedLimits& limits, bool stop_at_end) {
  const size_t n = s.size();
  std::vector<double> v(n, limits.max_vel);
  if (n == 0) return v;
  for (size_t i = 0; i < n; ++i) {
    if (kappa[i] <= 1e-9) continue;
    v[i] = std::min(v[i], limits.max_vel_theta / kappa[i]);
    if (limits.max_lateral_acc > 0.0) v[i] = std::min(v[i], std::sqrt(limits.max_lateral_acc / kappa[i]));
  }
  const double a2 = 2.0 * limits.deceleration;
  if (stop_at_end) {
    const double stop_at = s.back() - limits.stop_margin;
    for (size_t i = 0; i < n; ++i) v[i] = std::min(v[i], std::sqrt(a2 * std::max(0.0, stop_at - s[i])));
  }
  for (size_t i = n - 1; i-- > 0;) v[i] = std::min(v[i], std::sqrt(v[i + 1] * v[i + 1] + a2 * (s[i + 1] - s[i])));
  return v;
}

std::vector<double> speedProfile(const std::vector<Pose2D>& path, const SpeedLimits& limits, bool stop_at_end) {
  return curvatureSpeedProfile(arcLengths(path), pathCurvature(path, limits.curvature_window), limits, stop_at_end);
}

double profileAt(const std::vector<double>& arc, const std::vector<double>& profile, double s) {
  if (profile.empty()) return 0.0;
  if (s <= arc.front()) return profile.front();
  if (s >= arc.back()) return profile.back();
  const size_t j = std::upper_bound(arc.begin(), arc.end(), s) - arc.begin();
  const double span = arc[j] - arc[j - 1];
  const double t = span > 0.0 ? (s - arc[j - 1]) / span : 0.0;
  return profile[j - 1] + t * (profile[j] - profile[j - 1]);
}

double PathSpeedLimit::at(double s) const {
  return empty() ? std::numeric_limits<double>::infinity() : profileAt(arc, v, s);
}

double PathSpeedLimit::minOver(double s0, double s1) const {
  if (empty()) return std::numeric_limits<double>::infinity();
  double lowest = std::min(at(s0), at(s1));
  for (size_t i = 0; i < arc.size(); ++i)
    if (arc[i] > s0 && arc[i] < s1) lowest = std::min(lowest, v[i]);
  return lowest;
}

PathSpeedLimit PathSpeedLimit::lowerOf(const PathSpeedLimit& other) const {
  if (other.empty()) return *this;
  if (empty()) return other;
  PathSpeedLimit lower;
  lower.arc = arc;
  lower.arc.insert(lower.arc.end(), other.arc.begin(), other.arc.end());
  std::sort(lower.arc.begin(), lower.arc.end());
  lower.arc.erase(std::unique(lower.arc.begin(), lower.arc.end()), lower.arc.end());
  for (double a : lower.arc) lower.v.push_back(std::min(at(a), other.at(a)));
  return lower;
}

}  // namespace carolo_teb_planner
