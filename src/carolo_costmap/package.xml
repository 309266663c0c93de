<?xml version="1.0"?>
<package format="2">
  <name>carolo_costmap</name>
  <version>0.1.0</version>
  <description>
    A layered 2D costmap with the shape and API names of costmap_2d (which Debian does not ship):
    Costmap2D grid, Layer/CostmapLayer/LayeredCostmap, obstacle and inflation layer plugins, a
    Costmap2DROS-like wrapper and the standalone costmap_node.
  </description>
  <maintainer email="carolo@example.org">Carolo stack developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>carolo_params</depend>
  <depend>roscpp</depend>
  <depend>pluginlib</depend>
  <depend>boost</depend>
  <depend>message_filters</depend>
  <depend>xmlrpcpp</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>map_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>tf2_sensor_msgs</depend>
  <!-- libyaml-cpp-dev: only bench/ (bench_support.h) reads the robot config (carolo_description); built always -->
  <build_depend>yaml-cpp</build_depend>
  <exec_depend>yaml-cpp</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>rosbash</test_depend>
  <!-- bench/: the robot config (the lidar) -->
  <test_depend>carolo_description</test_depend>
  <!-- bench/bench_costmap.py -->
  <test_depend>carolo_testing</test_depend>

  <export>
    <carolo_costmap plugin="${prefix}/costmap_plugins.xml"/>
  </export>
</package>
