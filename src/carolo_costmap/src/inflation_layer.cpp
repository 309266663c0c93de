#include <carolo_costmap/inflation_layer.h>

#include <carolo_params/params.h>
#include <ros/ros.h>
#include <pluginlib/class_list_macros.hpp>

#include <limits>

PLUGINLIB_EXPORT_CLASS(carolo_costmap::InflationLayer, carolo_costmap::Layer)

namespace carolo_costmap {
void InflationLayer::onInitialize() {
  ros::NodeHandle nh("~/" + name_);
  enabled_ = carolo_params::read(nh, "enabled", true);
  inflation_radius_ = carolo_params::readInRange(nh, "inflation_radius", 0.55, 0.0, 100.0);
  cost_scaling_factor_ = carolo_params::readInRange(nh, "cost_scaling_factor", 10.0, 0.0);
  inflate_unknown_ = carolo_params::read(nh, "inflate_unknown", false);
  current_ = true;
  configureInflater();
}

void InflationLayer::configureInflater() {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  if (layered_costmap_ == nullptr) return;
  const double resolution = layered_costmap_->getCostmap()->getResolution();
  if (resolution <= 0.0) return;  // The master grid is sized later; matchSize() configures again.
  inflater_.configure(resolution, inflation_radius_, layered_costmap_->getInscribedRadius(), cost_scaling_factor_,
                      inflate_unknown_);
  need_reinflation_ = true;
}

void InflationLayer::setInflationParameters(double inflation_radius, double cost_scaling_factor) {
  inflation_radius_ = inflation_radius;
  cost_scaling_factor_ = cost_scaling_factor;
  configureInflater();
}

void InflationLayer::matchSize() {
  configureInflater();
}

void InflationLayer::onFootprintChanged() {
  configureInflater();
}

void InflationLayer::reset() {
  need_reinflation_ = true;
}

void InflationLayer::updateBounds(double /*robot_x*/, double /*robot_y*/, double /*robot_yaw*/, double* min_x,
                                  double* min_y, double* max_x, double* max_y) {
  if (need_reinflation_) {
    last_min_x_ = *min_x;
    last_min_y_ = *min_y;
    last_max_x_ = *max_x;
    last_max_y_ = *max_y;
    *min_x = -std::numeric_limits<double>::max();
    *min_y = -std::numeric_limits<double>::max();
    *max_x = std::numeric_limits<double>::max();
    *max_y = std::numeric_limits<double>::max();
    need_reinflation_ = false;
    return;
  }
  // The previous cycle's bounds are included so that inflation around obstacles that vanished
  // since then is erased; obstacles just outside the window still inflate into it.
  const double tmp_min_x = *min_x, tmp_min_y = *min_y, tmp_max_x = *max_x, tmp_max_y = *max_y;
  *min_x = std::min(last_min_x_, *min_x) - inflation_radius_;
  *min_y = std::min(last_min_y_, *min_y) - inflation_radius_;
  *max_x = std::max(last_max_x_, *max_x) + inflation_radius_;
  *max_y = std::max(last_max_y_, *max_y) + inflation_radius_;
  last_min_x_ = tmp_min_x;
  last_min_y_ = tmp_min_y;
  last_max_x_ = tmp_max_x;
  last_max_y_ = tmp_max_y;
}

void InflationLayer::updateCosts(Costmap2D& master_grid, int min_i, int min_j, int max_i, int max_j) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  if (!enabled_ || inflation_radius_ == 0.0) return;
  inflater_.inflate(master_grid, min_i, min_j, max_i, max_j);
}
}  // namespace carolo_costmap
