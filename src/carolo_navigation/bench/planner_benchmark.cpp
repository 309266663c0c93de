// Times the planner cores on the stack's 9 x 9 m / 0.05 m window: the global planner (A* and
// Dijkstra) on a two-lane road with lane cost and an obstacle, and the TEB local planner driving
// that road in closed loop (ideal unicycle) with warm starts, both with the deployed configuration
// (carolo_bringup/config/navigation.yaml, GlobalPlanner and TebLocalPlannerROS). Prints JSON on stdout.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "carolo_global_planner/grid_planner.h"
#include "carolo_global_planner/read_planner_params.h"
#include "carolo_teb_planner/deployed_teb_config.h"
#include "carolo_teb_planner/teb_planner.h"
#include "carolo_teb_planner/yaml_params.h"

namespace gp = carolo_global_planner;
namespace tp = carolo_teb_planner;
using carolo_nav_core::CostGridView;

namespace {

using Clock = std::chrono::steady_clock;
double ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double idx = q * (v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(idx)), hi = static_cast<size_t>(std::ceil(idx));
  return v[lo] + (v[hi] - v[lo]) * (idx - lo);
}

// A road curving left with radius `radius` around (0, radius): right lane centre at radius + 0.45
// outwards... expressed by the signed distance from the road centre line.
struct Road {
  double radius = 4.0;  // centre line radius, centre at (0, radius)
  double lateral(double x, double y) const { return radius - std::hypot(x, y - radius); }  // >0: left of centre
};

std::vector<uint8_t> roadCostmap(int n, double res, double ox, double oy, const Road& road, bool with_obstacle,
                                 bool lane_cost) {
  std::vector<uint8_t> c(n * n, 0);
  for (int my = 0; my < n; ++my)
    for (int mx = 0; mx < n; ++mx) {
      const double x = ox + (mx + 0.5) * res, y = oy + (my + 0.5) * res;
      const double lat = road.lateral(x, y);
      uint8_t v = 0;
      // Borders at +-0.9 m (lethal markings) with a thin inflation.
      const double border = std::min(std::abs(lat - 0.9), std::abs(lat + 0.9));
      if (border < 0.03)
        v = 254;
      else if (border < 0.1)
        v = 253;
      else if (std::abs(lat) > 0.9)
        v = 255;  // off the road: unseen
      else if (lane_cost && lat > -0.2)
        v = static_cast<uint8_t>(20 + 130 * std::min(1.0, (lat + 0.2) / 1.1));
      if (with_obstacle) {
        // A 0.3 x 0.3 m box on the right lane 2.5 m ahead along the road.
        const double phi = 2.5 / road.radius;
        const double bx = (road.radius + 0.45) * std::sin(phi), by = road.radius - (road.radius + 0.45) * std::cos(phi);
        if (std::abs(x - bx) < 0.15 && std::abs(y - by) < 0.15)
          v = 254;
        else if (std::abs(x - bx) < 0.25 && std::abs(y - by) < 0.25 && v < 253)
          v = 253;
      }
      c[my * n + mx] = v;
    }
  return c;
}

}  // namespace

constexpr const char* kUsage =
    "usage: planner_benchmark [repeats (200)] [--config navigation.yaml]\n"
    "Times the global planner (A*, Dijkstra) and the TEB's control cycle on the 9 x 9 m window with the\n"
    "GlobalPlanner and TebLocalPlannerROS parameters of the configuration file (default: the deployed\n"
    "carolo_bringup/config/navigation.yaml); prints JSON figures on stdout.\n";

int main(int argc, char** argv) {
  int repeats = 200;
  std::string config_path = CAROLO_NAVIGATION_YAML;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
      std::printf("%s", kUsage);
      return 0;
    }
    if (!std::strcmp(argv[i], "--config") && i + 1 < argc) {
      config_path = argv[++i];
    } else {
      char* end = nullptr;
      repeats = static_cast<int>(std::strtol(argv[i], &end, 10));
      if (*end != '\0' || repeats < 1) {
        std::fprintf(stderr, "bad argument '%s'\n%s", argv[i], kUsage);
        return 2;
      }
    }
  }
  gp::PlannerParams deployed_global;
  tp::TebConfig c;
  double controller_frequency = 0.0, planner_frequency = 0.0;
  try {
    deployed_global = gp::readPlannerParams(tp::YamlParams::load(config_path, "GlobalPlanner"));
    c = tp::readDeployedTebConfig(config_path, CAROLO_ROBOT_YAML);
    // The navigator's rates (its own parameters, with its defaults) set the closed loop's timing.
    const tp::YamlParams navigator = tp::YamlParams::load(config_path, "");
    controller_frequency = navigator.read("controller_frequency", 5.0);
    planner_frequency = navigator.read("planner_frequency", 1.0);
    carolo_params::checkRange(navigator.prefix() + "controller_frequency", controller_frequency, 0.1, 1000.0);
    carolo_params::checkRange(navigator.prefix() + "planner_frequency", planner_frequency, 0.01, controller_frequency);
  } catch (const carolo_params::ParameterError& e) {
    std::fprintf(stderr, "planner_benchmark: %s\n", e.what());
    return 2;
  }
  std::fprintf(stderr, "planner_benchmark: configuration from %s\n", config_path.c_str());
  const int n = 180;
  const double res = 0.05;
  Road road;
  // Global: the robot in the window centre on the right lane, goal 4 m ahead (PoseFinder's GoalDist).
  const double ox = -4.5, oy = -4.5 - 0.45;
  const auto global_costs = roadCostmap(n, res, ox, oy, road, true, true);
  const CostGridView global_grid{n, n, res, ox, oy, global_costs.data()};
  const double phi_goal = 4.0 / road.radius;
  const gp::Pose2D start{0.0, -0.45, 0.0};
  const gp::Pose2D goal{(road.radius + 0.45) * std::sin(phi_goal),
                        road.radius - (road.radius + 0.45) * std::cos(phi_goal), phi_goal};
  std::printf("{\n");
  std::vector<gp::Pose2D> reference_plan;
  // "lane": 4 m ahead on the right lane (the navigator's case); "diagonal": corner to corner of the
  // window through unknown space (allow_unknown), the largest search the window allows.
  // (The lethal road borders would split the window, so the diagonal case sees them as cost 200.)
  const gp::Pose2D corner_start{ox + 0.1, oy + 0.1, 0.0}, corner_goal{ox + n * res - 0.1, oy + n * res - 0.1, 0.0};
  std::vector<uint8_t> open_costs = global_costs;
  for (auto& v : open_costs)
    if (v == 253 || v == 254) v = 200;
  const CostGridView open_grid{n, n, res, ox, oy, open_costs.data()};
  for (const bool diagonal : {false, true}) {
    for (const bool dijkstra : {false, true}) {
      gp::PlannerParams p = deployed_global;
      p.use_dijkstra = dijkstra;  // the benchmark compares both searches
      gp::GridPlanner planner(p);
      std::vector<double> t;
      gp::PlanResult r;
      for (int i = 0; i < repeats; ++i) {
        const auto t0 = Clock::now();
        r = diagonal ? planner.plan(open_grid, corner_start, corner_goal) : planner.plan(global_grid, start, goal);
        t.push_back(ms(t0, Clock::now()));
      }
      if (!r.ok()) {
        std::fprintf(stderr, "benchmark global plan failed: %s\n", gp::toString(r.status));
        return 1;
      }
      if (!dijkstra && !diagonal) reference_plan = r.poses;
      std::printf(
          "  \"global_%s_%s\": {\"median_ms\": %.4f, \"p95_ms\": %.4f, \"expanded\": %d, \"cost\": %.3f, "
          "\"path_cells\": %zu},\n",
          diagonal ? "diagonal" : "lane", dijkstra ? "dijkstra" : "astar", percentile(t, 0.5), percentile(t, 0.95),
          r.expanded, r.cost, r.cells.size());
    }
  }

  // Local: drive along the road in closed loop (ideal unicycle) for 12 s, the global plan renewed at
  // the navigator's planner_frequency, a TEB cycle at its controller_frequency; with and without an
  // obstacle.
  const double period = 1.0 / controller_frequency;
  const int replan_every = std::max(1, static_cast<int>(std::lround(controller_frequency / planner_frequency)));
  const int drive_cycles = static_cast<int>(std::lround(12.0 / period));
  std::vector<double> all_cycles;
  for (const bool obstacle : {false, true}) {
    const auto local_costs = roadCostmap(n, res, ox, oy, road, obstacle, false);
    const auto lane_costs = roadCostmap(n, res, ox, oy, road, obstacle, true);
    const CostGridView local_grid{n, n, res, ox, oy, local_costs.data()};
    const CostGridView lane_grid{n, n, res, ox, oy, lane_costs.data()};
    std::vector<double> cycle;
    int failures = 0, cycles = 0;
    size_t band_poses = 0;
    double progress = 0.0;
    const int runs = std::max(1, repeats / 50);
    for (int run = 0; run < runs; ++run) {
      tp::TebPlanner planner(c);
      gp::GridPlanner global(deployed_global);
      tp::Pose2D pose{start.x, start.y, 0.0};
      tp::Velocity vel;
      std::vector<tp::Pose2D> plan;
      for (int k = 0; k < drive_cycles; ++k) {
        if (k % replan_every == 0) {
          const auto g = global.plan(lane_grid, {pose.x, pose.y, pose.theta}, goal);
          if (g.ok()) {
            plan.clear();
            for (const auto& p : g.poses) plan.push_back({p.x, p.y, p.yaw});
          }
        }
        tp::PlanRequest req;
        req.robot = pose;
        req.robot_vel = vel;
        req.plan = plan;
        req.control_period = period;
        req.grid = &local_grid;
        const auto t0 = Clock::now();
        const tp::PlanResult r = planner.plan(req);
        cycle.push_back(ms(t0, Clock::now()));
        ++cycles;
        failures += !r.ok;
        band_poses += planner.band().size();
        if (std::getenv("BENCH_DEBUG"))
          std::fprintf(stderr, "obst %d run %d k %d pose %.2f %.2f %.2f cmd %.2f %.2f ok %d %s band %zu %.1fms\n",
                       obstacle, run, k, pose.x, pose.y, pose.theta, r.cmd.v, r.cmd.omega, r.ok, r.message.c_str(),
                       planner.band().size(), cycle.back());
        vel = r.cmd;
        if (std::abs(vel.omega) > 1e-9) {
          const double th2 = pose.theta + vel.omega * period;
          pose.x += vel.v / vel.omega * (std::sin(th2) - std::sin(pose.theta));
          pose.y -= vel.v / vel.omega * (std::cos(th2) - std::cos(pose.theta));
          pose.theta = th2;
        } else {
          pose.x += vel.v * period * std::cos(pose.theta);
          pose.y += vel.v * period * std::sin(pose.theta);
        }
        if (std::hypot(pose.x - goal.x, pose.y - goal.y) < c.xy_goal_tolerance) break;
      }
      progress += std::atan2(pose.x, road.radius - pose.y) * road.radius / runs;
    }
    all_cycles.insert(all_cycles.end(), cycle.begin(), cycle.end());
    std::printf(
        "  \"local_teb_%s\": {\"median_ms\": %.4f, \"p95_ms\": %.4f, \"max_ms\": %.4f, \"cycles\": %d, "
        "\"failures\": %d, \"mean_band_poses\": %.1f, \"progress_m\": %.2f},\n",
        obstacle ? "obstacle" : "lane", percentile(cycle, 0.5), percentile(cycle, 0.95), percentile(cycle, 1.0), cycles,
        failures, static_cast<double>(band_poses) / std::max(1, cycles), progress);
  }
  std::printf("  \"local_teb\": {\"median_ms\": %.4f, \"p95_ms\": %.4f, \"cycles\": %zu}\n}\n",
              percentile(all_cycles, 0.5), percentile(all_cycles, 0.95), all_cycles.size());
  return 0;
}
