<?xml version="1.0"?>
<package format="2">
  <name>markfreespace</name>
  <version>0.1.0</version>
  <description>MarkFreeSpace: road-marking points for the obstacle layer (NavPointData), lidar + road
    points for SLAM (RoadPointCloud2) and the dynamic cost layer's disc cloud (points).</description>
  <maintainer email="carolo@example.org">Carolo stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>dynamic_reconfigure</depend>
  <depend>rospy</depend>
  <depend>carolo_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>std_msgs</depend>
  <exec_depend>carolo_params</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosgraph_msgs</test_depend>
  <test_depend>python3-rospkg</test_depend>
  <test_depend>python3-yaml</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>carolo_course</test_depend>
  <test_depend>carolo_description</test_depend>
  <test_depend>carolo_testing</test_depend>
  <!-- The tests also load carolo_bringup/config/markfreespace.yaml (the deployed configuration) by
       path; not declared: carolo_bringup depends on this package. -->
</package>
