// Recovery behaviour plugin interface, shaped like nav_core::RecoveryBehavior.
#pragma once

#include <string>

#include "carolo_nav_core/plugin_types.h"

namespace carolo_nav_core {

class RecoveryBehavior {
 public:
  virtual ~RecoveryBehavior() = default;
  virtual void initialize(std::string name, tf2_ros::Buffer* tf, carolo_costmap::Costmap2DROS* global_costmap,
                          carolo_costmap::Costmap2DROS* local_costmap) = 0;
  // Returns false when the behaviour could not run (the navigator logs it and tries the next one).
  virtual bool runBehavior() = 0;

 protected:
  RecoveryBehavior() = default;
};

}  // namespace carolo_nav_core
