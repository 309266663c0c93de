// Times the shadow filter on one scan of the robot's lidar (the robot config ROBOT_CONFIG, set by CMake)
// of a piecewise scene with veils; prints one JSON object.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "carolo_filters/shadow_filter.h"

namespace {
/** The robot's lidar: what the filter sees of it. */
struct Lidar {
  int samples;
  double angle_min, angle_max;  // [rad]
  double range_min, range_max;  // [m]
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

Lidar robotLidar(const std::string& file) {
  YAML::Node config;
  try {
    config = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("robot config " + file + ": cannot be read: " + e.what());
  }
  const Lidar lidar{lidarValue<int>(config, file, "samples"), lidarValue<double>(config, file, "angle_min"),
                    lidarValue<double>(config, file, "angle_max"), lidarValue<double>(config, file, "range_min"),
                    lidarValue<double>(config, file, "range_max")};
  if (lidar.samples < 2 || !(lidar.angle_max > lidar.angle_min))
    throw std::runtime_error("robot config " + file + ": lidar needs samples >= 2 and angle_max > angle_min");
  return lidar;
}
}  // namespace

int main() {
  Lidar lidar;
  try {
    lidar = robotLidar(ROBOT_CONFIG);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_shadow_filter: %s\n", e.what());
    return 2;
  }
  const int beams = lidar.samples;
  constexpr int kRepeats = 5000;
  const double increment = (lidar.angle_max - lidar.angle_min) / (beams - 1);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<float> scan(beams);
  double depth = 2.0;
  for (int i = 0; i < beams; ++i) {
    if (uniform(rng) < 0.03) depth = 0.3 + 3.5 * uniform(rng);
    scan[i] = static_cast<float>(uniform(rng) < 0.02 ? depth + 1.0 * uniform(rng) : depth + 0.01 * uniform(rng));
  }
  carolo_filters::ShadowFilter filter{carolo_filters::ShadowFilterParams{}};
  std::vector<double> micros;
  std::vector<float> work;
  size_t removed = 0;
  for (int r = 0; r < kRepeats; ++r) {
    work = scan;
    const auto start = std::chrono::steady_clock::now();
    removed = filter.apply(work, increment, lidar.range_min, lidar.range_max);
    micros.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(micros.begin(), micros.end());
  double sum = 0;
  for (double m : micros) sum += m;
  std::printf(
      "{\"beams\": %d, \"repeats\": %d, \"removed_per_scan\": %zu, \"mean_ms\": %.4f, \"median_ms\": %.4f, "
      "\"p95_ms\": %.4f, \"max_ms\": %.4f}\n",
      beams, kRepeats, removed, sum / kRepeats / 1000.0, micros[kRepeats / 2] / 1000.0,
      micros[kRepeats * 95 / 100] / 1000.0, micros.back() / 1000.0);
  return 0;
}
