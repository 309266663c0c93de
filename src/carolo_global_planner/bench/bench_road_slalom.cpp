// Times GridPlanner::plan on the road-slalom map (road_slalom.h, the regression test's map) in the
// configuration of the comparison with global_planner (neutral_cost 50, cost_factor 3,
// quadratic, smoothed path): A* and Dijkstra to the 4 m lane goal and corner to corner of the window
// (lethal and inscribed cells opened to cost 200). Process CPU time of `runs` batches of `repeats`
// plans; prints one JSON object per case (min / median / max over the batches of the mean per plan).
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "carolo_global_planner/road_slalom.h"

namespace gp = carolo_global_planner;
namespace rs = carolo_global_planner::road_slalom;

namespace {

double cpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

constexpr const char* kUsage =
    "usage: bench_road_slalom [--runs N (9)] [--repeats N (300)]\n"
    "Times the global planner on the road-slalom map; one JSON object per case on stdout.\n";

}  // namespace

int main(int argc, char** argv) {
  int runs = 9, repeats = 300;
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--runs") && has_value) {
      runs = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--repeats") && has_value) {
      repeats = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr, "%s", kUsage);
      return std::strcmp(argv[i], "--help") ? 2 : 0;
    }
  }
  if (runs < 1 || repeats < 1) {
    std::fprintf(stderr, "%s", kUsage);
    return 2;
  }
  const rs::Map map = rs::makeMap();
  struct Case {
    const char* name;
    bool corner, dijkstra;
    double goal_ms;  // the goals (global_planner's A* figures; Dijkstra below 0.5 ms); 0: none
  };
  const Case cases[] = {{"lane_astar", false, false, 0.10},
                        {"corner_astar", true, false, 0.36},
                        {"lane_dijkstra", false, true, 0.5},
                        {"corner_dijkstra", true, true, 0.0}};
  for (const Case& c : cases) {
    gp::GridPlanner planner(rs::plannerParams(c.dijkstra));
    const auto grid = c.corner ? map.openGrid() : map.grid();
    const gp::Pose2D& start = c.corner ? map.corner_start : map.start;
    const gp::Pose2D& goal = c.corner ? map.corner_goal : map.lane_goal;
    gp::PlanResult r = planner.plan(grid, start, goal);  // warm-up (buffers, caches)
    if (r.status != gp::PlanStatus::kOk) {
      std::fprintf(stderr, "bench_road_slalom: %s: %s\n", c.name, gp::toString(r.status));
      return 1;
    }
    std::vector<double> per_plan_ms;
    for (int run = 0; run < runs; ++run) {
      const double t0 = cpuSeconds();
      for (int i = 0; i < repeats; ++i) r = planner.plan(grid, start, goal);
      per_plan_ms.push_back((cpuSeconds() - t0) * 1e3 / repeats);
    }
    std::sort(per_plan_ms.begin(), per_plan_ms.end());
    char goal_text[32] = "null";
    if (c.goal_ms > 0) std::snprintf(goal_text, sizeof goal_text, "%.2f", c.goal_ms);
    std::printf(
        "{\"case\": \"road_slalom_%s\", \"goal_ms\": %s, \"min_ms\": %.4f, \"median_ms\": %.4f, \"max_ms\": %.4f, "
        "\"runs\": %d, \"repeats\": %d, \"expanded\": %d, \"cost\": %.3f, \"path_cells\": %zu}\n",
        c.name, goal_text, per_plan_ms.front(), per_plan_ms[per_plan_ms.size() / 2], per_plan_ms.back(), runs, repeats,
        r.expanded, r.cost, r.cells.size());
  }
  return 0;
}
