<?xml version="1.0"?>
<package format="2">
  <name>posefinder</name>
  <version>0.1.0</version>
  <description>PoseFinder: move_base goals on the right lane from the detected road (circle and line
    approximations, predicted from odometry when the detection drops out) or from a map.</description>
  <maintainer email="carolo@example.org">Carolo stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>dynamic_reconfigure</build_depend>
  <exec_depend>dynamic_reconfigure</exec_depend>
  <depend>rospy</depend>
  <depend>carolo_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>std_msgs</depend>
  <depend>move_base_msgs</depend>
  <exec_depend>actionlib</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>carolo_sim</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>carolo_bringup</test_depend>
  <test_depend>road_detection</test_depend>
</package>
