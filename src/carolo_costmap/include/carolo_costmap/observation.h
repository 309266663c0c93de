#ifndef CAROLO_COSTMAP_OBSERVATION_H_
#define CAROLO_COSTMAP_OBSERVATION_H_

#include <vector>

namespace carolo_costmap {
struct ObservationPoint {
  double x;
  double y;
  double z;
};

/**
 * One sensor reading in the costmap's global frame: the sensor origin, the points that hit
 * something (marked and cleared up to) and the ends of rays without a hit (cleared up to only,
 * from inf ranges when inf_is_valid).
 */
struct Observation {
  ObservationPoint origin{0.0, 0.0, 0.0};
  std::vector<ObservationPoint> cloud;
  std::vector<ObservationPoint> free_ends;
  double obstacle_range = 2.5;
  double raytrace_range = 3.0;
};
}  // namespace carolo_costmap

#endif  // CAROLO_COSTMAP_OBSERVATION_H_
