#include "carolo_global_planner/grid_planner.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>

#include <carolo_params/check.h>

namespace carolo_global_planner {

using carolo_nav_core::CostGridView;
using carolo_nav_core::kNoInformation;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSqrt2 = 1.41421356237309504880;

double normalizeAngle(double a) {
  return std::atan2(std::sin(a), std::cos(a));
}
}  // namespace

void PlannerParams::check(const std::string& prefix) const {
  const auto full = [&](const char* name) { return prefix.empty() ? std::string(name) : prefix + "/" + name; };
  // A step must cost something for the A* heuristic (neutral_cost per cell) to mean anything.
  carolo_params::checkRange(full("neutral_cost"), neutral_cost, 0.001, 1e6);
  carolo_params::checkRange(full("cost_factor"), cost_factor, 0.0, 1e6);
  carolo_params::checkRange(full("lethal_cost"), lethal_cost, 1, 255);
  carolo_params::checkRange(full("default_tolerance"), default_tolerance, 0.0, 1000.0);
  carolo_params::checkRange(full("orientation_mode"), orientation_mode, 0, 6);
  carolo_params::checkRange(full("orientation_window_size"), orientation_window_size, 1, 100000);
}

const char* toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOk:
      return "ok";
    case PlanStatus::kOkWithinTolerance:
      return "ok (closest reachable cell within default_tolerance)";
    case PlanStatus::kStartOutsideMap:
      return "start outside the costmap";
    case PlanStatus::kGoalOutsideTolerance:
      return "no reachable cell within default_tolerance of the goal";
    case PlanStatus::kInvalidGrid:
      return "invalid cost grid";
  }
  return "unknown";
}

GridPlanner::GridPlanner(const PlannerParams& params) : params_(params) {
  for (int v = 0; v < 256; ++v) step_cost_[v] = stepCost(static_cast<uint8_t>(v));
}

double GridPlanner::stepCost(uint8_t cost) const {
  if (cost == kNoInformation) {
    if (!params_.allow_unknown) return -1.0;
    return params_.neutral_cost + params_.cost_factor * (params_.lethal_cost - 1);
  }
  if (cost >= params_.lethal_cost) return -1.0;
  return params_.neutral_cost + params_.cost_factor * cost;
}

bool GridPlanner::traversable(const CostGridView& grid, int cell, int start_cell) const {
  if (cell == start_cell) return true;
  if (params_.outline_map) {
    const int mx = cell % grid.width, my = cell / grid.width;
    if (mx == 0 || my == 0 || mx == grid.width - 1 || my == grid.height - 1) return false;
  }
  return stepCost(grid.costs[cell]) >= 0.0;
}

double GridPlanner::cellStep(const CostGridView& grid, int cell) const {
  // The start cell counts as free whatever the costmap says: the robot is there.
  return cell == start_cell_ ? params_.neutral_cost : step_cost_[grid.costs[cell]];
}

double GridPlanner::edgeWeight(const CostGridView& grid, int a, int b) const {
  const double sa = cellStep(grid, a);
  const double sb = cellStep(grid, b);
  if (sa < 0.0 || sb < 0.0) return -1.0;
  const int dx = std::abs(a % grid.width - b % grid.width);
  const int dy = std::abs(a / grid.width - b / grid.width);
  const double length = (dx + dy == 2) ? kSqrt2 : 1.0;
  return 0.5 * (sa + sb) * length;
}

void GridPlanner::RadixHeap::clear() {
  for (auto& b : buckets_) b.clear();
  last_ = 0;
  size_ = 0;
}

void GridPlanner::RadixHeap::push(const OpenEntry& e) {
  OpenEntry entry = e;
  // A consistent heuristic keeps keys monotone up to rounding; a key an ulp below the last counts as it.
  entry.key = std::max(entry.key, last_);
  buckets_[bucket(entry.key, last_)].push_back(entry);
  ++size_;
}

GridPlanner::OpenEntry GridPlanner::RadixHeap::pop() {
  if (buckets_[0].empty()) {
    int i = 1;
    while (buckets_[i].empty()) ++i;
    uint64_t smallest = buckets_[i].front().key;
    for (const OpenEntry& e : buckets_[i]) smallest = std::min(smallest, e.key);
    last_ = smallest;
    for (const OpenEntry& e : buckets_[i]) buckets_[bucket(e.key, last_)].push_back(e);
    buckets_[i].clear();
  }
  const OpenEntry e = buckets_[0].back();
  buckets_[0].pop_back();
  --size_;
  return e;
}

namespace {
uint64_t keyOf(double f) {
  uint64_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  return bits;
}
}  // namespace

void GridPlanner::beginSearch(int n) {
  if (static_cast<int>(marks_.size()) != n || closed_mark_ >= std::numeric_limits<uint32_t>::max() - 2) {
    marks_.assign(n, 0);
    g_.resize(n);
    parent_.resize(n);
    closed_mark_ = 1;
  }
  open_mark_ = closed_mark_ + 1;
  closed_mark_ += 2;
  open_.clear();
}

bool GridPlanner::search(const CostGridView& grid, int start_cell, int goal_cell, int& expanded) {
  const int width = grid.width, height = grid.height;
  beginSearch(width * height);
  const bool use_heuristic = !params_.use_dijkstra && goal_cell >= 0;
  const int gx = goal_cell >= 0 ? goal_cell % width : 0;
  const int gy = goal_cell >= 0 ? goal_cell / width : 0;
  const double neutral = params_.neutral_cost;
  const bool quadratic = params_.use_quadratic;
  // Octile (8 neighbours) or Manhattan (4) distance times the cheapest step: admissible and consistent.
  auto heuristic = [&](int x, int y) {
    if (!use_heuristic) return 0.0;
    const int dx = std::abs(x - gx), dy = std::abs(y - gy);
    const double d = quadratic ? (std::max(dx, dy) + (kSqrt2 - 1.0) * std::min(dx, dy)) : static_cast<double>(dx + dy);
    return d * neutral;
  };
  static const int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static const int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  static const double kLength[8] = {1.0, 1.0, 1.0, 1.0, kSqrt2, kSqrt2, kSqrt2, kSqrt2};
  int offset[8];
  for (int k = 0; k < 8; ++k) offset[k] = kDx[k] + kDy[k] * width;
  const int neighbours = quadratic ? 8 : 4;
  const uint8_t* costs = grid.costs;
  const uint32_t open_mark = open_mark_, closed_mark = closed_mark_;
  const bool outline = params_.outline_map;
  const int sx = start_cell % width, sy = start_cell / width;
  g_[start_cell] = 0.0;
  parent_[start_cell] = -1;
  marks_[start_cell] = open_mark;
  const double h0 = heuristic(sx, sy);
  open_.push({keyOf(h0), start_cell, sx, sy});
  expanded = 0;
  while (!open_.empty()) {
    const OpenEntry top = open_.pop();
    const int cell = top.cell;
    if (marks_[cell] == closed_mark) continue;  // a stale entry of a cell already expanded
    marks_[cell] = closed_mark;
    ++expanded;
    if (cell == goal_cell) return true;
    const int cx = top.x, cy = top.y;
    // The start cell counts as free whatever the costmap says: the robot is there. The start is
    // expanded first, so every neighbour taken below is another cell.
    const double step_here = cell == start_cell ? neutral : step_cost_[costs[cell]];
    const double g_here = g_[cell];
    // Cells off the window's border have all neighbours inside: no bounds checks.
    const bool interior = cx > 0 && cy > 0 && cx < width - 1 && cy < height - 1;
    for (int k = 0; k < neighbours; ++k) {
      const int nx = cx + kDx[k], ny = cy + kDy[k];
      if (!interior || outline) {
        if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
        if (outline && (nx == 0 || ny == 0 || nx == width - 1 || ny == height - 1)) continue;
      }
      const int next = cell + offset[k];
      const uint32_t mark = marks_[next];
      if (mark == closed_mark) continue;
      const double step_next = step_cost_[costs[next]];
      if (step_next < 0.0) continue;
      const double g = g_here + 0.5 * (step_here + step_next) * kLength[k];
      if (mark != open_mark || g < g_[next]) {
        g_[next] = g;
        parent_[next] = cell;
        marks_[next] = open_mark;
        const double h = heuristic(nx, ny);
        open_.push({keyOf(g + h), next, nx, ny});
      }
    }
  }
  return false;
}

std::vector<int> GridPlanner::extract(int start_cell, int goal_cell) const {
  std::vector<int> cells;
  for (int c = goal_cell; c >= 0; c = parent_[c]) {
    cells.push_back(c);
    if (c == start_cell) break;
  }
  std::reverse(cells.begin(), cells.end());
  return cells;
}

PlanResult GridPlanner::plan(const CostGridView& grid, const Pose2D& start, const Pose2D& goal) {
  PlanResult result;
  if (!grid.valid()) return result;
  int sx, sy;
  if (!grid.worldToMap(start.x, start.y, sx, sy)) {
    result.status = PlanStatus::kStartOutsideMap;
    return result;
  }
  const int start_cell = grid.index(sx, sy);
  start_cell_ = start_cell;
  int gx, gy;
  const bool goal_in_map = grid.worldToMap(goal.x, goal.y, gx, gy);
  const int goal_cell = goal_in_map ? grid.index(gx, gy) : -1;
  const double tol = params_.default_tolerance;
  auto distToGoal = [&](int cell) {
    double wx, wy;
    grid.mapToWorld(cell % grid.width, cell / grid.width, wx, wy);
    return std::hypot(wx - goal.x, wy - goal.y);
  };

  int target = -1;
  bool exact = false;
  int expanded = 0;
  if (goal_cell >= 0 && traversable(grid, goal_cell, start_cell)) {
    exact = search(grid, start_cell, goal_cell, expanded);
    if (exact) target = goal_cell;
  } else {
    // Goal blocked, unknown or off the map: aim at the closest traversable cell within tolerance.
    const int r = static_cast<int>(std::ceil(tol / grid.resolution)) + 1;
    int best = -1;
    double best_d = kInf;
    const int cx = goal_in_map ? gx : gx, cy = gy;
    for (int y = std::max(0, cy - r); y <= std::min(grid.height - 1, cy + r); ++y) {
      for (int x = std::max(0, cx - r); x <= std::min(grid.width - 1, cx + r); ++x) {
        const int c = grid.index(x, y);
        if (!traversable(grid, c, start_cell)) continue;
        const double d = distToGoal(c);
        if (d <= tol && d < best_d) {
          best_d = d;
          best = c;
        }
      }
    }
    if (best >= 0 && search(grid, start_cell, best, expanded)) target = best;
  }
  result.expanded = expanded;
  if (target < 0) {
    // The last search exhausted the start's component: every reachable cell is closed.
    if (expanded == 0) search(grid, start_cell, -1, expanded);
    result.expanded += expanded;
    double best_d = kInf;
    const int n = grid.width * grid.height;
    for (int c = 0; c < n; ++c) {
      if (!closed(c)) continue;
      const double d = distToGoal(c);
      if (d <= tol && d < best_d) {
        best_d = d;
        target = c;
      }
    }
    if (target < 0) {
      result.status = PlanStatus::kGoalOutsideTolerance;
      return result;
    }
  }
  result.status = exact ? PlanStatus::kOk : PlanStatus::kOkWithinTolerance;
  result.cells = extract(start_cell, target);
  std::vector<double> along(result.cells.size(), 0.0);  // cost from the start to each cell of the path
  for (size_t i = 1; i < result.cells.size(); ++i)
    along[i] = along[i - 1] + edgeWeight(grid, result.cells[i - 1], result.cells[i]);
  result.cost = along.back();
  if (params_.use_grid_path) {
    result.poses.reserve(result.cells.size());
    for (const int c : result.cells) {
      Pose2D p;
      grid.mapToWorld(c % grid.width, c / grid.width, p.x, p.y);
      result.poses.push_back(p);
    }
  } else {
    result.poses = shortcut(grid, result.cells, along);
  }
  result.poses.front().x = start.x;
  result.poses.front().y = start.y;
  if (exact && result.poses.size() > 1) {
    result.poses.back().x = goal.x;
    result.poses.back().y = goal.y;
  }
  if (!params_.use_grid_path) smooth(grid, result.poses);
  orient(result.poses, start, goal);
  return result;
}

double GridPlanner::segmentCost(const CostGridView& grid, int a, int b) const {
  // Every cell the segment passes through, each for the length of segment inside it (a grid traversal
  // after Amanatides and Woo); at a corner both cells beside it count, so no pose on the segment can lie
  // in a blocked cell. Cell coordinates: cell i spans [i, i + 1), its centre at i + 0.5.
  int x = a % grid.width, y = a / grid.width;
  const int bx = b % grid.width, by = b / grid.width;
  const double dx = bx - x, dy = by - y;
  const double length = std::hypot(dx, dy);
  const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double t_dx = dx != 0 ? 1.0 / std::abs(dx) : inf, t_dy = dy != 0 ? 1.0 / std::abs(dy) : inf;
  double t_x = 0.5 * t_dx, t_y = 0.5 * t_dy, t = 0.0, cost = 0.0;
  auto step = [&](int cx, int cy) { return cellStep(grid, grid.index(cx, cy)); };
  while (true) {
    const double here = step(x, y);
    if (here < 0.0) return -1.0;
    const double next = std::min({t_x, t_y, 1.0});
    cost += here * (next - t) * length;
    if (next >= 1.0) return cost;
    t = next;
    if (std::abs(t_x - t_y) < 1e-12) {
      if (step(x + sx, y) < 0.0 || step(x, y + sy) < 0.0) return -1.0;
      x += sx;
      y += sy;
      t_x += t_dx;
      t_y += t_dy;
    } else if (t_x < t_y) {
      x += sx;
      t_x += t_dx;
    } else {
      y += sy;
      t_y += t_dy;
    }
  }
}

std::vector<Pose2D> GridPlanner::shortcut(const CostGridView& grid, const std::vector<int>& cells,
                                          const std::vector<double>& along) const {
  // The grid path turns only in steps of 45 degrees: a lane change became a 45-degree diagonal between
  // two straights, which the local planner, following the plan, drove at speed as a swerve (issue 14).
  // A straight stretch that costs no more keeps the plan's preference of cheap cells.
  const size_t n = cells.size();
  auto centre = [&](int cell) {
    Pose2D p;
    grid.mapToWorld(cell % grid.width, cell / grid.width, p.x, p.y);
    return p;
  };
  std::vector<Pose2D> poses{centre(cells.front())};
  size_t i = 0;
  while (i + 1 < n) {
    // The farthest end whose segment qualifies; the scan stops kMaxRejected cells past the last one (a
    // bound on the work: the whole remaining path per anchor would be quadratic in its length).
    constexpr size_t kMaxRejected = 40;
    size_t reach = i + 1;
    for (size_t j = i + 2; j < n && j <= reach + kMaxRejected; ++j) {
      const double line = segmentCost(grid, cells[i], cells[j]);
      if (line >= 0.0 && line <= along[j] - along[i] + 1e-9) reach = j;
    }
    const Pose2D from = centre(cells[i]), to = centre(cells[reach]);
    const int steps =
        std::max(1, static_cast<int>(std::ceil(std::hypot(to.x - from.x, to.y - from.y) / grid.resolution)));
    for (int k = 1; k <= steps; ++k) {
      const double t = static_cast<double>(k) / steps;
      Pose2D p;
      p.x = from.x + t * (to.x - from.x);
      p.y = from.y + t * (to.y - from.y);
      poses.push_back(p);
    }
    i = reach;
  }
  return poses;
}

void GridPlanner::smooth(const CostGridView& grid, std::vector<Pose2D>& poses) const {
  // A few passes of neighbour averaging; a point only moves where its new cell stays traversable.
  if (poses.size() < 3) return;
  for (int pass = 0; pass < 5; ++pass) {
    for (size_t i = 1; i + 1 < poses.size(); ++i) {
      const double nx = 0.5 * poses[i].x + 0.25 * (poses[i - 1].x + poses[i + 1].x);
      const double ny = 0.5 * poses[i].y + 0.25 * (poses[i - 1].y + poses[i + 1].y);
      int mx, my;
      if (grid.worldToMap(nx, ny, mx, my) && stepCost(grid.cost(mx, my)) >= 0.0) {
        poses[i].x = nx;
        poses[i].y = ny;
      }
    }
  }
}

void GridPlanner::orient(std::vector<Pose2D>& poses, const Pose2D& start, const Pose2D& goal) const {
  const int n = static_cast<int>(poses.size());
  if (n == 0) return;
  const int w = params_.orientation_window_size;
  auto along = [&](int i) {
    const int a = std::max(0, i - w), b = std::min(n - 1, i + w);
    if (a == b) return goal.yaw;
    return std::atan2(poses[b].y - poses[a].y, poses[b].x - poses[a].x);
  };
  const auto mode = static_cast<OrientationMode>(params_.orientation_mode);
  for (int i = 0; i < n; ++i) {
    const double s = n > 1 ? static_cast<double>(i) / (n - 1) : 1.0;
    switch (mode) {
      case OrientationMode::kNone:
        poses[i].yaw = 0.0;
        break;
      case OrientationMode::kForward:
        poses[i].yaw = along(i);
        break;
      case OrientationMode::kInterpolate:
        poses[i].yaw = normalizeAngle(start.yaw + s * normalizeAngle(goal.yaw - start.yaw));
        break;
      case OrientationMode::kForwardThenInterpolate:
        poses[i].yaw = along(i);
        break;
      case OrientationMode::kBackward:
        poses[i].yaw = normalizeAngle(along(i) + M_PI);
        break;
      case OrientationMode::kLeftward:
        poses[i].yaw = normalizeAngle(along(i) + M_PI_2);
        break;
      case OrientationMode::kRightward:
        poses[i].yaw = normalizeAngle(along(i) - M_PI_2);
        break;
    }
  }
  if (mode == OrientationMode::kForwardThenInterpolate) {
    const int first = std::max(0, n - 1 - w);
    const double from = poses[first].yaw;
    for (int i = first; i < n; ++i) {
      const double s = n - 1 > first ? static_cast<double>(i - first) / (n - 1 - first) : 1.0;
      poses[i].yaw = normalizeAngle(from + s * normalizeAngle(goal.yaw - from));
    }
  }
  poses.back().yaw = goal.yaw;
}

}  // namespace carolo_global_planner
