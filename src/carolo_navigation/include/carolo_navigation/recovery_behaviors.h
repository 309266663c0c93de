// Built-in recovery behaviours of the navigator (configured in ~recovery_behaviors by type).
#pragma once

#include <memory>
#include <string>

#include <ros/ros.h>

#include "carolo_nav_core/recovery_behavior.h"

namespace carolo_navigation {

// Resets the layers of the global and/or local costmap (param ~<name>/affected_maps: global, local, both;
// default both). initialize() throws carolo_params::ParameterError for another value.
class ClearCostmapRecovery : public carolo_nav_core::RecoveryBehavior {
 public:
  void initialize(std::string name, tf2_ros::Buffer* tf, carolo_costmap::Costmap2DROS* global_costmap,
                  carolo_costmap::Costmap2DROS* local_costmap) override;
  bool runBehavior() override;

 private:
  std::string name_;
  std::string affected_maps_ = "both";
  carolo_costmap::Costmap2DROS* global_ = nullptr;
  carolo_costmap::Costmap2DROS* local_ = nullptr;
};

// Calls a std_srvs/Trigger service, e.g. the dynamic cost layer's reset
// (param ~<name>/service, default global_costmap/dynamic_layer/reset below the node; ~<name>/service_timeout,
// default 1.0 s, in [0, 60]). initialize() throws carolo_params::ParameterError for a bad value.
class ResetLayerRecovery : public carolo_nav_core::RecoveryBehavior {
 public:
  void initialize(std::string name, tf2_ros::Buffer* tf, carolo_costmap::Costmap2DROS* global_costmap,
                  carolo_costmap::Costmap2DROS* local_costmap) override;
  bool runBehavior() override;

 private:
  std::string name_;
  std::string service_;
  double timeout_ = 1.0;
};

// Creates a built-in behaviour by its type name; nullptr for an unknown type.
std::unique_ptr<carolo_nav_core::RecoveryBehavior> makeRecovery(const std::string& type);

// The type names makeRecovery knows, comma-separated (for error messages).
std::string knownRecoveryTypes();

}  // namespace carolo_navigation
