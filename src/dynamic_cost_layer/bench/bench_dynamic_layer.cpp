// Times the dynamic layer's rasterisation: 100 discs of 1 m radius into a 9 x 9 m, 0.05 m grid.
// Prints one JSON object on stdout (read by bench_dynamic_layer.py).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "dynamic_cost_layer/cloud_validation.h"
#include "dynamic_cost_layer/disc_rasterizer.h"

using Clock = std::chrono::steady_clock;

int main() {
  using namespace dynamic_cost_layer;
  constexpr int kCells = 180;
  constexpr int kDiscs = 100;
  constexpr int kRepeats = 2000;
  std::vector<unsigned char> cells(kCells * kCells, kNoInformation);
  GridView grid{cells.data(), kCells, kCells, -4.5, -4.5, 0.05};
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> position(-4.0, 4.0);
  std::vector<CloudPoint> points;
  std::vector<NamedChannel> channels = {{kInflationRadiusChannel, {}}, {kMaxCostChannel, {}}, {kMinCostChannel, {}}};
  for (int n = 0; n < kDiscs; ++n) {
    points.push_back({position(rng), position(rng), 0.0});
    channels[0].values.push_back(1.0f);
    channels[1].values.push_back(n % 10 == 9 ? 0.0f : 150.0f);  // every tenth disc clears
    channels[2].values.push_back(20.0f);
  }
  DiscPainter painter;
  std::vector<double> micros;
  micros.reserve(kRepeats);
  for (int r = 0; r < kRepeats; ++r) {
    std::fill(cells.begin(), cells.end(), kNoInformation);
    const auto start = Clock::now();
    const CloudCheck check = checkCloud(points, channels);
    std::vector<CostDisc> discs;
    discs.reserve(check.discs.size());
    for (const SourceDisc& d : check.discs)
      discs.push_back(CostDisc{d.centre.x, d.centre.y, d.radius, d.max_cost, d.min_cost});
    const CellBounds bounds = painter.paintAll(grid, discs);
    const auto stop = Clock::now();
    micros.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
    if (bounds.empty()) return 1;  // nothing painted: the benchmark would measure nothing
  }
  std::sort(micros.begin(), micros.end());
  double sum = 0.0;
  for (double m : micros) sum += m;
  std::printf(
      "{\"discs\": %d, \"radius_m\": 1.0, \"resolution_m\": 0.05, \"grid_cells\": %d, \"repeats\": %d, "
      "\"mean_ms\": %.4f, \"median_ms\": %.4f, \"p95_ms\": %.4f, \"max_ms\": %.4f}\n",
      kDiscs, kCells * kCells, kRepeats, sum / kRepeats / 1000.0, micros[kRepeats / 2] / 1000.0,
      micros[kRepeats * 95 / 100] / 1000.0, micros.back() / 1000.0);
  return 0;
}
