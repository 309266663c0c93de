// Plans on a cost grid read from stdin, for tests against independent references (scipy).
// stdin: "width height resolution origin_x origin_y\n" followed by width*height raw cost bytes.
// args:  start_x start_y goal_x goal_y [--dijkstra] [--four-connected] [--neutral C] [--factor F]
//        [--lethal L] [--no-unknown] [--tolerance T]
// stdout: "status <ok|tolerance|fail>\ncost <c>\nexpanded <n>\ncells <i0> <i1> ...\n"
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include <carolo_params/check.h>

#include "carolo_global_planner/grid_planner.h"

using namespace carolo_global_planner;

int main(int argc, char** argv) {
  if (argc < 5) {
    std::cerr << "usage: plan_grid_cli start_x start_y goal_x goal_y [options] < grid\n";
    return 2;
  }
  Pose2D start{std::atof(argv[1]), std::atof(argv[2]), 0.0};
  Pose2D goal{std::atof(argv[3]), std::atof(argv[4]), 0.0};
  PlannerParams params;
  for (int i = 5; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() {
      if (i + 1 >= argc) {
        std::cerr << "option " << a << " needs a value\n";
        std::exit(2);
      }
      return std::atof(argv[++i]);
    };
    if (a == "--dijkstra")
      params.use_dijkstra = true;
    else if (a == "--four-connected")
      params.use_quadratic = false;
    else if (a == "--neutral")
      params.neutral_cost = value();
    else if (a == "--factor")
      params.cost_factor = value();
    else if (a == "--lethal")
      params.lethal_cost = static_cast<int>(value());
    else if (a == "--no-unknown")
      params.allow_unknown = false;
    else if (a == "--tolerance")
      params.default_tolerance = value();
    else {
      std::cerr << "unknown option " << a << "\n";
      return 2;
    }
  }
  try {
    params.check();
  } catch (const carolo_params::ParameterError& e) {
    std::cerr << "invalid parameters: " << e.what() << "\n";
    return 2;
  }
  carolo_nav_core::CostGridView grid;
  if (!(std::cin >> grid.width >> grid.height >> grid.resolution >> grid.origin_x >> grid.origin_y) ||
      grid.width <= 0 || grid.height <= 0 || grid.resolution <= 0) {
    std::cerr << "bad grid header: expected 'width height resolution origin_x origin_y'\n";
    return 2;
  }
  std::cin.get();  // the newline ending the header
  std::vector<uint8_t> cells(static_cast<size_t>(grid.width) * grid.height);
  std::cin.read(reinterpret_cast<char*>(cells.data()), static_cast<std::streamsize>(cells.size()));
  if (std::cin.gcount() != static_cast<std::streamsize>(cells.size())) {
    std::cerr << "grid truncated: expected " << cells.size() << " cost bytes, got " << std::cin.gcount() << "\n";
    return 2;
  }
  grid.costs = cells.data();
  GridPlanner planner(params);
  const PlanResult result = planner.plan(grid, start, goal);
  std::cout << "status "
            << (result.status == PlanStatus::kOk                  ? "ok"
                : result.status == PlanStatus::kOkWithinTolerance ? "tolerance"
                                                                  : "fail")
            << "\n";
  std::cout.precision(12);
  std::cout << "cost " << result.cost << "\nexpanded " << result.expanded << "\ncells";
  for (const int c : result.cells) std::cout << ' ' << c;
  std::cout << "\n";
  return 0;
}
