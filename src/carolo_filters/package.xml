<?xml version="1.0"?>
<package format="2">
  <name>carolo_filters</name>
  <version>0.1.0</version>
  <description>Laser scan filters: scan_shadow_filter removes mixed-pixel veil points with the
    semantics of laser_filters' ScanShadowsFilter (scan -> scan_filtered).</description>
  <maintainer email="carolo@example.org">Carolo stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <test_depend>rosunit</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>carolo_sim</test_depend>
  <test_depend>carolo_description</test_depend>
</package>
