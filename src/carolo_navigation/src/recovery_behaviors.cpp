#include "carolo_navigation/recovery_behaviors.h"

#include <carolo_costmap/costmap_2d_ros.h>
#include <carolo_params/params.h>
#include <std_srvs/Trigger.h>

namespace carolo_navigation {

void ClearCostmapRecovery::initialize(std::string name, tf2_ros::Buffer*, carolo_costmap::Costmap2DROS* global_costmap,
                                      carolo_costmap::Costmap2DROS* local_costmap) {
  name_ = name;
  global_ = global_costmap;
  local_ = local_costmap;
  ros::NodeHandle nh("~/" + name);
  affected_maps_ = carolo_params::read<std::string>(nh, "affected_maps", "both");
  if (affected_maps_ != "global" && affected_maps_ != "local" && affected_maps_ != "both")
    throw carolo_params::ParameterError("parameter '" + nh.resolveName("affected_maps") + "' = " + affected_maps_ +
                                        " is not one of global, local, both");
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
  const std::string service = carolo_params::read<std::string>(nh, "service", "global_costmap/dynamic_layer/reset");
  if (service.empty()) throw carolo_params::ParameterError("parameter '" + nh.resolveName("service") + "' is empty");
  // Relative names are below the navigator's private namespace, where its costmaps live.
  service_ = ros::NodeHandle("~").resolveName(service);
  timeout_ = carolo_params::readInRange(nh, "service_timeout", 1.0, 0.0, 60.0);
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

std::string knownRecoveryTypes() {
  return "carolo_navigation/ClearCostmapRecovery, clear_costmap_recovery/ClearCostmapRecovery, "
         "carolo_navigation/ResetLayerRecovery";
}

}  // namespace carolo_navigation
