#pragma once

#include "carolo_slam/graph_slam.h"

#include <ros/node_handle.h>

#include <limits>
#include <string>

namespace carolo_slam {

// The frames a cloud is tracked in and the height band of its points.
struct FrameSettings {
  std::string map_frame = "map";
  std::string odom_frame = "odom";
  std::string published_frame = "base_footprint";
  double min_z = -1.0;
  double max_z = 2.0;
  // Points at or below this height are road markings (markfreespace samples them from the fitted lines): they have
  // an observed area of their own (see SubmapGrid::markingObserved). -inf: no point is a marking.
  double marking_max_z = -std::numeric_limits<double>::infinity();
};

// The SLAM core's options from cartographer-style private parameters; a bad value throws
// carolo_params::ParameterError naming the parameter.
SlamOptions readOptions(const ros::NodeHandle& pnh);
FrameSettings readFrameSettings(const ros::NodeHandle& pnh);

}  // namespace carolo_slam
