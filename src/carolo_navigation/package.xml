<?xml version="1.0"?>
<package format="2">
  <name>carolo_navigation</name>
  <version>0.1.0</version>
  <description>The move_base-style navigator of the Carolo stack: a ROS-free state machine (goal
    handling, planning schedule, patience timers, recovery sequence, braking within acceleration limits)
    and the move_base node around it (MoveBase action server, global and local carolo_costmap,
    pluginlib-loaded planners); plus the planner benchmark.</description>
  <maintainer email="carolo@example.org">Carolo stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>actionlib</depend>
  <depend>move_base_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>pluginlib</depend>
  <depend>carolo_params</depend>
  <depend>carolo_costmap</depend>
  <depend>carolo_nav_core</depend>
  <!-- The default planner plugins; the planner benchmark links their ROS-free cores. -->
  <depend>carolo_global_planner</depend>
  <depend>carolo_teb_planner</depend>
  <!-- the deployed configuration's dynamic layer, reset by the default recovery behaviour -->
  <exec_depend>dynamic_cost_layer</exec_depend>
  <build_depend>eigen</build_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>actionlib_msgs</test_depend>
  <test_depend>nav_msgs</test_depend>
  <test_depend>sensor_msgs</test_depend>
  <test_depend>std_msgs</test_depend>
  <test_depend>rosgraph_msgs</test_depend>
  <test_depend>carolo_msgs</test_depend>
  <test_depend>carolo_course</test_depend>
  <test_depend>python3-numpy</test_depend>
  <test_depend>carolo_sim</test_depend>
  <test_depend>carolo_localization</test_depend>
  <test_depend>carolo_filters</test_depend>
  <test_depend>carolo_description</test_depend>
  <test_depend>carolo_testing</test_depend>
  <test_depend>roslib</test_depend>
  <test_depend>rospkg</test_depend>
</package>
