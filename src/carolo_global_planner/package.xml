<?xml version="1.0"?>
<package format="2">
  <name>carolo_global_planner</name>
  <version>0.1.0</version>
  <description>A*/Dijkstra global planner over the full cost of a carolo_costmap (global_planner's
    parameter names), as a carolo_nav_core::BaseGlobalPlanner plugin.</description>
  <maintainer email="carolo@example.org">Carolo stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>carolo_nav_core</depend>
  <depend>carolo_costmap</depend>
  <depend>carolo_params</depend>
  <depend>roscpp</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>pluginlib</depend>
  <!-- the plugin's reconfigure server (cfg/GlobalPlanner.cfg) -->
  <depend>dynamic_reconfigure</depend>
  <test_depend>rosunit</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>carolo_testing</test_depend>
  <!-- test/test_grid_planner_scipy.py -->
  <test_depend>python3-numpy</test_depend>
  <test_depend>python3-scipy</test_depend>
  <test_depend>python3-pytest</test_depend>
  <export>
    <carolo_nav_core plugin="${prefix}/bgp_plugin.xml"/>
  </export>
</package>
