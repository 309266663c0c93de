<?xml version="1.0"?>
<package format="2">
  <name>posefinder</name>
  <version>0.1.0</version>
  <description>PoseFinder: move_base goals on the right lane from the detected road (circle and line
    approximations, predicted from odometry when the detection drops out) or from a map.</description>
  <maintainer email="carolo@example.org">Carolo stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>dynamic_reconfigure</depend>
  <depend>rospy</depend>
  <depend>carolo_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>move_base_msgs</depend>
  <exec_depend>actionlib</exec_depend>
  <exec_depend>carolo_course</exec_depend>
  <exec_depend>carolo_params</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>actionlib_msgs</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-yaml</test_depend>
  <test_depend>carolo_testing</test_depend>
  <!-- goals_on_lane.test: the simulator, the EKF and the road detection in the loop -->
  <test_depend>carolo_sim</test_depend>
  <test_depend>carolo_localization</test_depend>
  <test_depend>road_detection</test_depend>
  <!-- The tests also load carolo_bringup/config/*.yaml (the deployed configuration) by path; not
       declared: carolo_bringup depends on this package. -->
</package>
