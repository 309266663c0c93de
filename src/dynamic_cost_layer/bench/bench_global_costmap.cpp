// One update of the thesis' global costmap (9 x 9 m, 0.05 m, rolling): dynamic cost layer +
// carolo_costmap's obstacle and inflation layers, fed each update with a full scan of the robot's lidar
// (the robot config ROBOT_CONFIG, set by CMake), a 500-point road cloud and a dynamic cloud of 100 discs
// of 1 m radius. Prints one JSON object.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <functional>
#include <random>
#include <vector>

#include <sensor_msgs/PointCloud.h>
#include <tf2_ros/buffer.h>

#include <carolo_costmap/bench_support.h>
#include <carolo_costmap/test_support.h>

#include "dynamic_cost_layer/dynamic_cost_layer.h"

namespace {
using carolo_costmap::bench_support::boxSides;
using carolo_costmap::bench_support::DriveScenario;
using carolo_costmap::bench_support::Scanner;

// The layers without a parameter server or subscriptions.
class BenchDynamicLayer : public dynamic_cost_layer::DynamicCostLayer {
 protected:
  void onInitialize() override {
    enabled_ = true;
    current_ = true;
    matchSize();
  }
};

// A straight road corridor between two walls with two boxes on the road, seen by `scanner`; the road's
// right and left border lines; the robot weaves slightly.
DriveScenario corridorScenario(const Scanner& scanner) {
  DriveScenario scenario;
  scenario.scanner = scanner;
  scenario.world = {{-1e3, -2.0, 1e3, -2.0}, {-1e3, 2.0, 1e3, 2.0}};
  for (const auto& side : boxSides(6.0, -0.6, 6.4, -0.2)) scenario.world.push_back(side);
  for (const auto& side : boxSides(9.0, 0.3, 9.4, 0.7)) scenario.world.push_back(side);
  scenario.road.line_offsets = {1.35, -0.45};
  scenario.road.wave_amplitude = 0.0;
  scenario.road.jitter = 0.0;
  scenario.weave_amplitude = 0.2;
  scenario.yaw_amplitude = 0.1;
  return scenario;
}

// 100 discs of 1 m radius in base_footprint: 90 inflating, the last 10 clearing (as markfreespace
// appends its clearing points last).
sensor_msgs::PointCloudPtr makeDiscCloud(const ros::Time& stamp, std::mt19937& rng) {
  auto cloud = boost::make_shared<sensor_msgs::PointCloud>();
  cloud->header.frame_id = "base_footprint";
  cloud->header.stamp = stamp;
  cloud->channels.resize(3);
  cloud->channels[0].name = "InflationRadius";
  cloud->channels[1].name = "MaxCost";
  cloud->channels[2].name = "MinCost";
  std::uniform_real_distribution<double> position(-3.5, 3.5);
  for (int n = 0; n < 100; ++n) {
    geometry_msgs::Point32 p;
    p.x = static_cast<float>(position(rng));
    p.y = static_cast<float>(position(rng));
    cloud->points.push_back(p);
    cloud->channels[0].values.push_back(1.0f);
    cloud->channels[1].values.push_back(n < 90 ? 150.0f : 0.0f);
    cloud->channels[2].values.push_back(n < 90 ? 20.0f : 0.0f);
  }
  return cloud;
}
}  // namespace

int main(int argc, char** argv) {
  const int iterations = argc > 1 ? std::max(10, std::atoi(argv[1])) : 500;
  ros::Time::init();
  Scanner scanner;
  try {
    scanner = carolo_costmap::bench_support::robotScanner(ROBOT_CONFIG);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_global_costmap: %s\n", e.what());
    return 2;
  }
  ros::Time::setNow(ros::Time(1000.0));
  tf2_ros::Buffer tf(ros::Duration(30.0));
  auto dynamic = boost::make_shared<BenchDynamicLayer>();
  carolo_costmap::test_support::ObstacleInflationStack stack({180, 180, 0.05, -4.5, -4.5}, 0.05, 10.0, &tf, dynamic,
                                                             "dynamic_layer");
  const auto feed_discs = [&dynamic](const ros::Time& stamp, std::mt19937& rng) -> std::function<void()> {
    const sensor_msgs::PointCloudPtr discs = makeDiscCloud(stamp, rng);
    return [&dynamic, discs]() { dynamic->cloudCallback(discs); };
  };
  const auto result =
      carolo_costmap::bench_support::driveAlongRoad(stack, tf, corridorScenario(scanner), iterations, 5, feed_discs);
  std::printf("{\"iterations\": %d, %s}\n", iterations, carolo_costmap::bench_support::driveResultJson(result).c_str());
  // Discs and obstacles must be in the grid, or the figures measure an empty map.
  return result.known_cells > 0 && result.lethal_cells > 0 ? 0 : 1;
}
