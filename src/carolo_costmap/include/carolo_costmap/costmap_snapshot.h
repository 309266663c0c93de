#ifndef CAROLO_COSTMAP_COSTMAP_SNAPSHOT_H_
#define CAROLO_COSTMAP_COSTMAP_SNAPSHOT_H_

#include <vector>

#include <carolo_costmap/costmap_2d.h>

namespace carolo_costmap {
/** A copy of a Costmap2D's geometry and cells, for planning without holding the costmap's lock. */
struct CostmapSnapshot {
  unsigned int size_x = 0;  // cells along x
  unsigned int size_y = 0;  // cells along y
  double resolution = 0.0;  // metres per cell
  double origin_x = 0.0;    // global-frame corner of cell (0, 0)
  double origin_y = 0.0;
  std::vector<unsigned char> cells;  // row-major, index = my * size_x + mx
};

/**
 * Copies the geometry and the cells of `costmap` into `snapshot` while holding the costmap's mutex, so
 * the costmap's update thread is held up only for the copy. Reuses the storage of snapshot.cells.
 */
void snapshotCostmap(Costmap2D& costmap, CostmapSnapshot& snapshot);
}  // namespace carolo_costmap

#endif  // CAROLO_COSTMAP_COSTMAP_SNAPSHOT_H_
