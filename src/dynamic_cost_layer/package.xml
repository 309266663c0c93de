<?xml version="1.0"?>
<package format="2">
  <name>dynamic_cost_layer</name>
  <version>0.1.0</version>
  <description>Costmap layer plugin that paints per-point cost discs (radius, max and min cost from the
    cloud's channels) into the costmap: inflation of the left road border, cleared right lane and
    cost-free zones around obstacles on the road.</description>
  <maintainer email="carolo@example.org">Carolo stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>carolo_costmap</depend>
  <depend>carolo_params</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>pluginlib</depend>
  <!-- libyaml-cpp-dev: only bench/ reads the robot config (carolo_description); built always -->
  <build_depend>yaml-cpp</build_depend>
  <exec_depend>yaml-cpp</exec_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosbash</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>map_msgs</test_depend>
  <test_depend>nav_msgs</test_depend>
  <test_depend>rosgraph_msgs</test_depend>
  <!-- bench/: the robot config (the lidar) -->
  <test_depend>carolo_description</test_depend>
  <test_depend>python3-numpy</test_depend>
  <!-- bench/*.py -->
  <test_depend>carolo_testing</test_depend>
  <export>
    <carolo_costmap plugin="${prefix}/plugins.xml"/>
  </export>
</package>
