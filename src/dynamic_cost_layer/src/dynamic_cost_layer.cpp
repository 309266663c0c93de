#include "dynamic_cost_layer/dynamic_cost_layer.h"

#include <geometry_msgs/TransformStamped.h>
#include <tf2/LinearMath/Transform.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <pluginlib/class_list_macros.hpp>

#include <carolo_costmap/cost_values.h>
#include <carolo_params/params.h>

#include "dynamic_cost_layer/cloud_validation.h"

namespace dynamic_cost_layer {
namespace {
constexpr size_t kMaxPendingClouds = 20;
constexpr double kWarningPeriod = 5.0;
}  // namespace

void DynamicCostLayer::onInitialize() {
  private_nh_ = std::make_unique<ros::NodeHandle>("~/" + name_);
  enabled_ = carolo_params::read(*private_nh_, "enabled", true);
  point_topic_ = carolo_params::read<std::string>(*private_nh_, "point_topic", "points");
  transform_tolerance_ = carolo_params::readInRange(*private_nh_, "transform_tolerance", 0.3, 0.0, 10.0);
  if (point_topic_.empty())
    throw carolo_params::ParameterError("parameter '" + private_nh_->resolveName("point_topic") + "' is empty");
  default_value_ = carolo_costmap::NO_INFORMATION;
  current_ = true;
  matchSize();
  ros::NodeHandle nh;
  cloud_sub_ = nh.subscribe(point_topic_, 10, &DynamicCostLayer::cloudCallback, this);
  reset_server_ = private_nh_->advertiseService("reset", &DynamicCostLayer::resetService, this);
  ROS_INFO("dynamic_cost_layer %s: %s, discs from '%s'", name_.c_str(), enabled_ ? "enabled" : "disabled",
           cloud_sub_.getTopic().c_str());
}

void DynamicCostLayer::matchSize() {
  default_value_ = carolo_costmap::NO_INFORMATION;
  CostmapLayer::matchSize();
}

void DynamicCostLayer::cloudCallback(const sensor_msgs::PointCloudConstPtr& cloud) {
  // A disabled layer is never updated, so its clouds would only pile up.
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(pending_mutex_);
  if (pending_.size() >= kMaxPendingClouds) {
    ROS_WARN_THROTTLE(kWarningPeriod, "dynamic_cost_layer %s: %zu clouds waiting on '%s', dropping the oldest",
                      name_.c_str(), pending_.size(), point_topic_.c_str());
    pending_.erase(pending_.begin());
  }
  pending_.push_back(cloud);
}

bool DynamicCostLayer::resetService(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& response) {
  // The grid belongs to the costmap's update thread; the next updateBounds clears it.
  reset_requested_ = true;
  response.success = true;
  response.message = "dynamic_cost_layer " + name_ + " cleared at its next update";
  return true;
}

bool DynamicCostLayer::warnNow(const std::string& kind) {
  const ros::WallTime now = ros::WallTime::now();
  auto it = last_warning_.find(kind);
  if (it != last_warning_.end() && (now - it->second).toSec() < kWarningPeriod) return false;
  last_warning_[kind] = now;
  return true;
}

void DynamicCostLayer::clearLayer() {
  resetMaps();
  addExtraBounds(origin_x_, origin_y_, origin_x_ + getSizeInMetersX(), origin_y_ + getSizeInMetersY());
}

void DynamicCostLayer::reset() {
  {
    std::lock_guard<std::mutex> lock(pending_mutex_);
    pending_.clear();
  }
  clearLayer();
}

void DynamicCostLayer::activate() {
  if (!cloud_sub_) {
    ros::NodeHandle nh;
    cloud_sub_ = nh.subscribe(point_topic_, 10, &DynamicCostLayer::cloudCallback, this);
  }
}

void DynamicCostLayer::deactivate() {
  cloud_sub_.shutdown();
}

bool DynamicCostLayer::paintCloud(const sensor_msgs::PointCloud& cloud, double* min_x, double* min_y, double* max_x,
                                  double* max_y) {
  std::vector<CloudPoint> points;
  points.reserve(cloud.points.size());
  for (const auto& p : cloud.points) points.push_back(CloudPoint{p.x, p.y, p.z});
  std::vector<NamedChannel> channels;
  channels.reserve(cloud.channels.size());
  for (const auto& channel : cloud.channels) channels.push_back(NamedChannel{channel.name, channel.values});
  const CloudCheck check = checkCloud(points, channels);
  if (check.rejected) {
    if (warnNow(check.rejection_kind))
      ROS_WARN("dynamic_cost_layer %s: cloud on '%s' (frame '%s'): %s", name_.c_str(), point_topic_.c_str(),
               cloud.header.frame_id.c_str(), check.rejection.c_str());
    return true;
  }
  if (check.droppedPoints() > 0 &&
      warnNow("dropped " + std::to_string(check.bad_coordinates > 0) + std::to_string(check.bad_radii > 0) +
              std::to_string(check.bad_costs > 0) + std::to_string(check.inverted_costs > 0))) {
    ROS_WARN("dynamic_cost_layer %s: cloud on '%s' (frame '%s', %zu points): %s", name_.c_str(), point_topic_.c_str(),
             cloud.header.frame_id.c_str(), cloud.points.size(), check.describeDropped().c_str());
  }
  if (check.discs.empty()) return true;

  const std::string& global_frame = layered_costmap_->getGlobalFrameID();
  geometry_msgs::TransformStamped transform;
  try {
    transform = tf_->lookupTransform(global_frame, cloud.header.frame_id, cloud.header.stamp);
  } catch (const tf2::TransformException& ex) {
    const double age = (ros::Time::now() - cloud.header.stamp).toSec();
    if (age < transform_tolerance_) return false;
    if (warnNow("transform " + cloud.header.frame_id))
      ROS_WARN("dynamic_cost_layer %s: no transform from '%s' to '%s' at %.3f (%s); cloud dropped", name_.c_str(),
               cloud.header.frame_id.c_str(), global_frame.c_str(), cloud.header.stamp.toSec(), ex.what());
    return true;
  }
  tf2::Transform to_global;
  tf2::fromMsg(transform.transform, to_global);
  discs_.clear();
  discs_.reserve(check.discs.size());
  for (const SourceDisc& disc : check.discs) {
    const tf2::Vector3 centre = to_global * tf2::Vector3(disc.centre.x, disc.centre.y, disc.centre.z);
    discs_.push_back(CostDisc{centre.x(), centre.y(), disc.radius, disc.max_cost, disc.min_cost});
  }
  GridView grid{costmap_, static_cast<int>(size_x_), static_cast<int>(size_y_), origin_x_, origin_y_, resolution_};
  const CellBounds written = painter_.paintAll(grid, discs_);
  if (!written.empty()) {
    touch(origin_x_ + written.min_i * resolution_, origin_y_ + written.min_j * resolution_, min_x, min_y, max_x, max_y);
    touch(origin_x_ + (written.max_i + 1) * resolution_, origin_y_ + (written.max_j + 1) * resolution_, min_x, min_y,
          max_x, max_y);
  }
  return true;
}

void DynamicCostLayer::updateBounds(double robot_x, double robot_y, double /*robot_yaw*/, double* min_x, double* min_y,
                                    double* max_x, double* max_y) {
  if (layered_costmap_->isRolling()) updateOrigin(robot_x - getSizeInMetersX() / 2, robot_y - getSizeInMetersY() / 2);
  if (reset_requested_.exchange(false)) reset();

  std::vector<sensor_msgs::PointCloudConstPtr> clouds;
  {
    std::lock_guard<std::mutex> lock(pending_mutex_);
    clouds.swap(pending_);
  }
  std::vector<sensor_msgs::PointCloudConstPtr> waiting;
  for (const auto& cloud : clouds) {
    if (!paintCloud(*cloud, min_x, min_y, max_x, max_y)) waiting.push_back(cloud);
  }
  if (!waiting.empty()) {
    std::lock_guard<std::mutex> lock(pending_mutex_);
    pending_.insert(pending_.begin(), waiting.begin(), waiting.end());
  }
  useExtraBounds(min_x, min_y, max_x, max_y);
}

void DynamicCostLayer::updateCosts(carolo_costmap::Costmap2D& master_grid, int min_i, int min_j, int max_i, int max_j) {
  unsigned char* master = master_grid.getCharMap();
  const unsigned int width = master_grid.getSizeInCellsX();
  for (int j = min_j; j < max_j; ++j) {
    for (int i = min_i; i < max_i; ++i) {
      const unsigned int index = j * width + i;
      const unsigned char cost = costmap_[index];
      if (cost == carolo_costmap::NO_INFORMATION) continue;
      unsigned char& target = master[index];
      if (cost == carolo_costmap::FREE_SPACE || target == carolo_costmap::NO_INFORMATION || target < cost)
        target = cost;
    }
  }
}

}  // namespace dynamic_cost_layer

PLUGINLIB_EXPORT_CLASS(dynamic_cost_layer::DynamicCostLayer, carolo_costmap::Layer)
