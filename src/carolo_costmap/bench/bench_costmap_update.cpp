// One update of a 9 x 9 m, 0.05 m rolling master grid with obstacle + inflation layers, fed by a full
// 683-beam scan and a 500-point road cloud through the observation buffers (tf2 transforms included).
// Prints one JSON object per configuration; bench/bench_costmap.py drives it.
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <tf2_ros/buffer.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include <carolo_costmap/test_support.h>

namespace {
using carolo_costmap::test_support::makeTransform;
using carolo_costmap::test_support::ObstacleInflationStack;
using carolo_costmap::test_support::Stats;
using carolo_costmap::test_support::summarize;
using carolo_costmap::test_support::thesisSource;
using Clock = std::chrono::steady_clock;

// CPU time of this thread: unlike wall time, not inflated when other processes preempt us.
double threadCpuMs() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

// Distance along a ray from (ox, oy) at angle a to the nearest of a few walls and boxes (world frame).
double castRay(double ox, double oy, double a) {
  struct Segment {
    double x0, y0, x1, y1;
  };
  static const std::vector<Segment> world = {
      {-20, -2.5, 20, -2.5},  {-20, 2.5, 20, 2.5},  // hall walls beside the road
      {1.5, -0.6, 1.9, -0.6}, {1.9, -0.6, 1.9, -0.2}, {1.5, -0.2, 1.9, -0.2}, {1.5, -0.6, 1.5, -0.2},  // box
      {3.2, 0.3, 3.6, 0.3},   {3.6, 0.3, 3.6, 0.7},   {3.2, 0.7, 3.6, 0.7},   {3.2, 0.3, 3.2, 0.7},    // box
  };
  const double dx = std::cos(a), dy = std::sin(a);
  double best = std::numeric_limits<double>::infinity();
  for (const auto& s : world) {
    const double ex = s.x1 - s.x0, ey = s.y1 - s.y0;
    const double denom = dx * ey - dy * ex;
    if (std::abs(denom) < 1e-12) continue;
    const double t = ((s.x0 - ox) * ey - (s.y0 - oy) * ex) / denom;
    const double u = ((s.x0 - ox) * dy - (s.y0 - oy) * dx) / denom;
    if (t > 0 && u >= 0 && u <= 1) best = std::min(best, t);
  }
  return best;
}

sensor_msgs::LaserScan makeScan(double lx, double ly, double yaw, const ros::Time& stamp, std::mt19937& rng) {
  // Hokuyo URG-04LX: 683 beams over 240 degrees, 0.02 .. 5.6 m.
  sensor_msgs::LaserScan scan;
  scan.header.frame_id = "laser";
  scan.header.stamp = stamp;
  scan.angle_min = static_cast<float>(-120.0 * M_PI / 180.0);
  scan.angle_increment = static_cast<float>(240.0 * M_PI / 180.0 / 682);
  scan.angle_max = scan.angle_min + 682 * scan.angle_increment;
  scan.range_min = 0.02f;
  scan.range_max = 5.6f;
  std::normal_distribution<double> noise(0.0, 0.01);
  scan.ranges.resize(683);
  for (int i = 0; i < 683; ++i) {
    const double r = castRay(lx, ly, yaw + scan.angle_min + i * scan.angle_increment);
    scan.ranges[i] = r > scan.range_max ? std::numeric_limits<float>::infinity() : static_cast<float>(r + noise(rng));
  }
  return scan;
}

sensor_msgs::PointCloud2 makeRoadCloud(const ros::Time& stamp, std::mt19937& rng) {
  // 500 lane-marking points in base_footprint: right, middle (dashed) and left lines ahead of the robot.
  sensor_msgs::PointCloud2 cloud;
  cloud.header.frame_id = "base_footprint";
  cloud.header.stamp = stamp;
  sensor_msgs::PointCloud2Modifier modifier(cloud);
  modifier.setPointCloud2FieldsByString(1, "xyz");
  modifier.resize(500);
  sensor_msgs::PointCloud2Iterator<float> ix(cloud, "x"), iy(cloud, "y"), iz(cloud, "z");
  std::uniform_real_distribution<double> along(0.2, 3.0), jitter(-0.01, 0.01);
  const double lines[3] = {-0.2, 0.2, 0.6};
  for (int i = 0; i < 500; ++i, ++ix, ++iy, ++iz) {
    const double x = along(rng);
    *ix = static_cast<float>(x);
    *iy = static_cast<float>(lines[i % 3] + 0.05 * std::sin(x) + jitter(rng));
    *iz = 0.0f;
  }
  return cloud;
}

void runConfiguration(const char* label, double inflation_radius, int iterations) {
  ros::Time::setNow(ros::Time(1000.0));
  tf2_ros::Buffer tf(ros::Duration(30.0));
  tf.setTransform(makeTransform("base_footprint", "laser", 0.12, 0.0, 0.18, 0.0, ros::Time(0)), "bench", true);

  ObstacleInflationStack stack({180, 180, 0.05, -4.5, -4.5}, inflation_radius, 10.0, &tf);
  carolo_costmap::LayeredCostmap& layered = stack.layered;

  // The thesis' sources: the scan and the road points, marking and clearing, 3.5 / 4.5 m.
  auto scan_buffer = thesisSource("scan_filtered", tf);
  auto road_buffer = thesisSource("NavPointData", tf);
  stack.obstacles->addBuffer(scan_buffer);
  stack.obstacles->addBuffer(road_buffer);

  std::mt19937 rng(42);
  std::vector<double> buffer_ms, update_ms, total_ms, cpu_ms;
  const int warmup = 20;
  for (int k = 0; k < iterations + warmup; ++k) {
    // The robot drives along the road at 0.5 m/s, sampled at the 5 Hz update rate, weaving slightly.
    const ros::Time stamp(1000.0 + 0.2 * k);
    ros::Time::setNow(stamp);
    const double x = 0.1 * k - 2.0, y = 0.3 * std::sin(0.05 * k), yaw = 0.15 * std::cos(0.05 * k);
    tf.setTransform(makeTransform("odom", "base_footprint", x, y, 0.0, yaw, stamp), "bench");
    const double lx = x + 0.12 * std::cos(yaw), ly = y + 0.12 * std::sin(yaw);
    const sensor_msgs::LaserScan scan = makeScan(lx, ly, yaw, stamp, rng);
    const sensor_msgs::PointCloud2 cloud = makeRoadCloud(stamp, rng);

    const double c0 = threadCpuMs();
    const auto t0 = Clock::now();
    scan_buffer->bufferScan(scan, true);
    road_buffer->bufferCloud(cloud);
    const auto t1 = Clock::now();
    layered.updateMap(x, y, yaw);
    const auto t2 = Clock::now();
    const double c1 = threadCpuMs();
    if (k < warmup) continue;
    buffer_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    update_ms.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
    total_ms.push_back(std::chrono::duration<double, std::milli>(t2 - t0).count());
    cpu_ms.push_back(c1 - c0);
  }
  // Sanity: the boxes must be in the grid, or the figures measure an empty map.
  unsigned int lethal = 0;
  const auto* master = layered.getCostmap();
  for (unsigned int i = 0; i < master->getSizeInCellsX() * master->getSizeInCellsY(); ++i)
    lethal += master->getCharMap()[i] == carolo_costmap::LETHAL_OBSTACLE;

  const Stats b = summarize(buffer_ms), u = summarize(update_ms), t = summarize(total_ms), c = summarize(cpu_ms);
  std::printf(
      "{\"config\": \"%s\", \"inflation_radius\": %.3f, \"iterations\": %d, \"lethal_cells\": %u, "
      "\"buffer_ms\": {\"median\": %.4f, \"p95\": %.4f, \"max\": %.4f, \"mean\": %.4f}, "
      "\"update_ms\": {\"median\": %.4f, \"p95\": %.4f, \"max\": %.4f, \"mean\": %.4f}, "
      "\"total_ms\": {\"median\": %.4f, \"p95\": %.4f, \"max\": %.4f, \"mean\": %.4f}, "
      "\"total_cpu_ms\": {\"median\": %.4f, \"p95\": %.4f, \"max\": %.4f, \"mean\": %.4f}}\n",
      label, inflation_radius, iterations, lethal, b.median, b.p95, b.max, b.mean, u.median, u.p95, u.max, u.mean,
      t.median, t.p95, t.max, t.mean, c.median, c.p95, c.max, c.mean);
  std::fflush(stdout);
}
}  // namespace

int main(int argc, char** argv) {
  const int iterations = argc > 1 ? std::max(10, std::atoi(argv[1])) : 500;
  ros::Time::init();
  runConfiguration("thesis (inflation 0.05 m)", 0.05, iterations);
  runConfiguration("costmap_2d default (inflation 0.55 m)", 0.55, iterations);
  return 0;
}
