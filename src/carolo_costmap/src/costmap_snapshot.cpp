#include <carolo_costmap/costmap_snapshot.h>

#include <cstddef>
#include <mutex>

namespace carolo_costmap {
void snapshotCostmap(Costmap2D& costmap, CostmapSnapshot& snapshot) {
  std::lock_guard<Costmap2D::mutex_t> lock(*costmap.getMutex());
  snapshot.size_x = costmap.getSizeInCellsX();
  snapshot.size_y = costmap.getSizeInCellsY();
  snapshot.resolution = costmap.getResolution();
  snapshot.origin_x = costmap.getOriginX();
  snapshot.origin_y = costmap.getOriginY();
  const unsigned char* cells = costmap.getCharMap();
  snapshot.cells.assign(cells, cells + static_cast<std::size_t>(snapshot.size_x) * snapshot.size_y);
}
}  // namespace carolo_costmap
