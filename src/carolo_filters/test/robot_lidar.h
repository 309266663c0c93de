// The robot's lidar as the robot config describes it, for the gtest and the benchmark (both build scans
// for it). Header-only and not installed: it needs yaml-cpp, which the library does not.
#ifndef CAROLO_FILTERS_TEST_ROBOT_LIDAR_H_
#define CAROLO_FILTERS_TEST_ROBOT_LIDAR_H_

#include <yaml-cpp/yaml.h>

#include <stdexcept>
#include <string>

namespace carolo_filters {
namespace test {

/** The robot's lidar: what the filter sees of it. */
struct RobotLidar {
  int samples;
  double angle_min, angle_max;  // [rad]
  double range_min, range_max;  // [m]

  double increment() const { return (angle_max - angle_min) / (samples - 1); }  // [rad]
};

/** lidar.<key> of the robot config `file`; throws naming file and key if it is missing or not a number. */
template <typename T>
T lidarValue(const YAML::Node& config, const std::string& file, const std::string& key) {
  const YAML::Node value = config["lidar"] ? config["lidar"][key] : YAML::Node();
  if (!value) throw std::runtime_error("robot config " + file + ": missing key lidar." + key);
  try {
    return value.as<T>();
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("robot config " + file + ": key lidar." + key + " is not a number: " + e.what());
  }
}

/** The lidar of the robot config `file`; throws naming the file (and key) if it cannot be used. */
inline RobotLidar readRobotLidar(const std::string& file) {
  YAML::Node config;
  try {
    config = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("robot config " + file + ": cannot be read: " + e.what());
  }
  const RobotLidar lidar{lidarValue<int>(config, file, "samples"), lidarValue<double>(config, file, "angle_min"),
                         lidarValue<double>(config, file, "angle_max"), lidarValue<double>(config, file, "range_min"),
                         lidarValue<double>(config, file, "range_max")};
  if (lidar.samples < 2 || !(lidar.angle_max > lidar.angle_min))
    throw std::runtime_error("robot config " + file + ": lidar needs samples >= 2 and angle_max > angle_min");
  return lidar;
}

}  // namespace test
}  // namespace carolo_filters

#endif  // CAROLO_FILTERS_TEST_ROBOT_LIDAR_H_
