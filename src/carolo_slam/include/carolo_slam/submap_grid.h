#ifndef CAROLO_SLAM_SUBMAP_GRID_H_
#define CAROLO_SLAM_SUBMAP_GRID_H_

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <vector>

namespace carolo_slam {

/** A dense grid of T; cell (ix, iy) has its centre at origin + resolution * (ix, iy). */
template <typename T>
struct DenseGrid {
  double resolution = 0.05;
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  int width = 0;
  int height = 0;
  std::vector<T> values;

  /** Value of the cell containing point (x, y); `outside` off the grid. */
  T cellAt(double x, double y, T outside) const {
    const int ix = static_cast<int>(std::lround((x - origin.x()) / resolution));
    const int iy = static_cast<int>(std::lround((y - origin.y()) / resolution));
    if (ix < 0 || iy < 0 || ix >= width || iy >= height) return outside;
    return values[static_cast<size_t>(iy) * width + ix];
  }
};

/** A dense float grid. */
struct FloatGrid : DenseGrid<float> {
  /** Value of the cell containing point (0 outside the grid). */
  float nearest(double x, double y) const { return cellAt(x, y, 0.0f); }
};

/** A dense mask with FloatGrid's geometry (1: the sensor saw the cell). */
struct MaskGrid : DenseGrid<uint8_t> {
  bool nearest(double x, double y) const { return cellAt(x, y, 0) != 0; }
};

/**
 * The grid of one submap, in the submap's own frame. Two layers over the same cells:
 * - hits: how many inserted points fell into each cell (what the occupancy map is made of);
 * - likelihood: the maximum over inserted points of a Gaussian of the distance to the point, in [0, 1]
 *   (a likelihood field). Road markings are a few centimetres wide, so a hit grid alone would give
 *   the matcher no gradient a cell away from a line; the Gaussian widens the basin of convergence to
 *   about 2 sigma while the maximum (not a sum) keeps the peak on the line however often it is seen.
 * Only hits are inserted (no ray casting): the markings and the static obstacles are what is matched
 * and mapped. The grid grows as points arrive.
 */
class SubmapGrid {
 public:
  SubmapGrid(double resolution, double likelihood_sigma);

  /**
   * Inserts points given in the submap frame, seen from sensor_origin (submap frame). Besides the hits, marks
   * as observed the area the scan saw: in each angular sector around the origin, up to its farthest point.
   */
  void insert(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& sensor_origin,
              const std::vector<Eigen::Vector2d>& markings = {});
  /** Marks every cell observed (a saved map: the matcher then uses all points). */
  void markAllObserved();
  /**
   * Whether the cell containing point was observed. The matcher ignores points outside the observed area: a
   * hit-only likelihood field pulls points at the edge of the known area (the far end of the camera's view of
   * a straight line) back onto the known part, which makes the pose slip backwards along a straight.
   */
  bool observed(const Eigen::Vector2d& point) const { return observed_.nearest(point.x(), point.y()); }
  /**
   * The same for road markings, from the marking points alone. markfreespace samples the markings from the fitted
   * lines up to the end of their domain, well short of the lidar's range: judged by the lidar's observed area, the
   * newly seen far end of every line counts as known, has no hits yet and pulls the pose backwards, node after
   * node (measured: chained matching shortened the travel by 2.3 %; the lidar alone by 0.2 %).
   */
  bool markingObserved(const Eigen::Vector2d& point) const { return marking_observed_.nearest(point.x(), point.y()); }
  const MaskGrid& observedMask() const { return observed_; }
  const MaskGrid& coarseObservedMask() const { return coarse_observed_; }
  /** Marks a cell hit hit_count times (used to build a submap from a saved map). */
  void insertHits(const Eigen::Vector2d& point, int hit_count);
  /** Builds the coarse (max-pooled) likelihood used by the correlative search; call when no more inserts come. */
  void buildCoarse(int pool_factor);

  double resolution() const { return likelihood_.resolution; }
  const FloatGrid& likelihood() const { return likelihood_; }
  const FloatGrid& coarseLikelihood() const { return coarse_; }
  int width() const { return likelihood_.width; }
  int height() const { return likelihood_.height; }
  uint16_t hits(int ix, int iy) const { return hits_[static_cast<size_t>(iy) * width() + ix]; }
  Eigen::Vector2d cellCenter(int ix, int iy) const {
    return likelihood_.origin + likelihood_.resolution * Eigen::Vector2d(ix, iy);
  }
  size_t memoryBytes() const;

 private:
  void growToInclude(int min_kx, int min_ky, int max_kx, int max_ky);
  void stamp(int kx, int ky, int hit_increment);
  void markObserved(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& origin, MaskGrid* mask);

  double sigma_;
  int kernel_radius_;
  std::vector<float> kernel_;
  int min_kx_ = 0, min_ky_ = 0;  // lattice index of cell (0, 0): lattice cell k is centred at k * resolution
  FloatGrid likelihood_;
  FloatGrid coarse_;
  std::vector<uint16_t> hits_;
  MaskGrid observed_;          // by every point (obstacles and markings)
  MaskGrid marking_observed_;  // by the marking points
  MaskGrid coarse_observed_;
};

}  // namespace carolo_slam

#endif  // CAROLO_SLAM_SUBMAP_GRID_H_
