#include <exception>

#include <carolo_params/params.h>
#include <ros/ros.h>
#include <tf2_ros/transform_listener.h>

#include "carolo_navigation/move_base.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "move_base");
  tf2_ros::Buffer buffer(ros::Duration(10.0));
  tf2_ros::TransformListener listener(buffer);
  try {
    carolo_navigation::MoveBase move_base(buffer);
    ros::spin();
  } catch (const carolo_params::ParameterError& e) {
    // The navigator's, its costmaps' and its plugins' parameters: the workspace's start-up exit.
    return carolo_params::startupFailure(e);
  } catch (const std::exception& e) {
    ROS_FATAL("move_base: %s", e.what());
    return 1;
  }
  return 0;
}
