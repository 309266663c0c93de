// One update of a 9 x 9 m, 0.05 m rolling master grid with obstacle + inflation layers, fed by a full
// scan of the robot's lidar (the robot config ROBOT_CONFIG, set by CMake) and a 500-point road cloud
// through the observation buffers (tf2 transforms included). Prints one JSON object per configuration;
// bench/bench_costmap.py drives it.
#include <tf2_ros/buffer.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include <carolo_costmap/bench_support.h>
#include <carolo_costmap/test_support.h>

namespace {
using carolo_costmap::bench_support::boxSides;
using carolo_costmap::bench_support::DriveScenario;
using carolo_costmap::bench_support::Scanner;

// A hall with walls beside the road and two boxes on it, seen by `scanner`; right, middle (dashed) and
// left lines, slightly bent and noisy; the robot weaves slightly.
DriveScenario hallScenario(const Scanner& scanner) {
  DriveScenario scenario;
  scenario.scanner = scanner;
  scenario.world = {{-20, -2.5, 20, -2.5}, {-20, 2.5, 20, 2.5}};
  for (const auto& side : boxSides(1.5, -0.6, 1.9, -0.2)) scenario.world.push_back(side);
  for (const auto& side : boxSides(3.2, 0.3, 3.6, 0.7)) scenario.world.push_back(side);
  scenario.road.line_offsets = {-0.2, 0.2, 0.6};
  scenario.road.wave_amplitude = 0.05;
  scenario.road.jitter = 0.01;
  scenario.weave_amplitude = 0.3;
  scenario.yaw_amplitude = 0.15;
  return scenario;
}

void runConfiguration(const Scanner& scanner, const char* label, double inflation_radius, int iterations) {
  ros::Time::setNow(ros::Time(1000.0));
  tf2_ros::Buffer tf(ros::Duration(30.0));
  carolo_costmap::test_support::ObstacleInflationStack stack({180, 180, 0.05, -4.5, -4.5}, inflation_radius, 10.0, &tf);
  const auto result = carolo_costmap::bench_support::driveAlongRoad(stack, tf, hallScenario(scanner), iterations, 42);
  std::printf("{\"config\": \"%s\", \"inflation_radius\": %.3f, \"iterations\": %d, %s}\n", label, inflation_radius,
              iterations, carolo_costmap::bench_support::driveResultJson(result).c_str());
  std::fflush(stdout);
}
}  // namespace

int main(int argc, char** argv) {
  const int iterations = argc > 1 ? std::max(10, std::atoi(argv[1])) : 500;
  ros::Time::init();
  try {
    const Scanner scanner = carolo_costmap::bench_support::robotScanner(ROBOT_CONFIG);
    runConfiguration(scanner, "thesis (inflation 0.05 m)", 0.05, iterations);
    runConfiguration(scanner, "costmap_2d default (inflation 0.55 m)", 0.55, iterations);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_costmap_update: %s\n", e.what());
    return 2;
  }
  return 0;
}
