<?xml version="1.0"?>
<package format="2">
  <name>carolo_localization</name>
  <version>0.1.0</version>
  <description>Planar EKF doing robot_localization's job: fuses wheel odometry, IMU and cmd_vel (control
    input) and publishes odometry/filtered and the odom → base_footprint transform.</description>
  <maintainer email="carolo@example.org">Carolo stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>carolo_course</exec_depend>
  <exec_depend>carolo_params</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosgraph</test_depend>
  <test_depend>rosgraph_msgs</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-yaml</test_depend>
  <test_depend>python3-scipy</test_depend>
  <test_depend>carolo_testing</test_depend>
  <!-- The tests and the benchmark also load carolo_bringup/config/ekf.yaml (the deployed
       configuration) by path; not declared: carolo_bringup depends on this package. The odometry
       tests (simulator + oracle) are carolo_eval's. -->
</package>
