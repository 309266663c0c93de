#ifndef CAROLO_COSTMAP_BENCH_SUPPORT_H_
#define CAROLO_COSTMAP_BENCH_SUPPORT_H_

// The drive scenario the C++ costmap benchmarks share (carolo_costmap's bench_costmap_update and
// dynamic_cost_layer's bench_global_costmap): a robot driving along a road at 0.5 m/s, updated at
// 5 Hz, with a simulated scan of the robot's lidar (read from the robot config,
// carolo_description/config/arlobot.yaml) of a world of wall segments and a lane-marking cloud buffered
// into an ObstacleInflationStack before every update. Header-only; the libraries do not use it. Its
// users link yaml-cpp.

#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <tf2_ros/buffer.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <carolo_costmap/cost_values.h>
#include <carolo_costmap/test_support.h>

namespace carolo_costmap {
namespace bench_support {
/** CPU time of this thread in ms: unlike wall time, not inflated when other processes preempt us. */
inline double threadCpuMs() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

/** A wall from (x0, y0) to (x1, y1) in the world (odom) frame. */
struct Segment {
  double x0, y0, x1, y1;
};

/** The four sides of the axis-aligned box [x0, x1] x [y0, y1]. */
inline std::vector<Segment> boxSides(double x0, double y0, double x1, double y1) {
  return {{x0, y0, x1, y0}, {x1, y0, x1, y1}, {x0, y1, x1, y1}, {x0, y0, x0, y1}};
}

/** Distance along the ray from (ox, oy) at angle a to the nearest segment; +inf if it hits none. */
inline double castRay(const std::vector<Segment>& world, double ox, double oy, double a) {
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

/** A scanner of `samples` beams from angle_min to angle_max, Gaussian range noise, mounted on the robot's axis. */
struct Scanner {
  std::string frame;
  int samples = 0;
  double angle_min = 0.0;    // [rad]
  double angle_max = 0.0;    // [rad]
  float range_min = 0.0f;    // [m]
  float range_max = 0.0f;    // [m]
  double noise_sigma = 0.0;  // [m], standard deviation of the range noise
  double mount_x = 0.0;      // in base_footprint, on the robot's axis
  double mount_z = 0.0;
};

/**
 * The number at `section`.`key` of the robot config `file`; throws std::runtime_error naming file and key
 * if it is missing or not a number.
 */
template <typename T>
T robotConfigValue(const YAML::Node& config, const std::string& file, const std::string& section,
                   const std::string& key) {
  const std::string name = section + "." + key;
  const YAML::Node value = config[section] ? config[section][key] : YAML::Node();
  if (!value) throw std::runtime_error("robot config " + file + ": missing key " + name);
  try {
    return value.as<T>();
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("robot config " + file + ": key " + name + " is not a number: " + e.what());
  }
}

/** The robot config `file` parsed; throws std::runtime_error naming the file if it cannot be read. */
inline YAML::Node loadRobotConfig(const std::string& file) {
  try {
    return YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("robot config " + file + ": cannot be read: " + e.what());
  }
}

/**
 * The robot's lidar as the robot config `file` describes it (section lidar; the mounting from geometry:
 * hokuyo_link at lidar_x, lidar_z in base_link, base_link base_z above base_footprint).
 */
inline Scanner robotScanner(const std::string& file) {
  const YAML::Node config = loadRobotConfig(file);
  Scanner scanner;
  scanner.frame = "hokuyo_link";  // the URDF's name of the lidar's link
  scanner.samples = robotConfigValue<int>(config, file, "lidar", "samples");
  scanner.angle_min = robotConfigValue<double>(config, file, "lidar", "angle_min");
  scanner.angle_max = robotConfigValue<double>(config, file, "lidar", "angle_max");
  scanner.range_min = robotConfigValue<float>(config, file, "lidar", "range_min");
  scanner.range_max = robotConfigValue<float>(config, file, "lidar", "range_max");
  scanner.noise_sigma = robotConfigValue<double>(config, file, "lidar", "noise_sigma");
  scanner.mount_x = robotConfigValue<double>(config, file, "geometry", "lidar_x");
  scanner.mount_z = robotConfigValue<double>(config, file, "geometry", "base_z") +
                    robotConfigValue<double>(config, file, "geometry", "lidar_z");
  if (scanner.samples < 2 || !(scanner.angle_max > scanner.angle_min) || !(scanner.range_max > scanner.range_min) ||
      !(scanner.noise_sigma >= 0.0))
    throw std::runtime_error("robot config " + file +
                             ": lidar needs samples >= 2, angle_max > angle_min, range_max > range_min and "
                             "noise_sigma >= 0");
  return scanner;
}

/** The scan the scanner at (lx, ly, yaw) in the world sees; beams beyond range_max are +inf. */
inline sensor_msgs::LaserScan simulateScan(const Scanner& scanner, const std::vector<Segment>& world, double lx,
                                           double ly, double yaw, const ros::Time& stamp, std::mt19937& rng) {
  sensor_msgs::LaserScan scan;
  scan.header.frame_id = scanner.frame;
  scan.header.stamp = stamp;
  scan.angle_min = static_cast<float>(scanner.angle_min);
  scan.angle_increment = static_cast<float>((scanner.angle_max - scanner.angle_min) / (scanner.samples - 1));
  scan.angle_max = scan.angle_min + (scanner.samples - 1) * scan.angle_increment;
  scan.range_min = scanner.range_min;
  scan.range_max = scanner.range_max;
  std::normal_distribution<double> noise(0.0, 1.0);  // scaled: noise_sigma may be 0
  scan.ranges.resize(scanner.samples);
  for (int i = 0; i < scanner.samples; ++i) {
    const double r = castRay(world, lx, ly, yaw + scan.angle_min + i * scan.angle_increment);
    scan.ranges[i] = r > scan.range_max ? std::numeric_limits<float>::infinity()
                                        : static_cast<float>(r + scanner.noise_sigma * noise(rng));
  }
  return scan;
}

/** Lane-marking points in base_footprint, 0.2 .. 3 m ahead, spread round-robin over the lines. */
struct RoadMarkings {
  std::vector<double> line_offsets;  // lateral position of each line [m]
  double wave_amplitude = 0.0;       // the lines bend by wave_amplitude * sin(x)
  double jitter = 0.0;               // uniform lateral noise in [-jitter, jitter]
};

inline sensor_msgs::PointCloud2 makeRoadCloud(const RoadMarkings& road, int points, const ros::Time& stamp,
                                              std::mt19937& rng) {
  sensor_msgs::PointCloud2 cloud;
  cloud.header.frame_id = "base_footprint";
  cloud.header.stamp = stamp;
  sensor_msgs::PointCloud2Modifier modifier(cloud);
  modifier.setPointCloud2FieldsByString(1, "xyz");
  modifier.resize(points);
  sensor_msgs::PointCloud2Iterator<float> ix(cloud, "x"), iy(cloud, "y"), iz(cloud, "z");
  std::uniform_real_distribution<double> along(0.2, 3.0), jitter(-road.jitter, road.jitter);
  for (int i = 0; i < points; ++i, ++ix, ++iy, ++iz) {
    const double x = along(rng);
    const double noise = road.jitter > 0.0 ? jitter(rng) : 0.0;
    *ix = static_cast<float>(x);
    *iy =
        static_cast<float>(road.line_offsets[i % road.line_offsets.size()] + road.wave_amplitude * std::sin(x) + noise);
    *iz = 0.0f;
  }
  return cloud;
}

/** What the robot sees and how it weaves while it drives along +x. */
struct DriveScenario {
  Scanner scanner;
  std::vector<Segment> world;
  RoadMarkings road;
  double weave_amplitude = 0.0;  // lateral [m]
  double yaw_amplitude = 0.0;    // [rad]
};

/** Per-update figures after the warm-up (ms) and what the final master grid holds. */
struct DriveResult {
  std::vector<double> buffer_ms, update_ms, total_ms, cpu_ms;  // total = buffering + updateMap; cpu: the same
  int scan_beams = 0;                                          // beams of each simulated scan
  unsigned int known_cells = 0;
  unsigned int lethal_cells = 0;
};

/**
 * Makes input for one more source at this stamp (drawing from rng after the scan and the road cloud)
 * and returns what buffers it, which is timed with the scan and the road cloud.
 */
using ExtraInput = std::function<std::function<void()>(const ros::Time& stamp, std::mt19937& rng)>;

/**
 * Drives warmup + iterations updates of 0.2 s (ROS time from 1000 s): adds the scan ("scan_filtered")
 * and road ("NavPointData") sources of the thesis to the stack's obstacle layer, publishes the
 * odom -> base_footprint -> scanner transforms into tf and times buffering plus LayeredCostmap::updateMap.
 */
inline DriveResult driveAlongRoad(test_support::ObstacleInflationStack& stack, tf2_ros::Buffer& tf,
                                  const DriveScenario& scenario, int iterations, unsigned int seed,
                                  const ExtraInput& extra_input = nullptr) {
  using Clock = std::chrono::steady_clock;
  const auto ms = [](Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); };
  const Scanner& scanner = scenario.scanner;
  tf.setTransform(test_support::makeTransform("base_footprint", scanner.frame, scanner.mount_x, 0.0, scanner.mount_z,
                                              0.0, ros::Time(0)),
                  "bench", true);
  auto scan_buffer = test_support::thesisSource("scan_filtered", tf);
  auto road_buffer = test_support::thesisSource("NavPointData", tf);
  stack.obstacles->addBuffer(scan_buffer);
  stack.obstacles->addBuffer(road_buffer);

  std::mt19937 rng(seed);
  DriveResult result;
  result.scan_beams = scanner.samples;
  const int warmup = 20;
  for (int k = 0; k < iterations + warmup; ++k) {
    const ros::Time stamp(1000.0 + 0.2 * k);
    ros::Time::setNow(stamp);
    const double x = 0.1 * k - 2.0;
    const double y = scenario.weave_amplitude * std::sin(0.05 * k);
    const double yaw = scenario.yaw_amplitude * std::cos(0.05 * k);
    tf.setTransform(test_support::makeTransform("odom", "base_footprint", x, y, 0.0, yaw, stamp), "bench");
    const sensor_msgs::LaserScan scan = simulateScan(scanner, scenario.world, x + scanner.mount_x * std::cos(yaw),
                                                     y + scanner.mount_x * std::sin(yaw), yaw, stamp, rng);
    const sensor_msgs::PointCloud2 road = makeRoadCloud(scenario.road, 500, stamp, rng);
    const std::function<void()> buffer_extra = extra_input ? extra_input(stamp, rng) : nullptr;

    const double c0 = threadCpuMs();
    const auto t0 = Clock::now();
    scan_buffer->bufferScan(scan, true);
    road_buffer->bufferCloud(road);
    if (buffer_extra) buffer_extra();
    const auto t1 = Clock::now();
    stack.layered.updateMap(x, y, yaw);
    const auto t2 = Clock::now();
    const double c1 = threadCpuMs();
    if (k < warmup) continue;
    result.buffer_ms.push_back(ms(t1 - t0));
    result.update_ms.push_back(ms(t2 - t1));
    result.total_ms.push_back(ms(t2 - t0));
    result.cpu_ms.push_back(c1 - c0);
  }
  const Costmap2D& master = *stack.layered.getCostmap();
  for (unsigned int i = 0; i < master.getSizeInCellsX() * master.getSizeInCellsY(); ++i) {
    result.known_cells += master.getCharMap()[i] != NO_INFORMATION;
    result.lethal_cells += master.getCharMap()[i] == LETHAL_OBSTACLE;
  }
  return result;
}

/** The JSON fields of a DriveResult's scan size, timings and cell counts (without braces), for one printed object. */
inline std::string driveResultJson(const DriveResult& r) {
  const auto stats = [](const char* name, const std::vector<double>& sample) {
    const test_support::Stats s = test_support::summarize(sample);
    char text[160];
    std::snprintf(text, sizeof(text), "\"%s\": {\"median\": %.4f, \"p95\": %.4f, \"max\": %.4f, \"mean\": %.4f}", name,
                  s.median, s.p95, s.max, s.mean);
    return std::string(text);
  };
  return "\"scan_beams\": " + std::to_string(r.scan_beams) + ", \"known_cells\": " + std::to_string(r.known_cells) +
         ", \"lethal_cells\": " + std::to_string(r.lethal_cells) + ", " + stats("buffer_ms", r.buffer_ms) + ", " +
         stats("update_ms", r.update_ms) + ", " + stats("total_ms", r.total_ms) + ", " +
         stats("total_cpu_ms", r.cpu_ms);
}
}  // namespace bench_support
}  // namespace carolo_costmap

#endif  // CAROLO_COSTMAP_BENCH_SUPPORT_H_
