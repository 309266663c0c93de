<?xml version="1.0"?>
<package format="2">
  <name>markfreespace</name>
  <version>0.1.0</version>
  <description>MarkFreeSpace: road-marking points for the obstacle layer (NavPointData), lidar + road
    points for SLAM (RoadPointCloud2) and the dynamic cost layer's disc cloud (points).</description>
  <maintainer email="carolo@example.org">Carolo stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>dynamic_reconfigure</build_depend>
  <exec_depend>dynamic_reconfigure</exec_depend>
  <depend>rospy</depend>
  <depend>carolo_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>std_msgs</depend>
  <exec_depend>tf2_ros</exec_depend>
  <test_depend>rostest</test_depend>
</package>
