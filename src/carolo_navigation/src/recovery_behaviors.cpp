#include "carolo_navigation/recovery_behaviors.h"

#include <carolo_costmap/costmap_2d_ros.h>
#include <std_srvs/Trigger.h>

namespace carolo_navigation {

void ClearCostmapRecovery::initialize(std::string name, tf2_ros::Buffer*, carolo_costmap::Costmap2DROS* global_costmap,
                                      carolo_costmap::Costmap2DROS* local_costmap) {
  name_ = name;
  global_ = global_costmap;
  local_ = local_costmap;
  ros::NodeHandle nh("~/" + name);
  nh.param<std::string>("affected_maps", affected_maps_, affected_maps_);
  if (affected_maps_ != "global" && affected_maps_ != "local" && affected_maps_ != "both") {
    ROS_ERROR("%s/affected_maps must be global, local or both (got %s); using both", nh.getNamespace().c_str(),
              affected_maps_.c_str());
    affected_maps_ = "both";
  }
}

bool ClearCostmapRecovery::runBehavior() {
  ROS_WARN("recovery %s: clearing the %s costmap(s)", name_.c_str(), affected_maps_.c_str());
  if (affected_maps_ != "local" && global_) global_->resetLayers();
  if (affected_maps_ != "global" && local_) local_->resetLayers();
  return true;
}

void ResetLayerRecovery::initialize(std::string name, tf2_ros::Buffer*, carolo_costmap::Costmap2DROS*,
                                    carolo_costmap::Costmap2DROS*) {
  name_ = name;
  ros::NodeHandle nh("~/" + name);
  std::string service = "global_costmap/dynamic_layer/reset";
  nh.param<std::string>("service", service, service);
  // Relative names are below the navigator's private namespace, where its costmaps live.
  service_ = ros::NodeHandle("~").resolveName(service);
  nh.param("service_timeout", timeout_, timeout_);
}

bool ResetLayerRecovery::runBehavior() {
  if (!ros::service::waitForService(service_, ros::Duration(timeout_))) {
    ROS_WARN("recovery %s: service %s not available within %.1f s", name_.c_str(), service_.c_str(), timeout_);
    return false;
  }
  std_srvs::Trigger srv;
  if (!ros::service::call(service_, srv) || !srv.response.success) {
    ROS_WARN("recovery %s: %s failed: %s", name_.c_str(), service_.c_str(), srv.response.message.c_str());
    return false;
  }
  ROS_WARN("recovery %s: reset via %s", name_.c_str(), service_.c_str());
  return true;
}

std::unique_ptr<carolo_nav_core::RecoveryBehavior> makeRecovery(const std::string& type) {
  if (type == "carolo_navigation/ClearCostmapRecovery" || type == "clear_costmap_recovery/ClearCostmapRecovery")
    return std::make_unique<ClearCostmapRecovery>();
  if (type == "carolo_navigation/ResetLayerRecovery") return std::make_unique<ResetLayerRecovery>();
  return nullptr;
}

}  // namespace carolo_navigation
