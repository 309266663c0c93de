<?xml version="1.0"?>
<package format="2">
  <name>carolo_sim</name>
  <version>0.1.0</version>
  <description>pybullet simulator of the ArloBot on Carolo-style road courses: lidar, camera, IMU,
    wheel odometry, /clock and ground truth; the oracle driver.</description>
  <maintainer email="carolo@example.org">Carolo stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>std_msgs</depend>
  <depend>libopencv-dev</depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>carolo_msgs</exec_depend>
  <exec_depend>carolo_description</exec_depend>
  <depend>nav_msgs</depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <test_depend>rostest</test_depend>
</package>
