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
  <exec_depend>python3-numpy</exec_depend>
  <!-- The odometry tests also need carolo_sim and carolo_bringup at run time; not declared, as
       carolo_bringup launches this package (a declared cycle would break catkin ordering). -->
  <test_depend>rostest</test_depend>
</package>
