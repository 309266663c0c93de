#ifndef CAROLO_COSTMAP_INFLATION_LAYER_H_
#define CAROLO_COSTMAP_INFLATION_LAYER_H_

#include <mutex>

#include <carolo_costmap/inflation.h>
#include <carolo_costmap/layer.h>
#include <carolo_costmap/layered_costmap.h>

namespace carolo_costmap {
/**
 * costmap_2d's InflationLayer: parameters enabled, inflation_radius, cost_scaling_factor,
 * inflate_unknown under ~/<name>; the inscribed radius comes from the costmap's footprint.
 * The cost computation lives in the ROS-free Inflater.
 */
class InflationLayer : public Layer {
 public:
  InflationLayer() = default;

  void onInitialize() override;
  void updateBounds(double robot_x, double robot_y, double robot_yaw, double* min_x, double* min_y, double* max_x,
                    double* max_y) override;
  void updateCosts(Costmap2D& master_grid, int min_i, int min_j, int max_i, int max_j) override;
  void matchSize() override;
  void reset() override;
  void onFootprintChanged() override;

  /** Sets the parameters directly (for use without a parameter server). */
  void setInflationParameters(double inflation_radius, double cost_scaling_factor);

  unsigned char computeCost(double distance_cells) const { return inflater_.computeCost(distance_cells); }

 private:
  void configureInflater();

  Inflater inflater_;
  double inflation_radius_ = 0.55;
  double cost_scaling_factor_ = 10.0;
  bool inflate_unknown_ = false;
  bool need_reinflation_ = true;
  double last_min_x_ = -1e30, last_min_y_ = -1e30, last_max_x_ = 1e30, last_max_y_ = 1e30;
  std::recursive_mutex mutex_;
};
}  // namespace carolo_costmap

#endif  // CAROLO_COSTMAP_INFLATION_LAYER_H_
