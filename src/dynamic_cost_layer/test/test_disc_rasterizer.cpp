// The midpoint-circle fill against a brute-force distance test, and the cost/write rules.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "dynamic_cost_layer/disc_rasterizer.h"

using dynamic_cost_layer::CellBounds;
using dynamic_cost_layer::CostDisc;
using dynamic_cost_layer::DiscPainter;
using dynamic_cost_layer::GridView;
using dynamic_cost_layer::kNoInformation;

namespace {
constexpr double kResolution = 0.05;

struct TestGrid {
  // Guard bytes on both sides catch writes outside the grid.
  static constexpr int kGuard = 4096;
  std::vector<unsigned char> storage;
  GridView view;
  TestGrid(int size_x, int size_y, double origin_x, double origin_y, unsigned char fill = kNoInformation)
      : storage(static_cast<size_t>(size_x) * size_y + 2 * kGuard, fill) {
    std::fill(storage.begin(), storage.begin() + kGuard, 77);
    std::fill(storage.end() - kGuard, storage.end(), 77);
    view = GridView{storage.data() + kGuard, size_x, size_y, origin_x, origin_y, kResolution};
  }
  unsigned char at(int i, int j) const { return view.cells[static_cast<size_t>(j) * view.size_x + i]; }
  bool guardsIntact() const {
    for (int n = 0; n < kGuard; ++n)
      if (storage[n] != 77 || storage[storage.size() - 1 - n] != 77) return false;
    return true;
  }
};

// The reference: the centre cell is the one containing the disc centre; a cell belongs to the disc
// when the distance between the two cell centres is at most the radius.
int centreCell(double coordinate, double origin) {
  return static_cast<int>(std::floor((coordinate - origin) / kResolution));
}

bool inDisc(int i, int j, int ci, int cj, double radius) {
  return std::hypot(static_cast<double>(i - ci), static_cast<double>(j - cj)) * kResolution <= radius + 1e-9;
}

double exactCost(int i, int j, int ci, int cj, const CostDisc& disc) {
  const double dx = (i - ci) * kResolution;
  const double dy = (j - cj) * kResolution;
  const double d = std::sqrt(dx * dx + dy * dy);
  if (disc.radius <= 0.0) return disc.max_cost;
  return disc.max_cost - (d * d) * (disc.max_cost - disc.min_cost) / (disc.radius * disc.radius);
}
}  // namespace

TEST(DiscRowHalfWidths, MatchBruteForceForEverySquaredRadius) {
  std::vector<int> half_widths;
  for (long long threshold = 0; threshold <= 1700; ++threshold) {
    dynamic_cost_layer::discRowHalfWidths(static_cast<double>(threshold) + 0.25, half_widths);
    int rows = 0;
    while (static_cast<long long>(rows) * rows <= threshold) ++rows;
    ASSERT_EQ(static_cast<int>(half_widths.size()), rows) << "threshold " << threshold;
    for (int k = 0; k < rows; ++k) {
      int widest = 0;
      while (static_cast<long long>(widest + 1) * (widest + 1) + static_cast<long long>(k) * k <= threshold) ++widest;
      ASSERT_EQ(half_widths[k], widest) << "threshold " << threshold << " row " << k;
    }
  }
}

TEST(DiscPainter, FillEqualsBruteForceForRadiiOneToFortyCellsOffGrid) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> within_cell(0.0, kResolution);
  DiscPainter painter;
  for (int radius_cells = 1; radius_cells <= 40; ++radius_cells) {
    for (int variant = 0; variant < 3; ++variant) {
      // Integer radii hit cells exactly on the rim; the fractional variants test everything between.
      const double radius = (radius_cells + (variant == 0 ? 0.0 : variant == 1 ? 0.37 : -0.5)) * kResolution;
      TestGrid grid(100, 90, -2.0, -1.7);
      const double cx = -2.0 + 50 * kResolution + within_cell(rng);
      const double cy = -1.7 + 45 * kResolution + within_cell(rng);
      const CostDisc disc{cx, cy, radius, 200.0, 40.0};
      const CellBounds bounds = painter.paint(grid.view, disc);
      const int ci = centreCell(cx, -2.0);
      const int cj = centreCell(cy, -1.7);
      CellBounds expected_bounds;
      for (int j = 0; j < 90; ++j) {
        for (int i = 0; i < 100; ++i) {
          const bool expected = inDisc(i, j, ci, cj, radius);
          ASSERT_EQ(grid.at(i, j) != kNoInformation, expected)
              << "radius " << radius << " cell " << i << "," << j << " centre " << ci << "," << cj;
          if (expected) {
            expected_bounds.include(i, j, i, j);
            ASSERT_NEAR(grid.at(i, j), exactCost(i, j, ci, cj, disc), 0.5 + 1e-6);
          }
        }
      }
      EXPECT_EQ(bounds.min_i, expected_bounds.min_i);
      EXPECT_EQ(bounds.max_i, expected_bounds.max_i);
      EXPECT_EQ(bounds.min_j, expected_bounds.min_j);
      EXPECT_EQ(bounds.max_j, expected_bounds.max_j);
      ASSERT_TRUE(grid.guardsIntact());
    }
  }
}

TEST(DiscPainter, ClipsDiscsThatLeaveTheGrid) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> position(-1.5, 3.5);
  std::uniform_real_distribution<double> radius_draw(0.0, 1.6);
  DiscPainter painter;
  for (int trial = 0; trial < 200; ++trial) {
    TestGrid grid(40, 30, 0.0, 0.0);
    const CostDisc disc{position(rng), position(rng), radius_draw(rng), 120.0, 10.0};
    painter.paint(grid.view, disc);
    ASSERT_TRUE(grid.guardsIntact()) << "trial " << trial;
    const int ci = centreCell(disc.x, 0.0);
    const int cj = centreCell(disc.y, 0.0);
    for (int j = 0; j < 30; ++j)
      for (int i = 0; i < 40; ++i)
        ASSERT_EQ(grid.at(i, j) != kNoInformation, inDisc(i, j, ci, cj, disc.radius)) << "trial " << trial;
  }
}

TEST(DiscPainter, ZeroRadiusMarksOnlyTheCentreCellAtMaxCost) {
  TestGrid grid(10, 10, 0.0, 0.0);
  DiscPainter painter;
  painter.paint(grid.view, CostDisc{0.26, 0.13, 0.0, 90.0, 10.0});
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 10; ++i) EXPECT_EQ(grid.at(i, j), (i == 5 && j == 2) ? 90 : kNoInformation);
}

TEST(DiscPainter, HigherCostWinsWhateverTheOrder) {
  const CostDisc a{1.0, 1.0, 0.6, 100.0, 60.0};
  const CostDisc b{1.4, 1.1, 0.8, 220.0, 20.0};
  TestGrid ab(50, 50, 0.0, 0.0);
  TestGrid ba(50, 50, 0.0, 0.0);
  DiscPainter painter;
  painter.paint(ab.view, a);
  painter.paint(ab.view, b);
  painter.paint(ba.view, b);
  painter.paint(ba.view, a);
  TestGrid only_a(50, 50, 0.0, 0.0);
  TestGrid only_b(50, 50, 0.0, 0.0);
  painter.paint(only_a.view, a);
  painter.paint(only_b.view, b);
  int overlap = 0;
  for (int j = 0; j < 50; ++j) {
    for (int i = 0; i < 50; ++i) {
      ASSERT_EQ(ab.at(i, j), ba.at(i, j));
      const unsigned char ca = only_a.at(i, j);
      const unsigned char cb = only_b.at(i, j);
      unsigned char expected = kNoInformation;
      if (ca != kNoInformation && cb != kNoInformation) {
        expected = std::max(ca, cb);
        ++overlap;
      } else if (ca != kNoInformation)
        expected = ca;
      else if (cb != kNoInformation)
        expected = cb;
      ASSERT_EQ(ab.at(i, j), expected);
    }
  }
  EXPECT_GT(overlap, 100);
}

TEST(DiscPainter, KnownCheaperCellsAreRaisedAndDearerCellsKept) {
  TestGrid low(30, 30, 0.0, 0.0, 30);
  TestGrid high(30, 30, 0.0, 0.0, 250);
  const CostDisc disc{0.75, 0.75, 0.5, 150.0, 20.0};
  DiscPainter painter;
  painter.paint(low.view, disc);
  painter.paint(high.view, disc);
  const int c = centreCell(0.75, 0.0);
  for (int j = 0; j < 30; ++j) {
    for (int i = 0; i < 30; ++i) {
      EXPECT_EQ(high.at(i, j), 250);
      const double expected = inDisc(i, j, c, c, 0.5) ? std::max(30.0, exactCost(i, j, c, c, disc)) : 30.0;
      EXPECT_NEAR(low.at(i, j), expected, 0.5 + 1e-6);
    }
  }
}

TEST(DiscPainter, ClearingDiscsWinOverEverythingInTheCloud) {
  TestGrid grid(60, 60, 0.0, 0.0, 200);
  const CostDisc clear{1.5, 1.5, 0.5, 0.0, 0.0};
  const CostDisc mark_after{1.6, 1.5, 0.9, 254.0, 100.0};
  const CostDisc mark_before{1.2, 1.4, 0.7, 180.0, 90.0};
  DiscPainter painter;
  painter.paintAll(grid.view, {mark_before, clear, mark_after});
  const int c = centreCell(1.5, 0.0);
  TestGrid marks_only(60, 60, 0.0, 0.0, 200);
  painter.paintAll(marks_only.view, {mark_before, mark_after});
  for (int j = 0; j < 60; ++j)
    for (int i = 0; i < 60; ++i)
      ASSERT_EQ(grid.at(i, j), inDisc(i, j, c, c, 0.5) ? 0 : marks_only.at(i, j)) << i << "," << j;
}

TEST(DiscCost, FollowsTheQuadraticFormula) {
  EXPECT_EQ(dynamic_cost_layer::discCost(0.0, 4.0, 150.0, 20.0), 150);
  EXPECT_EQ(dynamic_cost_layer::discCost(4.0, 4.0, 150.0, 20.0), 20);
  EXPECT_EQ(dynamic_cost_layer::discCost(1.0, 4.0, 150.0, 20.0), 118);  // 150 - 130/4 = 117.5
  EXPECT_EQ(dynamic_cost_layer::discCost(2.0, 4.0, 250.0, 100.0), 175);
}
