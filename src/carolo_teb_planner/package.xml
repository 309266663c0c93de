<?xml version="1.0"?>
<package format="2">
  <name>carolo_teb_planner</name>
  <version>0.1.0</version>
  <description>A timed-elastic-band local planner (teb_local_planner's parameter names) optimised with
    ceres, with a feasibility check, fallbacks and loop/oscillation guards, as a
    carolo_nav_core::BaseLocalPlanner plugin.</description>
  <maintainer email="carolo@example.org">Carolo stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>carolo_nav_core</depend>
  <depend>carolo_costmap</depend>
  <depend>carolo_params</depend>
  <depend>roscpp</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>std_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>pluginlib</depend>
  <!-- the plugin's reconfigure server (cfg/TebLocalPlannerReconfigure.cfg) -->
  <depend>dynamic_reconfigure</depend>
  <!-- ceres is linked (shared library) and Eigen is in the public headers -->
  <depend>libceres-dev</depend>
  <depend>eigen</depend>
  <!-- libyaml-cpp-dev: carolo_teb_planner_yaml (YamlParams) -->
  <depend>yaml-cpp</depend>
  <test_depend>rosunit</test_depend>
  <test_depend>rostest</test_depend>
  <!-- The tests read carolo_bringup/config/navigation.yaml by path, deliberately without a
       test_depend on carolo_bringup: it depends on this package (a cycle in catkin's order). -->
  <export>
    <carolo_nav_core plugin="${prefix}/blp_plugin.xml"/>
  </export>
</package>
