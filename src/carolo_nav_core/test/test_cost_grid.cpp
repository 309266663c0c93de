#include <gtest/gtest.h>

#include <vector>

#include "carolo_nav_core/cost_grid.h"

using carolo_nav_core::CostGridView;

TEST(CostGridView, WorldToMapInvertsMapToWorld) {
  std::vector<uint8_t> cells(7 * 5, 0);
  CostGridView grid{7, 5, 0.05, -1.3, 2.2, cells.data()};
  for (int my = 0; my < grid.height; ++my) {
    for (int mx = 0; mx < grid.width; ++mx) {
      double wx, wy;
      grid.mapToWorld(mx, my, wx, wy);
      int rx, ry;
      ASSERT_TRUE(grid.worldToMap(wx, wy, rx, ry));
      EXPECT_EQ(rx, mx);
      EXPECT_EQ(ry, my);
    }
  }
}

TEST(CostGridView, OutsidePointsAreRejected) {
  std::vector<uint8_t> cells(4 * 4, 0);
  CostGridView grid{4, 4, 0.5, 0.0, 0.0, cells.data()};
  int mx, my;
  EXPECT_FALSE(grid.worldToMap(-0.01, 1.0, mx, my));
  EXPECT_EQ(mx, -1);
  EXPECT_FALSE(grid.worldToMap(1.0, 2.0, mx, my));  // the upper edge belongs to the next (missing) row
  EXPECT_EQ(my, 4);
  EXPECT_TRUE(grid.worldToMap(1.99, 1.99, mx, my));
  EXPECT_EQ(mx, 3);
}
