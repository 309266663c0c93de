#ifndef CAROLO_COSTMAP_COSTMAP_2D_H_
#define CAROLO_COSTMAP_COSTMAP_2D_H_

#include <geometry_msgs/Point.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <vector>

#include <carolo_costmap/cost_values.h>

namespace carolo_costmap {
struct MapLocation {
  unsigned int x;
  unsigned int y;
};

/**
 * A 2D grid of unsigned char costs, row-major (index = my * size_x + mx), with its cell (0, 0)
 * lower-left corner at (origin_x, origin_y) in the global frame. The accessor names follow
 * costmap_2d::Costmap2D. Knows nothing of ROS beyond the geometry_msgs::Point struct.
 */
class Costmap2D {
 public:
  typedef std::recursive_mutex mutex_t;

  Costmap2D(unsigned int cells_size_x, unsigned int cells_size_y, double resolution, double origin_x, double origin_y,
            unsigned char default_value = 0);
  Costmap2D();
  Costmap2D(const Costmap2D& map);
  Costmap2D& operator=(const Costmap2D& map);
  virtual ~Costmap2D();

  /** Copies the window [win_origin, win_origin + win_size) of `map` (world coordinates) into this
   * grid, which takes that window's size, resolution and origin. False if the window leaves `map`. */
  bool copyCostmapWindow(const Costmap2D& map, double win_origin_x, double win_origin_y, double win_size_x,
                         double win_size_y);

  unsigned char getCost(unsigned int mx, unsigned int my) const;
  void setCost(unsigned int mx, unsigned int my, unsigned char cost);

  /** World coordinates of the centre of cell (mx, my). */
  void mapToWorld(unsigned int mx, unsigned int my, double& wx, double& wy) const;
  /** False (and mx, my unspecified) when (wx, wy) lies outside the grid. */
  bool worldToMap(double wx, double wy, unsigned int& mx, unsigned int& my) const;
  /** Cell of (wx, wy) without any bounds check (may be negative or beyond the size). */
  void worldToMapNoBounds(double wx, double wy, int& mx, int& my) const;
  /** Cell of (wx, wy) clamped into the grid. */
  void worldToMapEnforceBounds(double wx, double wy, int& mx, int& my) const;

  inline unsigned int getIndex(unsigned int mx, unsigned int my) const { return my * size_x_ + mx; }
  inline void indexToCells(unsigned int index, unsigned int& mx, unsigned int& my) const {
    my = index / size_x_;
    mx = index - (my * size_x_);
  }

  unsigned char* getCharMap() const { return costmap_; }
  unsigned int getSizeInCellsX() const { return size_x_; }
  unsigned int getSizeInCellsY() const { return size_y_; }
  double getSizeInMetersX() const { return size_x_ * resolution_; }
  double getSizeInMetersY() const { return size_y_ * resolution_; }
  double getOriginX() const { return origin_x_; }
  double getOriginY() const { return origin_y_; }
  double getResolution() const { return resolution_; }

  void setDefaultValue(unsigned char c) { default_value_ = c; }
  unsigned char getDefaultValue() const { return default_value_; }

  /** Fills the convex polygon (world coordinates) with cost_value; false if a vertex is off the grid. */
  bool setConvexPolygonCost(const std::vector<geometry_msgs::Point>& polygon, unsigned char cost_value);
  void polygonOutlineCells(const std::vector<MapLocation>& polygon, std::vector<MapLocation>& polygon_cells);
  void convexFillCells(const std::vector<MapLocation>& polygon, std::vector<MapLocation>& polygon_cells);

  /**
   * Moves the grid's origin to (new_origin_x, new_origin_y), snapped to whole cells, keeping the
   * contents of cells that stay inside the window at the same world position; newly exposed cells
   * get the default value.
   */
  virtual void updateOrigin(double new_origin_x, double new_origin_y);

  /** Sets the whole grid to the default value. */
  void resetMaps();
  /** Sets cells [x0, xn) × [y0, yn) to the default value. */
  void resetMap(unsigned int x0, unsigned int y0, unsigned int xn, unsigned int yn);
  void resizeMap(unsigned int size_x, unsigned int size_y, double resolution, double origin_x, double origin_y);

  /** A world distance in whole cells (rounded up). */
  unsigned int cellDistance(double world_dist) const;

  mutex_t* getMutex() { return access_; }

 protected:
  /** Copies the region (sm_lower_left, region_size) of source_map into dest_map at dm_lower_left. */
  template <typename data_type>
  void copyMapRegion(data_type* source_map, unsigned int sm_lower_left_x, unsigned int sm_lower_left_y,
                     unsigned int sm_size_x, data_type* dest_map, unsigned int dm_lower_left_x,
                     unsigned int dm_lower_left_y, unsigned int dm_size_x, unsigned int region_size_x,
                     unsigned int region_size_y) {
    data_type* sm_index = source_map + (sm_lower_left_y * sm_size_x + sm_lower_left_x);
    data_type* dm_index = dest_map + (dm_lower_left_y * dm_size_x + dm_lower_left_x);
    for (unsigned int i = 0; i < region_size_y; ++i) {
      std::copy(sm_index, sm_index + region_size_x, dm_index);
      sm_index += sm_size_x;
      dm_index += dm_size_x;
    }
  }

  virtual void deleteMaps();
  virtual void resetMapsUnlocked();
  virtual void initMaps(unsigned int size_x, unsigned int size_y);

 public:
  /**
   * Calls at(offset) for every cell of the Bresenham line from cell offset a = (x0, y0) to
   * b = (x1, y1), both inside the grid, stopping after max_length cells; b itself is not visited.
   */
  template <class ActionType>
  void raytraceLine(ActionType at, unsigned int x0, unsigned int y0, unsigned int x1, unsigned int y1,
                    unsigned int max_length = UINT_MAX) {
    const int dx = static_cast<int>(x1) - static_cast<int>(x0);
    const int dy = static_cast<int>(y1) - static_cast<int>(y0);
    const unsigned int abs_dx = std::abs(dx);
    const unsigned int abs_dy = std::abs(dy);
    const int offset_dx = dx > 0 ? 1 : -1;
    const int offset_dy = dy > 0 ? static_cast<int>(size_x_) : -static_cast<int>(size_x_);
    unsigned int offset = y0 * size_x_ + x0;
    const double dist = std::hypot(dx, dy);
    const double scale = (dist == 0.0) ? 1.0 : std::min(1.0, max_length / dist);
    if (abs_dx >= abs_dy) {
      bresenham2D(at, abs_dx, abs_dy, static_cast<int>(abs_dx / 2), offset_dx, offset_dy, offset,
                  static_cast<unsigned int>(scale * abs_dx));
    } else {
      bresenham2D(at, abs_dy, abs_dx, static_cast<int>(abs_dy / 2), offset_dy, offset_dx, offset,
                  static_cast<unsigned int>(scale * abs_dy));
    }
  }

 protected:
  unsigned int size_x_;
  unsigned int size_y_;
  double resolution_;
  double origin_x_;
  double origin_y_;
  unsigned char* costmap_;
  unsigned char default_value_;

  class MarkCell {
   public:
    MarkCell(unsigned char* costmap, unsigned char value) : costmap_(costmap), value_(value) {}
    inline void operator()(unsigned int offset) { costmap_[offset] = value_; }

   private:
    unsigned char* costmap_;
    unsigned char value_;
  };

  class PolygonOutlineCells {
   public:
    PolygonOutlineCells(const Costmap2D& costmap, const unsigned char* /*char_map*/, std::vector<MapLocation>& cells)
        : costmap_(costmap), cells_(cells) {}
    inline void operator()(unsigned int offset) {
      MapLocation loc;
      costmap_.indexToCells(offset, loc.x, loc.y);
      cells_.push_back(loc);
    }

   private:
    const Costmap2D& costmap_;
    std::vector<MapLocation>& cells_;
  };

 private:
  /** Bresenham along the major axis a (step offset_a) with the minor axis b (step offset_b). */
  template <class ActionType>
  inline void bresenham2D(ActionType at, unsigned int abs_da, unsigned int abs_db, int error_b, int offset_a,
                          int offset_b, unsigned int offset, unsigned int max_length) {
    const unsigned int end = std::min(max_length, abs_da);
    for (unsigned int i = 0; i < end; ++i) {
      at(offset);
      offset += offset_a;
      error_b += abs_db;
      if (static_cast<unsigned int>(error_b) >= abs_da) {
        offset += offset_b;
        error_b -= abs_da;
      }
    }
  }

  mutex_t* access_;
};
}  // namespace carolo_costmap

#endif  // CAROLO_COSTMAP_COSTMAP_2D_H_
