// One update of the thesis' global costmap (9 x 9 m, 0.05 m, rolling): dynamic cost layer +
// carolo_costmap's obstacle and inflation layers, fed each update with a full 683-beam scan, a
// 500-point road cloud and a dynamic cloud of 100 discs of 1 m radius. Prints one JSON object.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <vector>

#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <tf2_ros/buffer.h>

#include <carolo_costmap/test_support.h>

#include "dynamic_cost_layer/dynamic_cost_layer.h"

namespace {
using carolo_costmap::test_support::makeTransform;
using carolo_costmap::test_support::ObstacleInflationStack;
using carolo_costmap::test_support::Stats;
using carolo_costmap::test_support::summarize;
using carolo_costmap::test_support::thesisSource;
using Clock = std::chrono::steady_clock;

// The layers without a parameter server or subscriptions.
class BenchDynamicLayer : public dynamic_cost_layer::DynamicCostLayer {
 protected:
  void onInitialize() override {
    enabled_ = true;
    current_ = true;
    matchSize();
  }
};

// Range from (ox, oy) along angle a to the walls of a straight road corridor and two boxes.
double castRay(double ox, double oy, double a) {
  const double dx = std::cos(a), dy = std::sin(a);
  double best = std::numeric_limits<double>::infinity();
  for (double wall_y : {-2.0, 2.0}) {
    if (std::abs(dy) > 1e-9) {
      const double t = (wall_y - oy) / dy;
      if (t > 0) best = std::min(best, t);
    }
  }
  // Axis-aligned boxes [x0, x1] x [y0, y1].
  const double boxes[2][4] = {{6.0, 6.4, -0.6, -0.2}, {9.0, 9.4, 0.3, 0.7}};
  for (const auto& b : boxes) {
    double t0 = -1e9, t1 = 1e9;
    const double o[2] = {ox, oy}, d[2] = {dx, dy}, lo[2] = {b[0], b[2]}, hi[2] = {b[1], b[3]};
    bool miss = false;
    for (int k = 0; k < 2 && !miss; ++k) {
      if (std::abs(d[k]) < 1e-12) {
        miss = o[k] < lo[k] || o[k] > hi[k];
        continue;
      }
      double a0 = (lo[k] - o[k]) / d[k], a1 = (hi[k] - o[k]) / d[k];
      if (a0 > a1) std::swap(a0, a1);
      t0 = std::max(t0, a0);
      t1 = std::min(t1, a1);
    }
    if (!miss && t0 <= t1 && t0 > 0) best = std::min(best, t0);
  }
  return best;
}

sensor_msgs::LaserScan makeScan(double lx, double ly, double yaw, const ros::Time& stamp, std::mt19937& rng) {
  sensor_msgs::LaserScan scan;
  scan.header.frame_id = "hokuyo_link";
  scan.header.stamp = stamp;
  scan.angle_min = -2.0944f;
  scan.angle_increment = static_cast<float>(2 * 2.0944 / 682);
  scan.angle_max = 2.0944f;
  scan.range_min = 0.09f;
  scan.range_max = 4.0f;
  std::normal_distribution<double> noise(0.0, 0.01);
  scan.ranges.resize(683);
  for (int i = 0; i < 683; ++i) {
    const double r = castRay(lx, ly, yaw + scan.angle_min + i * scan.angle_increment);
    scan.ranges[i] = r > scan.range_max ? std::numeric_limits<float>::infinity() : static_cast<float>(r + noise(rng));
  }
  return scan;
}

sensor_msgs::PointCloud2 makeRoadCloud(const ros::Time& stamp, std::mt19937& rng) {
  sensor_msgs::PointCloud2 cloud;
  cloud.header.frame_id = "base_footprint";
  cloud.header.stamp = stamp;
  sensor_msgs::PointCloud2Modifier modifier(cloud);
  modifier.setPointCloud2FieldsByString(1, "xyz");
  modifier.resize(500);
  sensor_msgs::PointCloud2Iterator<float> ix(cloud, "x"), iy(cloud, "y"), iz(cloud, "z");
  std::uniform_real_distribution<double> along(0.2, 3.0);
  for (int i = 0; i < 500; ++i, ++ix, ++iy, ++iz) {
    *ix = static_cast<float>(along(rng));
    *iy = i % 2 == 0 ? 1.35f : -0.45f;
    *iz = 0.0f;
  }
  return cloud;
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
  ros::Time::setNow(ros::Time(1000.0));
  tf2_ros::Buffer tf(ros::Duration(30.0));
  tf.setTransform(makeTransform("base_footprint", "hokuyo_link", 0.175, 0.0, 0.136, 0.0, ros::Time(0)), "bench", true);

  auto dynamic = boost::make_shared<BenchDynamicLayer>();
  ObstacleInflationStack stack({180, 180, 0.05, -4.5, -4.5}, 0.05, 10.0, &tf, dynamic, "dynamic_layer");
  carolo_costmap::LayeredCostmap& layered = stack.layered;
  auto scan_buffer = thesisSource("scan_filtered", tf);
  auto road_buffer = thesisSource("NavPointData", tf);
  stack.obstacles->addBuffer(scan_buffer);
  stack.obstacles->addBuffer(road_buffer);

  std::mt19937 rng(5);
  std::vector<double> total_ms, update_ms;
  const int warmup = 20;
  for (int k = 0; k < iterations + warmup; ++k) {
    // 0.5 m/s along the road at the 5 Hz update rate.
    const ros::Time stamp(1000.0 + 0.2 * k);
    ros::Time::setNow(stamp);
    const double x = 0.1 * k - 2.0, y = 0.2 * std::sin(0.05 * k), yaw = 0.1 * std::cos(0.05 * k);
    tf.setTransform(makeTransform("odom", "base_footprint", x, y, 0.0, yaw, stamp), "bench");
    const sensor_msgs::LaserScan scan = makeScan(x + 0.175 * std::cos(yaw), y + 0.175 * std::sin(yaw), yaw, stamp, rng);
    const sensor_msgs::PointCloud2 road = makeRoadCloud(stamp, rng);
    const sensor_msgs::PointCloudPtr discs = makeDiscCloud(stamp, rng);

    const auto t0 = Clock::now();
    scan_buffer->bufferScan(scan, true);
    road_buffer->bufferCloud(road);
    dynamic->cloudCallback(discs);
    const auto t1 = Clock::now();
    layered.updateMap(x, y, yaw);
    const auto t2 = Clock::now();
    if (k < warmup) continue;
    update_ms.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
    total_ms.push_back(std::chrono::duration<double, std::milli>(t2 - t0).count());
  }
  // Sanity: discs and obstacles must be in the grid, or the figures measure an empty map.
  size_t known = 0, lethal = 0;
  const auto* master = layered.getCostmap();
  for (unsigned int i = 0; i < master->getSizeInCellsX() * master->getSizeInCellsY(); ++i) {
    known += master->getCharMap()[i] != carolo_costmap::NO_INFORMATION;
    lethal += master->getCharMap()[i] == carolo_costmap::LETHAL_OBSTACLE;
  }
  const Stats t = summarize(total_ms), u = summarize(update_ms);
  std::printf(
      "{\"iterations\": %d, \"known_cells\": %zu, \"lethal_cells\": %zu, "
      "\"total_ms\": {\"median\": %.4f, \"p95\": %.4f, \"max\": %.4f, \"mean\": %.4f}, "
      "\"update_ms\": {\"median\": %.4f, \"p95\": %.4f, \"max\": %.4f, \"mean\": %.4f}}\n",
      iterations, known, lethal, t.median, t.p95, t.max, t.mean, u.median, u.p95, u.max, u.mean);
  return known > 0 && lethal > 0 ? 0 : 1;
}
