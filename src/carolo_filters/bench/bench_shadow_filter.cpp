// Times the shadow filter on one scan of the robot's lidar (the robot config ROBOT_CONFIG, set by CMake)
// of a piecewise scene with veils; prints one JSON object.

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
#include "robot_lidar.h"

int main() {
  carolo_filters::test::RobotLidar lidar;
  try {
    lidar = carolo_filters::test::readRobotLidar(ROBOT_CONFIG);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_shadow_filter: %s\n", e.what());
    return 2;
  }
  const int beams = lidar.samples;
  constexpr int kRepeats = 5000;
  const double increment = lidar.increment();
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
