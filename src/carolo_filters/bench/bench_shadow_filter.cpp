// Times the shadow filter on a 683-beam scan of a box scene with veils; prints one JSON object.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "carolo_filters/shadow_filter.h"

int main() {
  constexpr int kBeams = 683;
  constexpr int kRepeats = 5000;
  const double increment = 2 * 2.0943951 / (kBeams - 1);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<float> scan(kBeams);
  double depth = 2.0;
  for (int i = 0; i < kBeams; ++i) {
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
    removed = filter.apply(work, increment, 0.09, 4.0);
    micros.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(micros.begin(), micros.end());
  double sum = 0;
  for (double m : micros) sum += m;
  std::printf(
      "{\"beams\": %d, \"repeats\": %d, \"removed_per_scan\": %zu, \"mean_ms\": %.4f, \"median_ms\": %.4f, "
      "\"p95_ms\": %.4f, \"max_ms\": %.4f}\n",
      kBeams, kRepeats, removed, sum / kRepeats / 1000.0, micros[kRepeats / 2] / 1000.0,
      micros[kRepeats * 95 / 100] / 1000.0, micros.back() / 1000.0);
  return 0;
}
