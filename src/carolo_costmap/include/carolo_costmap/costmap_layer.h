#ifndef CAROLO_COSTMAP_COSTMAP_LAYER_H_
#define CAROLO_COSTMAP_COSTMAP_LAYER_H_

#include <carolo_costmap/costmap_2d.h>
#include <carolo_costmap/layer.h>
#include <carolo_costmap/layered_costmap.h>

namespace carolo_costmap {
/**
 * A layer that keeps its own Costmap2D, the size, resolution and origin of the master grid
 * (matchSize), and combines it into the master grid with one of the update helpers.
 */
class CostmapLayer : public Layer, public Costmap2D {
 public:
  CostmapLayer()
      : has_extra_bounds_(false), extra_min_x_(1e6), extra_max_x_(-1e6), extra_min_y_(1e6), extra_max_y_(-1e6) {}

  bool isDiscretized() { return true; }

  void matchSize() override;

  /** Resets cells [start_x, end_x) × [start_y, end_y) to the default value (or everything outside it). */
  virtual void clearArea(int start_x, int start_y, int end_x, int end_y, bool invert_area = false);

  /** Adds a world-coordinate box to the bounds the next updateBounds reports (see useExtraBounds). */
  void addExtraBounds(double mx0, double my0, double mx1, double my1);

 protected:
  /** master = this layer's cost for every cell in the window, unknown included. */
  void updateWithTrueOverwrite(Costmap2D& master_grid, int min_i, int min_j, int max_i, int max_j);
  /** master = this layer's cost for every cell in the window that is not NO_INFORMATION here. */
  void updateWithOverwrite(Costmap2D& master_grid, int min_i, int min_j, int max_i, int max_j);
  /** master = max(master, this) where this is known; an unknown master cell takes this layer's value. */
  void updateWithMax(Costmap2D& master_grid, int min_i, int min_j, int max_i, int max_j);
  /** master = min(master + this, INSCRIBED - 1) where this is known; unknown master takes this value. */
  void updateWithAddition(Costmap2D& master_grid, int min_i, int min_j, int max_i, int max_j);

  /** Grows the bounds so that they include (x, y). */
  void touch(double x, double y, double* min_x, double* min_y, double* max_x, double* max_y);

  /** Merges the extra bounds added since the last call into the given bounds, then forgets them. */
  void useExtraBounds(double* min_x, double* min_y, double* max_x, double* max_y);

  bool has_extra_bounds_;

 private:
  double extra_min_x_, extra_max_x_, extra_min_y_, extra_max_y_;
};
}  // namespace carolo_costmap

#endif  // CAROLO_COSTMAP_COSTMAP_LAYER_H_
