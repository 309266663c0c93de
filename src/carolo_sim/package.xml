<?xml version="1.0"?>
<package format="2">
  <name>carolo_sim</name>
  <version>0.1.0</version>
  <description>pybullet simulator of the ArloBot on Carolo-style road courses: lidar, camera, IMU,
    wheel odometry, /clock and ground truth; the oracle driver.</description>
  <maintainer email="carolo@example.org">Carolo stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>

  <!-- C++ camera renderer (and the Python nodes) -->
  <depend>geometry_msgs</depend>
  <depend>libopencv-dev</depend>
  <depend>nav_msgs</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>

  <!-- Python simulator: src/, nodes/ -->
  <exec_depend>carolo_course</exec_depend>
  <exec_depend>carolo_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-pybullet-pip</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>

  <!-- launch/sim.launch: the robot description, rviz -->
  <exec_depend>carolo_description</exec_depend>
  <exec_depend>rviz</exec_depend>

  <!-- test/, bench/ -->
  <test_depend>carolo_testing</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-rospkg</test_depend>
  <test_depend>python3-yaml</test_depend>
  <test_depend>rosgraph</test_depend>
  <test_depend>roslib</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>tf2_ros</test_depend>
</package>
