#ifndef CAROLO_COSTMAP_OBSTACLE_GRID_H_
#define CAROLO_COSTMAP_OBSTACLE_GRID_H_

#include <carolo_costmap/costmap_2d.h>
#include <carolo_costmap/observation.h>

namespace carolo_costmap {
/** Bounds in world coordinates (min/max x/y) that an operation grew. */
struct WorldBounds {
  double* min_x;
  double* min_y;
  double* max_x;
  double* max_y;
  void touch(double x, double y) const;
};

/**
 * Sets LETHAL_OBSTACLE in every grid cell holding a hit of obs that is no higher than
 * max_obstacle_height and closer (3D) to the sensor origin than obs.obstacle_range. Hits outside the
 * grid are ignored (never clamped onto the border). Returns the number of cells marked.
 */
unsigned int markObservation(Costmap2D& grid, const Observation& obs, double max_obstacle_height,
                             const WorldBounds& bounds);

/**
 * Sets FREE_SPACE along the Bresenham line from the sensor origin's cell towards every hit and
 * free end of obs, at most obs.raytrace_range long, clipped to the grid. A hit's own cell is not
 * cleared; the last cell of a free end or of a ray cut at the grid border is.
 * Returns false (nothing cleared) if the sensor origin is outside the grid.
 */
bool raytraceFreespace(Costmap2D& grid, const Observation& obs, const WorldBounds& bounds);

/**
 * Clips the segment from (ox, oy), inside the grid, to (wx, wy) so that its end lies inside the
 * grid; returns the clipped end in (wx, wy).
 */
void clipRayToGrid(const Costmap2D& grid, double ox, double oy, double& wx, double& wy);
}  // namespace carolo_costmap

#endif  // CAROLO_COSTMAP_OBSTACLE_GRID_H_
