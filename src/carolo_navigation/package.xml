<?xml version="1.0"?>
<package format="2">
  <name>carolo_navigation</name>
  <version>0.1.0</version>
  <description>The move_base-style navigator node of the Carolo stack: MoveBase action server, global and
    local carolo_costmap, pluginlib-loaded planners, patience timers, recovery behaviours, braking within
    acceleration limits; plus the planner benchmark.</description>
  <maintainer email="carolo@example.org">Carolo stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>actionlib</depend>
  <depend>move_base_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>pluginlib</depend>
  <depend>carolo_costmap</depend>
  <depend>carolo_nav_core</depend>
  <depend>carolo_global_planner</depend>
  <depend>carolo_teb_planner</depend>
  <test_depend>carolo_bringup</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>actionlib_msgs</test_depend>
  <test_depend>rosgraph_msgs</test_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
</package>
