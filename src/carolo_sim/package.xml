<?xml version="1.0"?>
<package format="2">
  <name>carolo_sim</name>
  <version>0.1.0</version>
  <description>pybullet simulator of the ArloBot on Carolo-style road courses: lidar, camera, IMU,
    wheel odometry, /clock and ground truth; the oracle driver.</description>
  <maintainer email="carolo@example.org">Carolo stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>carolo_msgs</exec_depend>
  <exec_depend>carolo_description</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <test_depend>rostest</test_depend>
</package>
