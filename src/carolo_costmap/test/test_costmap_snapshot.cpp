// Tests of snapshotCostmap: the copy has the grid's geometry and cells (reference: the values written
// into the grid cell by cell), is independent of later changes, reuses its buffer and waits for the
// costmap's lock.
#include <gtest/gtest.h>

#include <chrono>
#include <future>
#include <mutex>

#include <carolo_costmap/costmap_snapshot.h>

using carolo_costmap::Costmap2D;
using carolo_costmap::CostmapSnapshot;

namespace {
unsigned char pattern(unsigned int mx, unsigned int my) {
  return static_cast<unsigned char>((31 * mx + 7 * my + 3) % 256);
}

void fillPattern(Costmap2D& map) {
  for (unsigned int my = 0; my < map.getSizeInCellsY(); ++my)
    for (unsigned int mx = 0; mx < map.getSizeInCellsX(); ++mx) map.setCost(mx, my, pattern(mx, my));
}
}  // namespace

TEST(CostmapSnapshot, CopiesGeometryAndCells) {
  Costmap2D map(7, 5, 0.1, -0.35, 1.2);
  fillPattern(map);
  CostmapSnapshot snap;
  carolo_costmap::snapshotCostmap(map, snap);
  EXPECT_EQ(snap.size_x, 7u);
  EXPECT_EQ(snap.size_y, 5u);
  EXPECT_DOUBLE_EQ(snap.resolution, 0.1);
  EXPECT_DOUBLE_EQ(snap.origin_x, -0.35);
  EXPECT_DOUBLE_EQ(snap.origin_y, 1.2);
  ASSERT_EQ(snap.cells.size(), 35u);
  for (unsigned int my = 0; my < 5; ++my)
    for (unsigned int mx = 0; mx < 7; ++mx) ASSERT_EQ(snap.cells[my * 7 + mx], pattern(mx, my)) << mx << "," << my;

  // A copy, not a view: later writes to the grid do not show in it.
  map.setCost(2, 3, carolo_costmap::LETHAL_OBSTACLE);
  EXPECT_EQ(snap.cells[3 * 7 + 2], pattern(2, 3));
}

TEST(CostmapSnapshot, FollowsResizesAndEmptyGrids) {
  Costmap2D map(7, 5, 0.1, 0.0, 0.0);
  CostmapSnapshot snap;
  carolo_costmap::snapshotCostmap(map, snap);
  ASSERT_EQ(snap.cells.size(), 35u);

  map.resizeMap(3, 2, 0.25, 4.0, -1.0);
  fillPattern(map);
  carolo_costmap::snapshotCostmap(map, snap);
  EXPECT_EQ(snap.size_x, 3u);
  EXPECT_EQ(snap.size_y, 2u);
  EXPECT_DOUBLE_EQ(snap.resolution, 0.25);
  EXPECT_DOUBLE_EQ(snap.origin_x, 4.0);
  EXPECT_DOUBLE_EQ(snap.origin_y, -1.0);
  ASSERT_EQ(snap.cells.size(), 6u);
  for (unsigned int my = 0; my < 2; ++my)
    for (unsigned int mx = 0; mx < 3; ++mx) EXPECT_EQ(snap.cells[my * 3 + mx], pattern(mx, my));

  Costmap2D empty;
  carolo_costmap::snapshotCostmap(empty, snap);
  EXPECT_EQ(snap.size_x, 0u);
  EXPECT_EQ(snap.size_y, 0u);
  EXPECT_TRUE(snap.cells.empty());
}

// While another thread holds the costmap's mutex the snapshot waits, then copies what that thread wrote.
TEST(CostmapSnapshot, WaitsForTheCostmapLock) {
  Costmap2D map(4, 4, 0.05, 0.0, 0.0);
  CostmapSnapshot snap;
  std::unique_lock<Costmap2D::mutex_t> lock(*map.getMutex());
  auto done = std::async(std::launch::async, [&] { carolo_costmap::snapshotCostmap(map, snap); });
  EXPECT_EQ(done.wait_for(std::chrono::milliseconds(200)), std::future_status::timeout);
  map.setCost(1, 2, 99);
  lock.unlock();
  ASSERT_EQ(done.wait_for(std::chrono::seconds(10)), std::future_status::ready);
  ASSERT_EQ(snap.cells.size(), 16u);
  EXPECT_EQ(snap.cells[2 * 4 + 1], 99);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
