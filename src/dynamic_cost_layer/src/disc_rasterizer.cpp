#include "dynamic_cost_layer/disc_rasterizer.h"

#include <algorithm>
#include <cmath>

#include <carolo_costmap/box_union.h>

namespace dynamic_cost_layer {
void CellBounds::include(int i0, int j0, int i1, int j1) {
  carolo_costmap::uniteBoxes(empty(), min_i, min_j, max_i, max_j, i0, j0, i1, j1);
}

double squaredRadiusInCells(double radius, double resolution) {
  const double cells = radius / resolution;
  return cells * cells * (1.0 + 1e-9) + 1e-9;
}

void discRowHalfWidths(double squared_radius_cells, std::vector<int>& half_widths) {
  // Offsets are integers, so d2 <= R2 <=> d2 <= floor(R2): the walk stays in exact integers.
  const long long threshold = static_cast<long long>(std::floor(std::max(squared_radius_cells, 0.0)));
  long long x = static_cast<long long>(std::sqrt(static_cast<double>(threshold)));
  while (x * x > threshold) --x;
  while ((x + 1) * (x + 1) <= threshold) ++x;
  half_widths.assign(static_cast<size_t>(x) + 1, 0);
  // Midpoint walk over the octant 0 <= y <= x; slack = threshold - (x^2 + y^2) >= 0 <=> inside.
  long long y = 0;
  long long slack = threshold - x * x;
  while (x >= y) {
    half_widths[static_cast<size_t>(y)] = static_cast<int>(x);
    long long next_slack = slack - (2 * y + 1);
    const long long x_before = x;
    while (next_slack < 0 && x >= 0) {
      next_slack += 2 * x - 1;
      --x;
    }
    // Mirror across the diagonal: the columns that left the disc at row y + 1 are the rows whose
    // half-width is y, each written once.
    for (long long k = x + 1; k <= x_before; ++k) half_widths[static_cast<size_t>(k)] = static_cast<int>(y);
    slack = next_slack;
    ++y;
  }
}

unsigned char discCost(double d2, double r2, double max_cost, double min_cost) {
  if (r2 <= 0.0) return static_cast<unsigned char>(std::lround(max_cost));
  const double cost = max_cost - d2 * (max_cost - min_cost) / r2;
  const double bounded = std::clamp(cost, std::min(min_cost, max_cost), std::max(min_cost, max_cost));
  return static_cast<unsigned char>(std::lround(bounded));
}

CellBounds DiscPainter::paint(GridView& grid, const CostDisc& disc) {
  CellBounds written;
  if (grid.cells == nullptr || grid.size_x <= 0 || grid.size_y <= 0) return written;
  const double r2 = squaredRadiusInCells(disc.radius, grid.resolution);
  discRowHalfWidths(r2, half_widths_);
  const int ci = cellIndex(disc.x, grid.origin_x, grid.resolution);
  const int cj = cellIndex(disc.y, grid.origin_y, grid.resolution);
  const int rows = static_cast<int>(half_widths_.size());
  const bool clearing = disc.isClearing();
  // Cost per cell is linear in d2, so walk it with one multiply per cell.
  const double slope = r2 > 0.0 ? (disc.max_cost - disc.min_cost) / r2 : 0.0;
  const double low = std::min(disc.min_cost, disc.max_cost);
  const double high = std::max(disc.min_cost, disc.max_cost);

  for (int k = 0; k < rows; ++k) {
    const int hw = half_widths_[static_cast<size_t>(k)];
    const int i0 = std::max(ci - hw, 0);
    const int i1 = std::min(ci + hw, grid.size_x - 1);
    if (i0 > i1) continue;
    for (int sign = 0; sign < (k == 0 ? 1 : 2); ++sign) {
      const int j = sign == 0 ? cj + k : cj - k;
      if (j < 0 || j >= grid.size_y) continue;
      unsigned char* row = grid.cells + static_cast<size_t>(j) * static_cast<size_t>(grid.size_x);
      if (clearing) {
        std::fill(row + i0, row + i1 + 1, kFreeSpace);
      } else {
        const double k2 = static_cast<double>(k) * k;
        for (int i = i0; i <= i1; ++i) {
          const double di = i - ci;
          const double cost = std::clamp(disc.max_cost - (di * di + k2) * slope, low, high);
          const auto value = static_cast<unsigned char>(cost + 0.5);
          unsigned char& cell = row[i];
          if (cell == kNoInformation || cell < value) cell = value;
        }
      }
      written.include(i0, j, i1, j);
    }
  }
  return written;
}

CellBounds DiscPainter::paintAll(GridView& grid, const std::vector<CostDisc>& discs) {
  CellBounds written;
  for (int pass = 0; pass < 2; ++pass) {
    const bool clearing_pass = pass == 1;
    for (const CostDisc& disc : discs) {
      if (disc.isClearing() != clearing_pass) continue;
      const CellBounds b = paint(grid, disc);
      if (!b.empty()) written.include(b.min_i, b.min_j, b.max_i, b.max_j);
    }
  }
  return written;
}

}  // namespace dynamic_cost_layer
