#ifndef CAROLO_COSTMAP_COST_VALUES_H_
#define CAROLO_COSTMAP_COST_VALUES_H_

namespace carolo_costmap {
// Same values as costmap_2d so planners written against costmap_2d read our grids unchanged.
static const unsigned char NO_INFORMATION = 255;
static const unsigned char LETHAL_OBSTACLE = 254;
static const unsigned char INSCRIBED_INFLATED_OBSTACLE = 253;
static const unsigned char FREE_SPACE = 0;
}  // namespace carolo_costmap

#endif  // CAROLO_COSTMAP_COST_VALUES_H_
