#include <exception>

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
  } catch (const std::exception& e) {
    ROS_FATAL("move_base: %s", e.what());
    return 1;
  }
  return 0;
}
