#ifndef CAROLO_COSTMAP_INFLATION_H_
#define CAROLO_COSTMAP_INFLATION_H_

#include <vector>

#include <carolo_costmap/costmap_2d.h>

namespace carolo_costmap {
/**
 * Inflation of lethal cells, ROS-free. Every cell within cellDistance(inflation_radius) cells of a
 * LETHAL_OBSTACLE cell gets costmap_2d's cost of its exact Euclidean distance d to the nearest one:
 * 254 at d = 0, 253 while d·resolution <= inscribed_radius, else
 * (INSCRIBED_INFLATED_OBSTACLE − 1)·exp(−cost_scaling_factor·(d·resolution − inscribed_radius)).
 * Distances come from an exact Euclidean distance transform of the window (Felzenszwalb and
 * Huttenlocher), so the cost depends only on the geometry, not on a propagation order.
 */
class Inflater {
 public:
  Inflater();

  void configure(double resolution, double inflation_radius, double inscribed_radius, double cost_scaling_factor,
                 bool inflate_unknown);

  /** costmap_2d's computeCost: the cost at a distance given in cells. */
  unsigned char computeCost(double distance_cells) const;

  /** Cells farther than this (in cells) from every obstacle are left untouched. */
  unsigned int cellInflationRadius() const { return cell_inflation_radius_; }
  double inflationRadius() const { return inflation_radius_; }
  double inscribedRadius() const { return inscribed_radius_; }
  double costScalingFactor() const { return cost_scaling_factor_; }

  /**
   * Writes inflation costs into master cells [min_i, max_i) × [min_j, max_j), taking lethal cells from
   * that window grown by the inflation radius. A cell keeps the larger of its cost and the inflation
   * cost; an unknown cell is overwritten only by a cost >= INSCRIBED_INFLATED_OBSTACLE (by any cost
   * above FREE_SPACE when inflate_unknown).
   */
  void inflate(Costmap2D& master, int min_i, int min_j, int max_i, int max_j);

 private:
  double resolution_;
  double inflation_radius_;
  double inscribed_radius_;
  double cost_scaling_factor_;
  bool inflate_unknown_;
  unsigned int cell_inflation_radius_;
  std::vector<unsigned char> cost_by_sq_distance_;  // index: squared distance in cells

  // Scratch buffers of the distance transform, kept to avoid allocations every cycle.
  std::vector<int> column_dist_;
  std::vector<int> envelope_site_;
  std::vector<double> envelope_start_;
  std::vector<int> last_lethal_row_;
};
}  // namespace carolo_costmap

#endif  // CAROLO_COSTMAP_INFLATION_H_
