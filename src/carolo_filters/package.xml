<?xml version="1.0"?>
<package format="2">
  <name>carolo_filters</name>
  <version>0.1.0</version>
  <description>Laser scan filters: scan_shadow_filter removes mixed-pixel veil points with the
    semantics of laser_filters' ScanShadowsFilter (scan -> scan_filtered).</description>
  <maintainer email="carolo@example.org">Carolo stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>carolo_params</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <!-- libyaml-cpp-dev: only bench/ and test/ read the robot config (carolo_description); built always -->
  <build_depend>yaml-cpp</build_depend>
  <exec_depend>yaml-cpp</exec_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosbash</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>carolo_sim</test_depend>
  <test_depend>carolo_description</test_depend>
  <test_depend>carolo_course</test_depend>
  <test_depend>rosgraph_msgs</test_depend>
  <test_depend>python3-numpy</test_depend>
  <test_depend>python3-rospkg</test_depend>
  <!-- bench/bench_shadow_filter.py -->
  <test_depend>carolo_testing</test_depend>
</package>
