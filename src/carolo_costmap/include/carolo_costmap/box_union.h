#ifndef CAROLO_COSTMAP_BOX_UNION_H_
#define CAROLO_COSTMAP_BOX_UNION_H_

// The union of two cell boxes, for the bounds the costmap keeps of what changed (ROS-free, header-only:
// dynamic_cost_layer's ROS-free core uses it too).

#include <algorithm>

namespace carolo_costmap {

/**
 * Grows the box (min_x, min_y) .. (max_x, max_y) to cover (x0, y0) .. (x1, y1) as well; a box the caller
 * says is `empty` becomes the other one. Inclusive and half-open bounds unite the same way, so the
 * convention (and what empty means in it) stays the caller's.
 */
template <typename T>
void uniteBoxes(bool empty, T& min_x, T& min_y, T& max_x, T& max_y, T x0, T y0, T x1, T y1) {
  if (empty) {
    min_x = x0;
    min_y = y0;
    max_x = x1;
    max_y = y1;
    return;
  }
  min_x = std::min(min_x, x0);
  min_y = std::min(min_y, y0);
  max_x = std::max(max_x, x1);
  max_y = std::max(max_y, y1);
}

}  // namespace carolo_costmap

#endif  // CAROLO_COSTMAP_BOX_UNION_H_
