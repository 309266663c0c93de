// Rasterisation of cost discs into a cost grid (no ROS): the core of the dynamic cost layer.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

namespace dynamic_cost_layer {
// The same meaning as costmap_2d's cost values; the grid cells hold these bytes.
constexpr unsigned char kFreeSpace = 0;
constexpr unsigned char kNoInformation = 255;
constexpr double kMaxWritableCost = 254.0;

// A non-owning view of a row-major cost grid: cell (i, j) is cells[j * size_x + i] and covers
// [origin_x + i * resolution, origin_x + (i + 1) * resolution) in x (likewise in y).
struct GridView {
  unsigned char* cells = nullptr;
  int size_x = 0;
  int size_y = 0;
  double origin_x = 0.0;
  double origin_y = 0.0;
  double resolution = 1.0;
};

// One disc in the grid's frame: cost max_cost at the centre falling to min_cost at the rim.
// max_cost == 0 makes it a clearing disc (every cell of it becomes free).
struct CostDisc {
  double x = 0.0;
  double y = 0.0;
  double radius = 0.0;
  double max_cost = 0.0;
  double min_cost = 0.0;
  bool isClearing() const { return max_cost == 0.0; }
};

// Inclusive cell-index bounds of what was written; empty while min_i > max_i.
struct CellBounds {
  int min_i = 1;
  int min_j = 1;
  int max_i = 0;
  int max_j = 0;
  bool empty() const { return min_i > max_i || min_j > max_j; }
  void include(int i0, int j0, int i1, int j1);
};

// Squared disc radius in cells, made robust against radii that are exact multiples of the
// resolution (0.25 / 0.05 must count as 5 cells, not 4.999...).
double squaredRadiusInCells(double radius, double resolution);

// Row half-widths of the disc of cells whose centre offset (di, dj) from the centre cell satisfies
// di^2 + dj^2 <= squared_radius_cells: row dj = +-k spans di in [-half_widths[k], half_widths[k]].
// Computed by the midpoint circle walk over one octant (an exact integer decision variable), the
// other rows come from mirroring that octant across the diagonal.
void discRowHalfWidths(double squared_radius_cells, std::vector<int>& half_widths);

// The cell containing a world coordinate (may lie outside the grid).
inline int cellIndex(double coordinate, double origin, double resolution);

// Cost of a cell at squared distance d2 (any unit) from the centre of a disc of squared radius r2
// (same unit): max - d2 * (max - min) / r2, rounded to the nearest integer.
unsigned char discCost(double d2, double r2, double max_cost, double min_cost);

class DiscPainter {
 public:
  // Paints one disc: a marking disc writes a cell only if it is unknown or cheaper than the new
  // cost; a clearing disc frees every cell. Returns the cells written (clipped to the grid).
  CellBounds paint(GridView& grid, const CostDisc& disc);

  // Paints all marking discs first, then all clearing discs, so clearing wins whatever the order.
  CellBounds paintAll(GridView& grid, const std::vector<CostDisc>& discs);

 private:
  std::vector<int> half_widths_;
};

inline int cellIndex(double coordinate, double origin, double resolution) {
  return static_cast<int>(std::floor((coordinate - origin) / resolution));
}

}  // namespace dynamic_cost_layer
