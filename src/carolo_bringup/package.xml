<?xml version="1.0"?>
<package format="2">
  <name>carolo_bringup</name>
  <version>0.1.0</version>
  <description>Launch files, the deployed configuration (config/: the single source of every node's
    parameters) and rviz views of the Carolo stack: sim_nav.launch (the closed loop in simulation) and
    robot.launch (the vehicle), sharing navigation_stack.launch. check_robot checks a vehicle's drivers
    (live or a bag) against the interface robot.launch expects. It starts the packages it depends on.</description>
  <maintainer email="carolo@example.org">Carolo stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>carolo_sim</exec_depend>
  <exec_depend>carolo_description</exec_depend>
  <exec_depend>carolo_localization</exec_depend>
  <exec_depend>carolo_filters</exec_depend>
  <exec_depend>road_detection</exec_depend>
  <exec_depend>markfreespace</exec_depend>
  <exec_depend>carolo_navigation</exec_depend>
  <exec_depend>posefinder</exec_depend>
  <exec_depend>carolo_slam</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <!-- check_robot: a bag or the live graph; message types are looked up by name (roslib) -->
  <exec_depend>rospy</exec_depend>
  <exec_depend>rosgraph</exec_depend>
  <exec_depend>roslib</exec_depend>
  <exec_depend>python3-rospkg</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <!-- scripts/save_config reads a node's namespace from the parameter server -->
  <exec_depend>rosparam</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>carolo_testing</test_depend>
  <test_depend>carolo_msgs</test_depend>
</package>
