<?xml version="1.0"?>
<package format="2">
  <name>carolo_slam</name>
  <version>0.1.0</version>
  <description>
    2D graph SLAM for the Carolo-Cup course: scan-to-submap matching (Ceres) of the combined lidar and
    road-marking cloud with the odometry prior, likelihood-field submaps, loop closure against earlier
    laps, a pose graph optimised in a background thread, localisation within existing submaps so that
    the cost stays flat lap after lap, map saving in map_server's format and localisation on a saved map.
  </description>
  <maintainer email="carolo@example.org">Carolo stack developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>carolo_params</depend>
  <depend>roscpp</depend>
  <depend>rosbag</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>map_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>tf2_msgs</depend>
  <depend>eigen</depend>
  <depend>libceres-dev</depend>

  <test_depend>rosunit</test_depend>
  <test_depend>rostest</test_depend>
  <!-- test/rt_slam_node.py -->
  <test_depend>rospy</test_depend>
  <test_depend>std_msgs</test_depend>
  <test_depend>rosgraph_msgs</test_depend>
  <!-- test/rt_slam_offline.py (rosbag, sensor_msgs, tf2_msgs are run/build dependencies already) -->
  <test_depend>python3-numpy</test_depend>
</package>
