#include "carolo_teb_planner/obstacles.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace carolo_teb_planner {

using carolo_nav_core::CostGridView;

std::vector<Eigen::Vector2d> nearbyObstacles(const TebConfig& config, const CostGridView& grid, const Pose2D& pose) {
  std::vector<Eigen::Vector2d> out;
  const double reach = config.footprint_model.boundingRadius() +
                       std::max(config.min_obstacle_dist, config.inflation_dist) + 2.0 * grid.resolution;
  const int r = static_cast<int>(std::ceil(reach / grid.resolution));
  int cx, cy;
  grid.worldToMap(pose.x, pose.y, cx, cy);
  const int threshold = config.obstacle_cost_threshold;
  auto is_obstacle = [&](int x, int y) {
    const uint8_t c = grid.cost(x, y);
    return c >= threshold && c != carolo_nav_core::kNoInformation;
  };
  const double ch = std::cos(pose.theta), sh = std::sin(pose.theta);
  double best_left = std::numeric_limits<double>::infinity(), best_right = best_left;
  Eigen::Vector2d left, right;
  std::vector<std::pair<double, Eigen::Vector2d>> forced;
  const double force_dist = 1.5 * config.min_obstacle_dist;
  for (int y = std::max(0, cy - r); y <= std::min(grid.height - 1, cy + r); ++y) {
    for (int x = std::max(0, cx - r); x <= std::min(grid.width - 1, cx + r); ++x) {
      if (!is_obstacle(x, y)) continue;
      // Interior cells of an obstacle are never the closest: keep the boundary only.
      if (x > 0 && y > 0 && x < grid.width - 1 && y < grid.height - 1 && is_obstacle(x - 1, y) &&
          is_obstacle(x + 1, y) && is_obstacle(x, y - 1) && is_obstacle(x, y + 1))
        continue;
      double wx, wy;
      grid.mapToWorld(x, y, wx, wy);
      const double d = config.footprint_model.distance(pose.x, pose.y, pose.theta, wx, wy);
      if (d > reach) continue;
      const double side = ch * (wy - pose.y) - sh * (wx - pose.x);
      if (side >= 0 && d < best_left) {
        best_left = d;
        left = {wx, wy};
      } else if (side < 0 && d < best_right) {
        best_right = d;
        right = {wx, wy};
      }
      if (d < force_dist) forced.push_back({d, {wx, wy}});
    }
  }
  if (std::isfinite(best_left)) out.push_back(left);
  if (std::isfinite(best_right)) out.push_back(right);
  std::sort(forced.begin(), forced.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (size_t i = 0; i < forced.size() && out.size() < 6; ++i) {
    const bool dup = std::any_of(
        out.begin(), out.end(), [&](const Eigen::Vector2d& p) { return (p - forced[i].second).squaredNorm() < 1e-12; });
    if (!dup) out.push_back(forced[i].second);
  }
  return out;
}

double clearance(const TebConfig& config, const CostGridView& grid, const Pose2D& pose) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& p : nearbyObstacles(config, grid, pose))
    best = std::min(best, config.footprint_model.distance(pose.x, pose.y, pose.theta, p.x(), p.y()));
  return best;
}

}  // namespace carolo_teb_planner
