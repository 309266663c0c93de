// A read-only view of a 2-D cost grid (costmap_2d's cost values and cell geometry), so the planner
// cores can be built and tested without ROS and without the costmap package.
#pragma once

#include <cmath>
#include <cstdint>

namespace carolo_nav_core {

constexpr uint8_t kFreeSpace = 0;
constexpr uint8_t kInscribedInflatedObstacle = 253;
constexpr uint8_t kLethalObstacle = 254;
constexpr uint8_t kNoInformation = 255;

struct CostGridView {
  int width = 0;          // cells along x
  int height = 0;         // cells along y
  double resolution = 0;  // metres per cell
  double origin_x = 0;    // world coordinate of the lower-left corner of cell (0, 0)
  double origin_y = 0;
  const uint8_t* costs = nullptr;  // row-major, index = y * width + x

  bool valid() const { return width > 0 && height > 0 && resolution > 0 && costs != nullptr; }
  bool inBounds(int mx, int my) const { return mx >= 0 && my >= 0 && mx < width && my < height; }
  int index(int mx, int my) const { return my * width + mx; }
  uint8_t cost(int mx, int my) const { return costs[index(mx, my)]; }

  // Cell containing (wx, wy); false (with the unclamped cell in mx, my) when outside the grid.
  bool worldToMap(double wx, double wy, int& mx, int& my) const {
    mx = static_cast<int>(std::floor((wx - origin_x) / resolution));
    my = static_cast<int>(std::floor((wy - origin_y) / resolution));
    return inBounds(mx, my);
  }
  // Centre of cell (mx, my).
  void mapToWorld(int mx, int my, double& wx, double& wy) const {
    wx = origin_x + (mx + 0.5) * resolution;
    wy = origin_y + (my + 0.5) * resolution;
  }
};

}  // namespace carolo_nav_core
